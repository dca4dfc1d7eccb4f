#pragma once
// From .csg text to a volume: parse, evaluate, volume-sample.
//
//   volt::lang::Source src = volt::lang::loadSource("samples/nut.csg");   // or inlineSource("sphere(20)")
//   volt::Volume v = volt::csg::buildVolume(src, overrides);
//
// Command-line overrides win over the file's settings; without either the voxel size is 1 and
// the filter is the default of voxelize/Filter.h.

#include "lang/Source.h"
#include "volume/Volume.h"

#include <optional>
#include <string>
#include <vector>

namespace volt::csg {

struct Overrides {
    std::optional<double> voxelSize{};
    std::optional<std::string> filter{};
    std::optional<double> filterRadius{};
};

/// Throws lang::Error "file:line:col: message" for an error in the text, "file: message" for
/// a setting out of its domain. What looks like a mistake (an unused binding) goes to `warnings`
/// when given; with `werror` the first is thrown as the error instead, before any sampling.
Volume buildVolume(const lang::Source& source, const Overrides& overrides = {},
                   std::vector<std::string>* warnings = nullptr, bool werror = false);

}  // namespace volt::csg
