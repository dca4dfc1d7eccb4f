#pragma once
// Class 2 of the paper: the isosurface of a volume (trilinear interpolation, regular sampling
// plus bisection). The ray is carried into the grid's index space without renormalizing its
// direction, so t means the same in both spaces; macrocells whose value range excludes the
// isovalue are skipped whole.

#include "render/Affine.h"
#include "render/DenseField.h"
#include "render/Object.h"

#include <memory>

namespace volt {

struct IsosurfaceSettings {
    double isovalue = 0.5;
    double stepVoxels = 0.5;      ///< sampling step along the ray, in voxels
    double epsilonVoxels = 1e-4;  ///< bisection stops when the bracket is this short
    bool insideAbove = true;      ///< density: inside where value > iso; level set: below
};

class Isosurface final : public Object {
public:
    Isosurface(std::shared_ptr<const DenseField> field, const Affine& worldFromIndex, IsosurfaceSettings settings);

    bool intersect(const Ray& ray, Hit& hit) const override;
    void surface(const Ray& ray, Hit& hit) const override;
    openvdb::BBoxd boundsWS() const override { return boundsWS_; }

private:
    bool findCrossing(const openvdb::Vec3d& o, const openvdb::Vec3d& d, double t0, double t1, double& tHit) const;

    std::shared_ptr<const DenseField> field_;
    Affine indexFromWorld_;
    IsosurfaceSettings settings_;
    openvdb::BBoxd boundsWS_;
};

}  // namespace volt
