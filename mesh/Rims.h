#pragma once
// The rims of a triangle soup: where its faces' boundary does not cancel. The winding number
// jumps across faces and is otherwise constant, except that it turns around the boundary curve
// of the faces (Jacobson et al. 2013). CAD exports cut a closed part into patches that do not
// share vertices - often with T-junctions, one long edge against several short ones - so most
// open edges of such a file lie on another open edge running the other way, and their turns
// cancel. Only what remains is a rim the winding number turns around.
//
//   std::vector<volt::RimSegment> open = ...;   // edges whose faces do not balance
//   std::vector<char> real = volt::uncancelledRims(open, 1e-6 * modelSize);

#include <openvdb/Types.h>

#include <vector>

namespace volt {

/// An edge a -> b traversed `net` more times forwards than backwards by its faces.
struct RimSegment {
    openvdb::Vec3d a, b;
    int net;
};

/// For each segment, whether some part of it longer than `tolerance` is not cancelled by the
/// other segments lying on it (within `tolerance` of its line) with the opposite net direction.
/// When `cancelling` is given, it receives for each segment those that cancel more than
/// `tolerance` of it: the seams that join separate patches into one closed part.
std::vector<char> uncancelledRims(const std::vector<RimSegment>& segments, double tolerance,
                                  std::vector<std::vector<int>>* cancelling = nullptr);

}  // namespace volt
