#include "csg/Evaluate.h"

#include "csg/Functions.h"
#include "lang/Evaluator.h"

#include <map>

namespace volt::csg {
namespace {

constexpr lang::Setting kCsgSettings[] = {{"voxel_size", &lang::type::Number, true},
                                          {"filter", &lang::type::String},
                                          {"filter_radius", &lang::type::Number, true}};

}  // namespace

Model evaluate(const lang::Program& program, const lang::Source& source) {
    std::map<std::string, lang::Value> settings;
    Model model;
    const lang::Value result = lang::evaluateResult(program, source, functions(), kCsgSettings, settings,
                                                    kShape, "the model", &model.warnings);
    model.solid = kShape.unwrap(result);
    if (auto it = settings.find("voxel_size"); it != settings.end())
        model.voxelSize = std::get<double>(it->second);
    if (auto it = settings.find("filter"); it != settings.end())
        model.filter = std::get<std::string>(it->second);
    if (auto it = settings.find("filter_radius"); it != settings.end())
        model.filterRadius = std::get<double>(it->second);
    return model;
}

}  // namespace volt::csg
