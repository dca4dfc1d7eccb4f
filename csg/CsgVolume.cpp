#include "csg/CsgVolume.h"

#include "csg/Evaluate.h"
#include "csg/SampleSolid.h"
#include "lang/Parser.h"

#include <stdexcept>

namespace volt::csg {

Volume buildVolume(const lang::Source& source, const Overrides& overrides, std::vector<std::string>* warnings,
                   bool werror) {
    const Model model = evaluate(lang::parse(source), source);
    if (werror && !model.warnings.empty()) {
        const std::string& first = model.warnings.front();
        const auto at = first.find("warning: ");
        throw lang::Error(first.substr(0, at) + first.substr(at + 9) + " (--werror)");
    }
    if (warnings) *warnings = model.warnings;
    SampleSettings settings;
    settings.voxelSize = overrides.voxelSize.value_or(model.voxelSize.value_or(1.0));
    try {
        if (auto f = overrides.filter ? overrides.filter : model.filter)
            settings.filter.kind = filterKindFromString(*f);
        if (auto r = overrides.filterRadius ? overrides.filterRadius : model.filterRadius) {
            if (!(*r > 0.0)) throw std::invalid_argument("filter radius must be positive");
            settings.filter.radius = *r;
        }
        return sampleSolid(*model.solid, settings);
    } catch (const std::invalid_argument& e) {
        throw lang::Error(source.name + ": " + e.what());
    }
}

}  // namespace volt::csg
