// SWC (voxelize/Morphology.h): seven numbers a line, read with the line and column of each.
#include "util/TextCursor.h"
#include "mesh/MeshReader.h"
#include "util/WholeFile.h"
#include "voxelize/Morphology.h"

#include <limits>
#include <unordered_map>

namespace volt {

Morphology readSwc(const std::filesystem::path& path) {
    const std::string file = readWholeFile(path, raiseMeshError);
    TextCursor in(file, path.string(), '#', raiseMeshError);
    constexpr long long kMost = std::numeric_limits<long long>::max();
    Morphology cell;
    std::unordered_map<long long, long> indexOf;
    std::vector<long long> parentIds;
    std::vector<std::pair<std::size_t, std::string>> forward;  // parents not yet seen, and where
    while (!in.atEnd()) {
        const long long id = in.integer("a point id", 0, kMost);
        if (!indexOf.emplace(id, long(cell.points.size())).second)
            in.fail("point id " + std::to_string(id) + " appears twice");
        MorphologyPoint p;
        p.type = int(in.integerOnLine("a structure type", -1000000, 1000000));
        for (int a = 0; a < 3; ++a) p.position[a] = in.numberOnLine("a coordinate");
        p.radius = in.numberOnLine("a radius");
        if (p.radius < 0.0) in.fail("a radius must not be negative");
        const long long parent = in.integerOnLine("a parent id", -kMost, kMost);
        if (parent == id) in.fail("point " + std::to_string(id) + " is its own parent");
        if (parent >= 0 && !indexOf.count(parent)) forward.emplace_back(cell.points.size(), in.where());
        if (in.moreOnLine())
            in.wordOnLine(),
                in.fail("expected seven numbers a line (id type x y z radius parent), found more");
        parentIds.push_back(parent);
        cell.points.push_back(p);
    }
    if (cell.points.empty())
        throw MeshError(path.string() + ": no points (an SWC line is id type x y z radius parent)");
    for (const auto& [i, where] : forward)
        if (!indexOf.count(parentIds[i]))
            throw MeshError(where + "parent " + std::to_string(parentIds[i]) + " is not a point of the file");
    for (std::size_t i = 0; i < cell.points.size(); ++i)
        if (parentIds[i] >= 0) cell.points[i].parent = indexOf.at(parentIds[i]);
    // Every chain of parents ends at a root: a cycle has none, and a tree walk would not end.
    std::vector<char> state(cell.points.size(), 0);  // 1: on the chain being walked, 2: ends at a root
    for (std::size_t i = 0; i < cell.points.size(); ++i) {
        long p = long(i);
        while (p >= 0 && state[std::size_t(p)] == 0) state[std::size_t(p)] = 1, p = cell.points[std::size_t(p)].parent;
        if (p >= 0 && state[std::size_t(p)] == 1) {
            long long id = 0;
            for (const auto& [key, at] : indexOf)
                if (at == p) id = key;
            throw MeshError(path.string() + ": point " + std::to_string(id) +
                            "'s parents lead back to it (a cycle of points with no root)");
        }
        for (p = long(i); p >= 0 && state[std::size_t(p)] == 1; p = cell.points[std::size_t(p)].parent)
            state[std::size_t(p)] = 2;
    }
    return cell;
}

}  // namespace volt
