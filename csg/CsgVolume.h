#pragma once
// From .csg text to a volume: parse, evaluate, volume-sample.
//
//   volt::csg::Source src = volt::csg::loadSource("samples/nut.csg");   // or inlineSource("sphere(20)")
//   volt::Volume v = volt::csg::buildVolume(src, overrides);
//
// Command-line overrides win over the file's settings; without either the voxel size is 1 and
// the filter is the default of voxelize/Filter.h.

#include "csg/Source.h"
#include "volume/Volume.h"

#include <optional>
#include <string>

namespace volt::csg {

struct Overrides {
    std::optional<double> voxelSize;
    std::optional<std::string> filter;
    std::optional<double> filterRadius;
};

/// Reads a .csg file; throws CsgError "path: cannot read" when it cannot.
Source loadSource(const std::string& path);
Source inlineSource(const std::string& expression);

Volume buildVolume(const Source& source, const Overrides& overrides = {});

}  // namespace volt::csg
