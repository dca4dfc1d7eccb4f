#pragma once
// A CSG model as the language builds it: a tree of primitives, meshes and volumes under
// union, intersection, difference, transforms and colors. It holds what was read (a mesh, a
// volume) but no voxels: csg/SampleSolid.h samples it at a voxel size chosen later.
//
//   auto nut = volt::csg::Solid::difference({body, bore});
//   auto moved = volt::csg::Solid::transform(Affine::translation({0, 0, 5}), 1.0, nut);

#include "volume/Affine.h"
#include "volume/Volume.h"
#include "voxelize/Shape.h"
#include "mesh/TriangleMesh.h"

#include <memory>
#include <string>
#include <vector>

namespace volt::csg {

struct Solid;
using SolidPtr = std::shared_ptr<const Solid>;

struct Solid {
    enum class Kind { Shape, Mesh, Volume, Union, Intersection, Difference, Transform, Color };
    Kind kind = Kind::Shape;
    ShapePtr shape;                            ///< Shape
    std::shared_ptr<const TriangleMesh> mesh;  ///< Mesh
    std::shared_ptr<const Volume> volume;      ///< Volume (Sampled or LevelSet)
    std::string path;                          ///< Mesh, Volume: the file, for messages
    std::vector<SolidPtr> children;            ///< operations: 2 or more; Transform, Color: 1
    Affine toParent;                           ///< Transform
    double minScale = 1.0;                     ///< Transform: no length shrinks by more than this
    openvdb::Vec3s color{1.0f};                ///< Color: linear RGB
    int depth = 1;                             ///< of the tree below, this node included
    /// The primitives (their shapes' evaluations, for a Shape) that sampling expands below it: a
    /// child used twice counts twice.
    double leaves = 1.0;

    /// How deep operations and transforms may nest: deeper, the constructors below throw
    /// std::invalid_argument. The tree is compiled, sampled (on the samplers' worker threads) and
    /// freed recursively.
    static constexpr int kMaxDepth = 4000;
    /// How many primitives a model may expand to (the constructors throw past it): 43 lines of
    /// a_i = union(a_(i-1), translate(..., a_(i-1))) would be 2^43, where a loop of a million
    /// parts is the largest model worth sampling on a machine.
    static constexpr double kMaxLeaves = 1e6;

    static SolidPtr primitive(ShapePtr shape);
    static SolidPtr fromMesh(std::shared_ptr<const TriangleMesh> mesh, std::string path);
    static SolidPtr fromVolume(std::shared_ptr<const Volume> volume, std::string path);
    static SolidPtr operation(Kind kind, std::vector<SolidPtr> operands);
    static SolidPtr transform(const Affine& toParent, double minScale, SolidPtr child);
    static SolidPtr colored(const openvdb::Vec3s& color, SolidPtr child);
};

}  // namespace volt::csg
