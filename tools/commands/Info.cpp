// volt info FILE.vdb: what is in a volume file (api/Volumes.h).
#include "api/Volumes.h"
#include "tools/Command.h"

#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

namespace volt::tools {

Command infoCommand() {
    return {"info",
            "Print what is in a volume file",
            {"FILE.vdb [--isovalue V] [--verbose]"},
            [](CLI::App& app) {
                struct Args {
                    std::string path;
                    std::optional<double> isovalue;
                    bool verbose = false;
                };
                auto a = std::make_shared<Args>();
                app.add_option("file", a->path, "a .vdb file")->required();
                app.add_option("--isovalue", a->isovalue,
                               "where the surface is (default: 0.5 for a sampled solid, 0 for a level set; a scan "
                               "has none)");
                app.add_flag("--verbose", a->verbose, "also print a histogram of the values");
                return std::function<int()>([a] {
                    InfoOptions options;
                    options.isovalue = a->isovalue;
                    if (options.isovalue && !std::isfinite(*options.isovalue))
                        throw CLI::ValidationError("--isovalue", "must be a finite number");
                    options.histogramBins = a->verbose ? 32 : 0;
                    std::cout << api::describeVolume(a->path, options);
                    return 0;
                });
            },
            {"volt info head.vdb                  # kind, bounds, values and their percentiles, memory",
             "volt info head.vdb --isovalue 45    # where the skin is: the surface's world bounds",
             "volt info ball.vdb --verbose        # with a histogram of the values"}};
}

}  // namespace volt::tools
