// volt info FILE.vdb: what is in a volume file (api/Volumes.h).
#include "api/Volumes.h"
#include "tools/Command.h"

#include <iostream>
#include <memory>

namespace volt::tools {

Command infoCommand() {
    return {"info",
            "Print what is in a volume file",
            {"FILE.vdb"},
            [](CLI::App& app) {
                auto path = std::make_shared<std::string>();
                app.add_option("file", *path, "a .vdb file")->required();
                return std::function<int()>([path] {
                    std::cout << api::describeVolume(*path);
                    return 0;
                });
            },
            {"volt info head.vdb                                       # kind, bounds, values, memory"}};
}

}  // namespace volt::tools
