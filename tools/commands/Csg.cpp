// volt csg MODEL -o OUT.vdb: a CSG expression or .csg file, volume-sampled (api/Models.h).
#include "api/Models.h"
#include "api/Volumes.h"
#include "tools/Command.h"

#include <cstdio>
#include <memory>

namespace volt::tools {

Command csgCommand() {
    return {
        "csg",
        "Build a volume from a CSG expression or a .csg file",
        {"MODEL -o OUT.vdb [--voxel-size S] [--filter box|tent|gaussian] [--filter-radius R] [--werror]"},
        [](CLI::App& app) {
            struct Args {
                std::string input, output;
                csg::Overrides overrides;
                bool werror = false;
            };
            auto a = std::make_shared<Args>();
            app.add_option("model", a->input, "an expression such as 'sphere(radius=20)' or a .csg file")
                ->required();
            app.add_option("-o,--output", a->output, "the .vdb file to write")->required()->check(kFileName);
            app.add_option("--voxel-size", a->overrides.voxelSize,
                           "world units per voxel (overrides the file's)")
                ->check(kPositive);
            app.add_option("--filter", a->overrides.filter, "volume-sampling filter: box, tent or gaussian")
                ->check(CLI::IsMember({"box", "tent", "gaussian"}));
            app.add_option("--filter-radius", a->overrides.filterRadius, "filter radius in voxels")
                ->check(kPositive);
            app.add_flag("--werror", a->werror,
                         "treat warnings (an unused binding, a shape left out of the model) as errors");
            return std::function<int()>([a] {
                api::checkOutput(a->output);
                const api::Model model = api::buildModel(a->input, {a->overrides, a->werror});
                for (const std::string& w : model.warnings) std::fprintf(stderr, "volt: %s\n", w.c_str());
                api::writeVolume(model.volume, a->output);
                return 0;
            });
        },
        {"volt csg samples/nut.csg -o nut.vdb                      # the nut of the paper's Figure 2",
         "volt csg 'difference(box([40, 40, 40]), sphere(24))' -o cup.vdb --voxel-size 0.5",
         "volt csg part.csg -o part.vdb --filter gaussian --werror   # warnings stop it"}};
}

}  // namespace volt::tools
