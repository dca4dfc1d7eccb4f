#pragma once
// A volume-sampled sphere (radius 20 voxels, voxel size 1, at the origin) written to a temporary
// folder, and scene files written beside it.

#include "TempDir.h"
#include "csg/CsgVolume.h"
#include "volume/VolumeFile.h"

namespace volt::test {

class SphereScene {
public:
    SphereScene() {
        writeVolume(csg::buildVolume(lang::inlineSource("sphere(radius=20)")), dir_ / "sphere.vdb");
    }
    std::filesystem::path scene(const std::string& toml) const { return dir_.write("scene.toml", toml); }
    const TempDir& dir() const { return dir_; }

private:
    TempDir dir_;
};

}  // namespace volt::test
