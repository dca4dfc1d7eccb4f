#include "voxelize/VoxelizeReport.h"

#include <cstdio>

namespace volt {

namespace {

// 1234567 as "1,234,567".
std::string grouped(std::size_t n) {
    std::string digits = std::to_string(n), out;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
        out += digits[i];
    }
    return out;
}

std::string line(const char* label, const std::string& text) {
    char head[32];
    std::snprintf(head, sizeof head, "  %-10s ", label);
    return head + text + "\n";
}

std::string seconds(double s) {
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", s);
    return text;
}

std::string count(std::size_t n, const char* one, const char* many) { return grouped(n) + " " + (n == 1 ? one : many); }

}  // namespace

std::string formatDecisions(const VoxelizeReport& r) {
    std::string out;
    if (r.sheetShells > 0) {
        char thick[32];
        std::snprintf(thick, sizeof thick, "%.2g", r.shellThickness / r.voxelSize);
        out += count(r.sheetShells, "open sheet made a shell ", "open sheets made shells ") + thick +
               " voxels thick (--no-sheets fills " + (r.sheetShells == 1 ? "it" : "them") + ")";
    }
    if (r.filledParts > 0) {
        if (!out.empty()) out += ", ";
        out += count(r.filledParts, "part with holes filled as a solid", "parts with holes filled as solids") +
               (r.patchedHoles > 0 ? ", " + count(r.patchedHoles, "hole", "holes") + " patched" : "") +
               " (--open-shells makes " + (r.filledParts == 1 ? "it a shell" : "them shells") + ")";
    }
    return out.empty() ? out : "volt voxelize: " + r.path + ": " + out + "\n";
}

std::string formatReport(const VoxelizeReport& r) {
    const RepairReport& p = r.repair;
    std::string out = "volt voxelize: " + r.path + "\n";
    out += line("read", grouped(r.triangles) + " triangles");
    out += line("repaired", grouped(p.weldedVertices) + " vertices welded, " + grouped(p.degenerate) +
                                " degenerate and " + grouped(p.duplicates) +
                                " duplicate triangles dropped, " + grouped(p.reoriented) + " flipped");
    out +=
        line("edges", grouped(p.boundaryEdges) + " open, " + grouped(p.nonManifoldEdges) + " non-manifold, " +
                          grouped(p.rimEdges) + " rims (open edges no other open edge closes)");
    out += line("parts", grouped(p.components) + ": " + grouped(r.exactParts) +
                             " closed and apart (sign from the surface), " + grouped(r.windingParts) +
                             " by the winding number (" + grouped(r.selfIntersecting) +
                             " self-intersecting triangles in closed parts), " + grouped(r.shellParts) +
                             " shells");
    if (r.patchedHoles + r.unpatchedHoles > 0)
        out += line("holes", grouped(r.patchedHoles) + " patched, " + grouped(r.unpatchedHoles) +
                                 " left to the winding number (too long, or no triangulation)");
    if (r.shellParts > 0) {
        char shell[96];
        std::snprintf(shell, sizeof shell, "%.6g thick (%.2g voxels), centered on the faces",
                      r.shellThickness, r.shellThickness / r.voxelSize);
        out += line("shells", shell);
    }
    char grid[160];
    std::snprintf(grid, sizeof grid, "voxel size %.6g, %d x %d x %d voxels, %s active", r.voxelSize,
                  r.dimensions[0], r.dimensions[1], r.dimensions[2], grouped(r.activeVoxels).c_str());
    out += line("grid", grid);
    out += line("time", "read " + seconds(r.readSeconds) + ", repair " + seconds(r.repairSeconds) +
                            ", trees " + seconds(r.analysisSeconds) + ", sampling " +
                            seconds(r.samplingSeconds) + ", write " + seconds(r.writeSeconds));
    return out;
}

}  // namespace volt
