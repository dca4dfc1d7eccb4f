#include "volume/Volume.h"

#include "util/InputChecks.h"

#include <cmath>

namespace volt {

const char* toString(VolumeKind kind) {
    switch (kind) {
    case VolumeKind::Sampled: return "sampled";
    case VolumeKind::Scalar: return "scalar";
    case VolumeKind::LevelSet: return "levelset";
    }
    return "?";
}

VolumeKind volumeKindFromString(const std::string& text) {
    if (text == "sampled") return VolumeKind::Sampled;
    if (text == "scalar") return VolumeKind::Scalar;
    if (text == "levelset") return VolumeKind::LevelSet;
    throw VolumeError("unknown volume kind '" + text + "' (expected sampled, scalar or levelset)");
}

void requireVoxelSize(double h) {
    if (!(h > 0.0) || !std::isfinite(h)) throw std::invalid_argument("the voxel size must be positive");
    if (h < kSmallestVoxelSize)
        throw std::invalid_argument("voxel size " + shortNumber(h) + " is below " + shortNumber(kSmallestVoxelSize) +
                                    ", the smallest an OpenVDB grid holds; use a larger voxel size, or the "
                                    "model in smaller units (millimeters, not meters)");
}

void Volume::setTransform(openvdb::math::Transform::Ptr xform) {
    if (density) density->setTransform(xform);
    if (color) color->setTransform(xform);
}

void Volume::validate() const {
    if (!density) throw VolumeError("volume has no density grid");
    if (color && color->transform() != density->transform())
        throw VolumeError("volume's color grid has a different transform from its density grid");
}

}  // namespace volt
