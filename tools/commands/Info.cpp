// volt info FILE.vdb: what is in a volume file (volume/VolumeInfo.h).
#include "tools/Command.h"
#include "volume/VolumeFile.h"
#include "volume/VolumeInfo.h"

#include <iostream>
#include <memory>

namespace volt::tools {

Command infoCommand() {
    return {"info", "Print what is in a volume file", {"FILE.vdb"}, [](CLI::App& app) {
                auto path = std::make_shared<std::string>();
                app.add_option("file", *path, "a .vdb file")->required();
                return std::function<int()>([path] {
                    const Volume v = readVolume(*path);
                    std::cout << formatInfo(*path, v, describe(v));
                    return 0;
                });
            }};
}

}  // namespace volt::tools
