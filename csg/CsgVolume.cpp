#include "csg/CsgVolume.h"

#include "csg/Evaluate.h"
#include "csg/Parser.h"
#include "csg/SampleSolid.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

namespace volt::csg {

Source loadSource(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw CsgError(path + ": cannot read the file");
    std::ostringstream text;
    text << in.rdbuf();
    return {path, text.str(), false};
}

Source inlineSource(const std::string& expression) { return {"<expr>", expression, true}; }

Volume buildVolume(const Source& source, const Overrides& overrides) {
    const Model model = evaluate(parse(source), source);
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
        throw CsgError(source.name + ": " + e.what());
    }
}

}  // namespace volt::csg
