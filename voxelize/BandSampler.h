#pragma once
// The engine shared by every voxelizer: a hierarchical walk over the index box that evaluates
// voxels only near the surface.
//
// A Field provides, for world-space points p:
//   Probe probe(p)                 what the field knows at p; probe.distance is an unsigned
//                                  distance to the surface, never more than the true one
//   bool inside(p, probe)          for points farther than the band from the surface
//   BandVoxel voxel(p, probe)      density (and color) of a voxel within the band
//   openvdb::Vec3s color(p, probe) the color of an inside cell (only when Field::kHasColor)
// and may provide, for fields whose probes cost a search,
//   auto cluster(c, probe(c), r, band)  an object whose probe(p) answers for points within r of
//                                  c, exactly where closer than band (beyond: distance >= band),
//                                  and whose inside(c, probe(c)) answers for c, sharing one
//                                  search among them
// Cells of 32^3 voxels are split in eight while their center lies within their half diagonal
// plus the band of the surface, down to cells of 4^3 or 2^3 voxels evaluated voxel by voxel; a cell beyond
// that is uniform (one inside() decides it), so cost follows the surface area, not the volume. Inside cells
// become active tiles of density 1. Multithreaded over the top cells (oneTBB); progress on a terminal.

#include "volume/Volume.h"
#include "voxelize/Filter.h"
#include "voxelize/SparseWriter.h"

#include <cmath>

namespace volt {

struct BandVoxel {
    float density;
    openvdb::Vec3s color{0.0f};
};

struct BandSettings {
    double voxelSize = 1.0;
    Filter filter;             ///< fractional density only within its radius
    double lipschitz = 1.0;    ///< how much faster than 1 the field's distance() may change
    openvdb::CoordBBox boxIS;  ///< voxels to consider (index space)
    bool color = false;
};

namespace detail {

template <typename Field>
class BandWalker {
public:
    BandWalker(const Field& field, const BandSettings& s, SparseWriter& out)
        : field_(field),
          s_(s),
          out_(out),
          smallest_(halfDiagonal(4) < s.filter.radius * s.voxelSize ? 4 : 2) {}

    /// Walks one cell of `size` (a power of two, at least 2) voxels a side.
    void cell(const openvdb::Coord& origin, int size) {
        const openvdb::CoordBBox cellBox(origin, origin.offsetBy(size - 1));
        if (!cellBox.hasOverlap(s_.boxIS)) return;
        const openvdb::Vec3d centerWS = (origin.asVec3d() + 0.5 * (size - 1)) * s_.voxelSize;
        const auto probe = field_.probe(centerWS);
        if (uniform(probe.distance, size)) {
            if (!field_.inside(centerWS, probe)) return;
            if (s_.boxIS.isInside(cellBox)) return fillInside(cellBox, centerWS, probe);
        }
        if (size == smallest_) return voxels(origin, size, centerWS, probe);
        if (size == kLeafCell) out_.beginLeaf(origin);
        const int half = size / 2;
        for (int n = 0; n < 8; ++n)
            cell(origin.offsetBy(n & 1 ? half : 0, n & 2 ? half : 0, n & 4 ? half : 0), half);
        if (size == kLeafCell) out_.endLeaf();
    }

private:
    // The voxels of a smallest cell near the surface. A voxel beyond the band shares the cell
    // center's side when the center is nearer to it than the band: no surface lies between them.
    template <typename Probe>
    void voxels(const openvdb::Coord& origin, int size, const openvdb::Vec3d& centerWS, const Probe& center) {
        const double band = s_.filter.radius * s_.voxelSize;
        const double radius = halfDiagonal(size);
        if constexpr (requires { field_.cluster(centerWS, center, 0.0, 0.0); })
            voxels(origin, size, centerWS, center, field_.cluster(centerWS, center, radius, band));
        else
            voxels(origin, size, centerWS, center, field_);
    }

    template <typename Probe, typename Prober>
    void voxels(const openvdb::Coord& origin, int size, const openvdb::Vec3d& centerWS, const Probe& center,
                const Prober& prober) {
        const double band = s_.filter.radius * s_.voxelSize;
        const bool centerDecides = halfDiagonal(size) < band;
        int centerInside = -1;  // decided on first need
        openvdb::Vec3s centerColor(0.0f);
        const openvdb::CoordBBox box = openvdb::CoordBBox(origin, origin.offsetBy(size - 1));
        for (auto it = box.begin(); it; ++it) {
            const openvdb::Coord ijk = *it;
            if (!s_.boxIS.isInside(ijk)) continue;
            const openvdb::Vec3d pWS = ijk.asVec3d() * s_.voxelSize;
            // The center's distance bounds the voxel's from below: no probe where that suffices.
            const bool far =
                centerDecides && center.distance - s_.lipschitz * (pWS - centerWS).length() >= band;
            if (!far) {
                const auto probe = prober.probe(pWS);
                if (probe.distance < band) {
                    const BandVoxel v = field_.voxel(pWS, probe);
                    if (v.density > 0.0f) out_.set(ijk, v.density, v.color);
                    continue;
                }
            }
            if (!centerDecides) {
                const auto exact = field_.probe(pWS);
                if (!field_.inside(pWS, exact)) continue;
                openvdb::Vec3s c(0.0f);
                if constexpr (Field::kHasColor)
                    if (out_.hasColor()) c = field_.color(pWS, exact);
                out_.set(ijk, 1.0f, c);
                continue;
            }
            if (centerInside < 0) {
                centerInside = prober.inside(centerWS, center);
                if constexpr (Field::kHasColor)
                    if (centerInside && out_.hasColor()) centerColor = field_.color(centerWS, center);
            }
            if (centerInside) out_.set(ijk, 1.0f, centerColor);
        }
    }

    // From a cell's center to its corner voxels' centers.
    double halfDiagonal(int size) const { return 0.5 * (size - 1) * s_.voxelSize * std::sqrt(3.0); }

    // No voxel of the cell is within the band: the distance is Lipschitz.
    bool uniform(double distance, int size) const {
        return distance > s_.lipschitz * halfDiagonal(size) + s_.filter.radius * s_.voxelSize;
    }

    // A uniform inside cell.
    template <typename Probe>
    void fillInside(const openvdb::CoordBBox& box, const openvdb::Vec3d& centerWS, const Probe& probe) {
        openvdb::Vec3s c(0.0f);
        if constexpr (Field::kHasColor)
            if (out_.hasColor()) c = field_.color(centerWS, probe);
        out_.fillInside(box, c);
    }

    const Field& field_;
    const BandSettings& s_;
    SparseWriter& out_;
    // The cells whose voxels are evaluated one by one: 4^3 where the band reaches past their
    // corners from their center (so beyond-band voxels take its side), else 2^3.
    const int smallest_;
};

}  // namespace detail

/// Samples `field` over settings.boxIS into a density grid (and a color grid if asked), and
/// records the volume as sampled with the settings' filter.
template <typename Field>
void sampleBand(const Field& field, const BandSettings& s, Volume& out, const char* progressLabel) {
    walkTopCells(topCells(s.boxIS), s.color, progressLabel, out, [&](SparseWriter& writer) {
        return [walker = detail::BandWalker<Field>(field, s, writer)](const openvdb::Coord& origin) mutable {
            walker.cell(origin, kTopCell);
        };
    });
    markSampled(out, s.voxelSize, s.filter);
}

}  // namespace volt
