#include "api/Volumes.h"

#include "api/Error.h"
#include "util/AtomicFile.h"
#include "util/InputChecks.h"
#include "volume/Affine.h"
#include "volume/VolumeFile.h"
#include "volume/VolumeInfo.h"

#include <openvdb/tools/Dense.h>

#include <stdexcept>

namespace volt::api {

Volume readVolume(const std::filesystem::path& path) { return guarded([&] { return volt::readVolume(path); }); }

void writeVolume(const Volume& volume, const std::filesystem::path& path) {
    guarded([&] { volt::writeVolume(volume, path); });
}

void checkOutput(const std::filesystem::path& path) {
    guarded([&] { checkDestination(path); });
}

std::string describeVolume(const std::filesystem::path& path, const InfoOptions& options) {
    return guarded([&] {
        const Volume v = volt::readVolume(path);
        return formatInfo(path.string(), v, describe(v, options));
    });
}

namespace {

template <typename Grid>
DenseArray dense(const Grid& grid, const openvdb::CoordBBox& box, int channels) {
    using Value = typename Grid::ValueType;
    DenseArray out;
    out.channels = channels;
    const double count = double(box.volume()) * channels;
    if (const std::string why = tooMuchMemory(count * sizeof(float)); !why.empty())
        throw std::invalid_argument("a dense box of " + shortNumber(double(box.volume())) + " voxels " + why);
    for (int a = 0; a < 3; ++a) out.size[a] = box.dim()[a], out.origin[a] = box.min()[a];
    out.values.assign(std::size_t(count), 0.0f);
    openvdb::tools::Dense<Value, openvdb::tools::LayoutXYZ> view(box, reinterpret_cast<Value*>(out.values.data()));
    openvdb::tools::copyToDense(grid, view);
    const openvdb::Mat4d m = Affine::fromTransform(grid.transform()).toMat4();  // row vectors
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) out.worldFromIndex[std::size_t(4 * r + c)] = m(c, r);
    return out;
}

openvdb::CoordBBox boxOf(const DenseArray& a) {
    for (int i = 0; i < 3; ++i)
        if (a.size[i] < 1) throw std::invalid_argument("a dense array needs at least one voxel along each axis");
    const openvdb::Coord lo(int(a.origin[0]), int(a.origin[1]), int(a.origin[2]));
    const openvdb::CoordBBox box(lo, lo + openvdb::Coord(int(a.size[0]) - 1, int(a.size[1]) - 1, int(a.size[2]) - 1));
    if (double(box.volume()) * a.channels != double(a.values.size()))
        throw std::invalid_argument("a dense array of " + std::to_string(a.size[0]) + "x" + std::to_string(a.size[1]) +
                                    "x" + std::to_string(a.size[2]) + "x" + std::to_string(a.channels) + " holds " +
                                    std::to_string(a.values.size()) + " values");
    for (float v : a.values)
        if (!std::isfinite(v)) throw std::invalid_argument("a dense array holds a value that is not finite");
    return box;
}

openvdb::math::Transform::Ptr transformOf(const DenseArray& a) {
    openvdb::Mat4d m;  // row vectors, as OpenVDB takes it
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) m(c, r) = a.worldFromIndex[std::size_t(4 * r + c)];
    for (int c = 0; c < 3; ++c)
        if (m(c, 3) != 0.0) throw std::invalid_argument("a dense array's transform must be affine (last row 0 0 0 1)");
    if (m(3, 3) != 1.0) throw std::invalid_argument("a dense array's transform must be affine (last row 0 0 0 1)");
    Affine affine;
    for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c) affine.linear(r, c) = a.worldFromIndex[std::size_t(4 * r + c)];
        affine.offset[r] = a.worldFromIndex[std::size_t(4 * r + 3)];
    }
    requireVoxelSize(std::cbrt(std::abs(affine.linear.det())));
    return openvdb::math::Transform::createLinearTransform(m);
}

}  // namespace

DenseArray toDense(const Volume& volume, const std::string& grid, std::optional<std::array<std::int64_t, 6>> box) {
    return guarded([&] {
        if (grid != "density" && grid != "color")
            throw std::invalid_argument("a volume has the grids 'density' and 'color', not '" + grid + "'");
        if (grid == "color" && !volume.color) throw std::invalid_argument("the volume has no color grid");
        openvdb::CoordBBox b;
        if (box) {
            const auto& x = *box;
            b = {openvdb::Coord(int(x[0]), int(x[1]), int(x[2])), openvdb::Coord(int(x[3]), int(x[4]), int(x[5]))};
            if (b.empty()) throw std::invalid_argument("an empty box (its min above its max)");
        } else {
            b = volume.density->evalActiveVoxelBoundingBox();
            if (b.empty()) b = openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(0));
        }
        return grid == "color" ? dense(*volume.color, b, 3) : dense(*volume.density, b, 1);
    });
}

Volume fromDense(const DenseArray& density, const DenseArray* color, VolumeKind kind) {
    return guarded([&] {
        if (density.channels != 1) throw std::invalid_argument("a density array has one channel");
        const openvdb::CoordBBox box = boxOf(density);
        Volume v;
        v.kind = kind;
        v.density = openvdb::FloatGrid::create(0.0f);
        v.density->setName("density");
        openvdb::tools::Dense<const float, openvdb::tools::LayoutXYZ> in(box, density.values.data());
        openvdb::tools::copyFromDense(in, *v.density, 0.0f);
        if (color) {
            if (color->channels != 3) throw std::invalid_argument("a color array has three channels");
            if (boxOf(*color) != box || color->worldFromIndex != density.worldFromIndex)
                throw std::invalid_argument("the color array must have the density's size, origin and transform");
            v.color = openvdb::Vec3SGrid::create(openvdb::Vec3s(0.0f));
            v.color->setName("color");
            openvdb::tools::Dense<const openvdb::Vec3s, openvdb::tools::LayoutXYZ> rgb(
                box, reinterpret_cast<const openvdb::Vec3s*>(color->values.data()));
            openvdb::tools::copyFromDense(rgb, *v.color, openvdb::Vec3s(0.0f));
        }
        v.setTransform(transformOf(density));
        if (kind == VolumeKind::Scalar) {
            float lo = 0.0f, hi = 0.0f;
            v.density->evalMinMax(lo, hi);
            v.valueRange = openvdb::Vec2d(std::min(lo, 0.0f), std::max(hi, 0.0f));
        }
        v.validate();
        return v;
    });
}

}  // namespace volt::api
