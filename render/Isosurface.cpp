#include "render/Isosurface.h"

#include <algorithm>
#include <cmath>

namespace volt {

using openvdb::Vec3d;

Isosurface::Isosurface(std::shared_ptr<const DenseField> field, const Affine& worldFromIndex, IsosurfaceSettings settings)
    : field_(std::move(field)), indexFromWorld_(worldFromIndex.inverse()), settings_(settings) {
    const Vec3d lo = field_->lo().asVec3d(), hi = lo + field_->dims().asVec3d() - Vec3d(1.0);
    for (int n = 0; n < 8; ++n) {
        const Vec3d corner(n & 1 ? hi[0] : lo[0], n & 2 ? hi[1] : lo[1], n & 4 ? hi[2] : lo[2]);
        boundsWS_.expand(worldFromIndex.apply(corner));
    }
}

bool Isosurface::intersect(const Ray& ray, Hit& hit) const {
    const Vec3d oIS = indexFromWorld_.apply(ray.origin);
    const Vec3d d = indexFromWorld_.applyLinear(ray.dir);  // not unit: t is world distance
    const Vec3d o = oIS - field_->lo().asVec3d();           // local: the samples span [0, dims-1]
    const openvdb::Coord dims = field_->dims();

    double t0 = ray.tMin, t1 = std::min(ray.tMax, hit.t);
    for (int a = 0; a < 3; ++a) {
        const double hiA = dims[a] - 1;
        if (d[a] == 0.0) {
            if (o[a] < 0.0 || o[a] > hiA) return false;
            continue;
        }
        double ta = (0.0 - o[a]) / d[a], tb = (hiA - o[a]) / d[a];
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    if (!(t0 < t1)) return false;

    // Amanatides-Woo traversal of the macrocells along [t0, t1].
    const double M = DenseField::kMacroSize;
    const openvdb::Coord mdims = field_->macroDims();
    const Vec3d start = o + d * t0;
    int cell[3], step[3];
    double tNext[3], tDelta[3];
    for (int a = 0; a < 3; ++a) {
        cell[a] = std::clamp(static_cast<int>(std::floor(start[a] / M)), 0, mdims[a] - 1);
        if (d[a] > 0.0) {
            step[a] = 1, tNext[a] = ((cell[a] + 1) * M - o[a]) / d[a], tDelta[a] = M / d[a];
        } else if (d[a] < 0.0) {
            step[a] = -1, tNext[a] = (cell[a] * M - o[a]) / d[a], tDelta[a] = -M / d[a];
        } else {
            step[a] = 0, tNext[a] = tDelta[a] = std::numeric_limits<double>::infinity();
        }
    }
    const double iso = settings_.isovalue;
    double tCur = t0;
    while (tCur < t1) {
        const int axis = tNext[0] < tNext[1] ? (tNext[0] < tNext[2] ? 0 : 2) : (tNext[1] < tNext[2] ? 1 : 2);
        const double tEnd = std::min(tNext[axis], t1);
        if (field_->macroMin(cell[0], cell[1], cell[2]) <= iso && iso <= field_->macroMax(cell[0], cell[1], cell[2])) {
            double tHit;
            if (findCrossing(oIS, d, tCur, tEnd, tHit)) {
                hit.t = tHit;
                hit.object = this;
                return true;
            }
        }
        tCur = tEnd;
        cell[axis] += step[axis];
        if (cell[axis] < 0 || cell[axis] >= mdims[axis]) break;
        tNext[axis] += tDelta[axis];
    }
    return false;
}

bool Isosurface::findCrossing(const Vec3d& o, const Vec3d& d, double t0, double t1, double& tHit) const {
    const double speed = d.length();  // voxels per unit of t
    const double iso = settings_.isovalue;
    const int n = std::max(1, static_cast<int>(std::ceil((t1 - t0) * speed / settings_.stepVoxels)));
    const double dt = (t1 - t0) / n;
    double ta = t0, fa = field_->sample(o + d * ta) - iso;
    for (int i = 1; i <= n; ++i) {
        double tb = i == n ? t1 : t0 + i * dt;
        double fb = field_->sample(o + d * tb) - iso;
        if ((fa > 0.0) != (fb > 0.0)) {
            for (int iter = 0; iter < 64 && (tb - ta) * speed > settings_.epsilonVoxels; ++iter) {
                const double tm = 0.5 * (ta + tb);
                const double fm = field_->sample(o + d * tm) - iso;
                if ((fm > 0.0) == (fa > 0.0)) ta = tm, fa = fm;
                else tb = tm, fb = fm;
            }
            tHit = 0.5 * (ta + tb);
            return true;
        }
        ta = tb, fa = fb;
    }
    return false;
}

void Isosurface::surface(const Ray& ray, Hit& hit) const {
    hit.pointWS = ray.at(hit.t);
    const Vec3d gIS = field_->gradient(indexFromWorld_.apply(hit.pointWS));
    Vec3d n = indexFromWorld_.pullBackGradient(gIS);
    if (settings_.insideAbove) n = -n;
    const double len = n.length();
    hit.normalWS = len > 0.0 ? n / len : -ray.dir;
    hit.color = material.color;
}

}  // namespace volt
