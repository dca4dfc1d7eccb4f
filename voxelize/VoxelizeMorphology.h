#pragma once
// A traced neuron (voxelize/Morphology.h) volume-sampled as the union of its tapered segments:
// the voxel size from the resolution along the longest side of its box, neurites thinner than
// minRadius (default 0.75 voxel, the thinnest tube whose 0.5 surface the box filter keeps)
// raised to it, and the grid's memory estimated before any is allocated.
//
//   volt::MorphologyReport report;
//   volt::Volume v = volt::voxelizeMorphology(volt::readSwc("cell.swc"), {}, &report);
//   std::fputs(volt::formatReport(report, seconds).c_str(), stderr);

#include "volume/Volume.h"
#include "voxelize/Filter.h"
#include "voxelize/Morphology.h"

#include <cstdint>
#include <optional>
#include <string>

namespace volt {

struct MorphologySettings {
    std::optional<int> resolution;    ///< voxels along the longest side of the box (default 256)
    std::optional<double> voxelSize;  ///< world units per voxel (wins over resolution)
    Filter filter{};
    std::optional<double> minRadius;  ///< world units (default 0.75 voxel; 0: the radii as traced)
};

struct MorphologyReport {
    std::size_t points = 0, trees = 0, thickened = 0;
    double length = 0.0, voxelSize = 0.0;
    std::uint64_t activeVoxels = 0;
};

/// Throws std::invalid_argument for a grid that would not fit in memory or a shape without radii.
Volume voxelizeMorphology(const Morphology& cell, const MorphologySettings& settings,
                          MorphologyReport* report = nullptr);

/// One line, ending in a newline: "volt: 1204 points in 1 tree(s), 3500 long; ...; 0.42 s".
std::string formatReport(const MorphologyReport& report, double seconds);

}  // namespace volt
