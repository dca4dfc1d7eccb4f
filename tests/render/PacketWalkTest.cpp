// Packets of camera rays (render/PacketWalk.h, Scene::intersectPacket, Embree's 16-ray test for
// meshes): each ray of a packet hits what it hits alone, at the same place, from cameras on every side, perspective and
// orthographic, over a ball beside a wall thinner than a macrocell; the packet's start lies before
// every ray's hit and moves most rays past the empty space in front.
#include "csg/CsgVolume.h"
#include "render/Camera.h"
#include "render/Geometry.h"
#include "render/Isosurface.h"
#include "render/MeshObject.h"
#include "render/PacketWalk.h"
#include "render/Renderer.h"
#include "render/Scene.h"
#include "support/TestMeshes.h"
#include "volume/Affine.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>

namespace volt {
namespace {

// A ball beside a wall 1.5 voxels thick, off the macrocell lattice.
const Volume& model() {
    static const Volume v = csg::buildVolume(lang::inlineSource(
        "union(translate([-9, 0.3, 0.7], sphere(10)), translate([11.2, 0, 0], box([1.5, 30, 24])))"));
    return v;
}

std::shared_ptr<const Isosurface> isosurface() {
    static const auto iso = std::make_shared<const Isosurface>(
        std::make_shared<const BrickField>(model().density, std::size_t(1) << 30),
        Affine::fromTransform(model().transform()), IsosurfaceSettings{});
    return iso;
}

struct View {
    CameraDesc camera;
    const char* name;
};

std::vector<View> views() {
    std::vector<View> v;
    const Vec3 eyes[] = {{0, 5, -70}, {0, -8, 70}, {75, 10, 3}, {-75, -4, 2}, {3, 80, 5}, {-2, -80, 6}, {50, 45, -40}};
    for (const Vec3& eye : eyes) {
        CameraDesc c;
        c.eye = eye;
        c.lookAt = Vec3(1, 0, 0.5);
        c.up = std::abs(eye[1]) > 70 ? Vec3(0, 0, 1) : Vec3(0, 1, 0);
        c.fovDegrees = 45;
        v.push_back({c, "perspective"});
        c.type = CameraDesc::Type::Orthographic;
        c.height = 50;
        v.push_back({c, "orthographic"});
    }
    return v;
}

// Every 4x4 block of a 64x64 image, one jittered ray a pixel.
template <typename F>
void eachPacket(const Camera& camera, F f) {
    for (int by = 0; by < 64; by += 4)
        for (int bx = 0; bx < 64; bx += 4) {
            Ray rays[kPacket];
            for (int p = 0; p < kPacket; ++p)
                rays[p] = camera.generate(bx + p % 4 + 0.25 + 0.5 * ((p * 7) % 3) / 2.0, by + p / 4 + 0.5);
            f(rays);
        }
}

TEST(PacketWalk, EachRayOfAPacketHitsWhatItHitsAlone) {
    const auto iso = isosurface();
    for (const View& view : views()) {
        const Camera camera(view.camera, 64, 64);
        int hits = 0, mismatches = 0;
        double worst = 0.0;
        eachPacket(camera, [&](const Ray* rays) {
            Hit together[kPacket];
            bool found[kPacket] = {};
            int which[kPacket];
            for (int p = 0; p < kPacket; ++p) which[p] = p;
            iso->intersectPacket(rays, together, which, kPacket, found);
            for (int p = 0; p < kPacket; ++p) {
                Hit alone;
                const bool hit = iso->intersect(rays[p], alone);
                if (hit != found[p]) {
                    ++mismatches;
                    continue;
                }
                if (!hit) continue;
                ++hits;
                worst = std::max(worst, std::abs(alone.t - together[p].t));
            }
        });
        EXPECT_EQ(mismatches, 0) << view.name << " from " << view.camera.eye;
        EXPECT_GT(hits, 300) << view.name << " from " << view.camera.eye;
        // Both refine the same crossing to 1e-3 voxel (the voxel is 1 here).
        EXPECT_LT(worst, 2e-3) << view.name << " from " << view.camera.eye;
    }
}

// Rays that no packet walk can share (render/PacketWalk.h: its start would move where a march
// samples) - from points all over the model's box to all sides, as shadow rays (any hit) and as
// rays whose search ends inside the box (another object's hit nearer) - marched in vector lanes
// (render/IsosurfaceLanes.cpp: the bricks are copied) find the same crossings as each ray alone,
// to the bit. Batches of up to kBatch rays, so that lanes whose ray is done take another.
TEST(PacketWalk, IncoherentRaysInLanesFindWhatEachFindsAlone) {
    const auto iso = isosurface();
    const openvdb::BBoxd box = iso->boundsWS();
    std::uint32_t state = 12345;
    auto uniform = [&state] {
        state = state * 1664525u + 1013904223u;
        return (state >> 8) * (1.0 / 16777216.0);
    };
    int found = 0, cut = 0, total = 0;
    for (int packet = 0; packet < 400; ++packet) {
        const bool anyHit = packet % 2 == 0;
        const int n = packet % 4 == 1 ? kPacket : 1 + packet * 7 % kBatch;
        Ray rays[kBatch];
        Hit together[kBatch];
        double ends[kBatch];
        bool hit[kBatch] = {};
        int which[kBatch];
        for (int p = 0; p < n; ++p) {
            Vec3 o, d;
            for (int a = 0; a < 3; ++a)
                o[a] = box.min()[a] + (box.max()[a] - box.min()[a]) * (1.4 * uniform() - 0.2),
                d[a] = 2.0 * uniform() - 1.0;
            // Two rays of each packet from the box's center, opposite on every axis: no packet walk
            // is shared.
            if (p % kPacket < 2) o = box.getCenter(), d = Vec3(p % kPacket == 0 ? 1.0 : -1.0) + d * 0.5;
            rays[p] = Ray{o, d.unitSafe(), 0.0};
            rays[p].anyHit = anyHit;
            // Every third ray's search ends early, as where another object is nearer.
            ends[p] = p % 3 == 0 ? 5.0 + 30.0 * uniform() : std::numeric_limits<double>::infinity();
            together[p].t = ends[p];
            which[p] = p;
        }
        iso->intersectPacket(rays, together, which, n, hit);
        for (int p = 0; p < n; ++p) {
            Hit alone;
            alone.t = ends[p];
            ++total;
            ASSERT_EQ(iso->intersect(rays[p], alone), hit[p]) << "packet " << packet << " ray " << p;
            if (!hit[p]) continue;
            ++found;
            cut += p % 3 == 0;
            EXPECT_EQ(alone.t, together[p].t) << "packet " << packet << " ray " << p;
        }
    }
    EXPECT_GT(found, total / 10);
    EXPECT_GT(cut, 100);
}

TEST(PacketWalk, APacketStartsBeforeEveryHitAndPastMostEmptySpace) {
    const auto iso = isosurface();
    const BrickField field(model().density, std::size_t(1) << 30);
    const Affine indexFromWorld = Affine::fromTransform(model().transform()).inverse();
    const openvdb::Vec3d lo = field.lo().asVec3d(), hi = lo + field.dims().asVec3d() - openvdb::Vec3d(1.0);
    for (const View& view : views()) {
        const Camera camera(view.camera, 64, 64);
        int wanted = 0, moved = 0, walked = 0, packets = 0;
        eachPacket(camera, [&](const Ray* rays) {
            PacketRay packet[kPacket];
            for (int p = 0; p < kPacket; ++p) {
                packet[p].o = indexFromWorld.apply(rays[p].origin);
                packet[p].d = indexFromWorld.applyLinear(rays[p].dir);
                packet[p].t0 = 0.0, packet[p].t1 = 1e9;
                if (!clipToBox(packet[p].o, packet[p].d, lo, hi, packet[p].t0, packet[p].t1))
                    packet[p].t0 = 1.0, packet[p].t1 = 0.0;
            }
            double start[kPacket];
            ++packets;
            if (!packetStarts(
                    field, packet, kPacket, [](const BrickField::Block& b) { return b.lo > 0.5f || 0.5f > b.hi; },
                    start))
                return;
            ++walked;
            for (int p = 0; p < kPacket; ++p) {
                if (packet[p].t0 > packet[p].t1) {
                    EXPECT_EQ(start[p], std::numeric_limits<double>::infinity());
                    continue;
                }
                ++wanted;
                EXPECT_GE(start[p], packet[p].t0);
                moved += start[p] > packet[p].t0 + 1.0;  // by more than a voxel (speed 1: world = index)
                Hit hit;
                if (iso->intersect(rays[p], hit)) {
                    EXPECT_LE(start[p], hit.t) << view.name << " ray " << p;
                }
            }
        });
        EXPECT_GT(walked, packets * 9 / 10) << view.name << " from " << view.camera.eye;
        EXPECT_GT(moved, wanted / 2) << view.name << " from " << view.camera.eye;
    }
}

// Shadow rays leave the surface from their first macrocell on, so a packet of them is not walked
// (packetStarts() says so at the first slab, before coming down the levels); walked, every ray
// would start where it is. Checked against that walk: the packet's first slab holds the surface.
TEST(PacketWalk, APacketOfRaysLeavingTheSurfaceIsNotWalked) {
    const auto iso = isosurface();
    const BrickField field(model().density, std::size_t(1) << 30);
    const Affine indexFromWorld = Affine::fromTransform(model().transform()).inverse();
    const openvdb::Vec3d lo = field.lo().asVec3d(), hi = lo + field.dims().asVec3d() - openvdb::Vec3d(1.0);
    const Vec3 light(-40, 60, -90);
    auto skip = [](const BrickField::Block& b) { return b.lo > 0.5f || 0.5f > b.hi; };
    int packets = 0, walked = 0;
    for (const View& view : views()) {
        const Camera camera(view.camera, 64, 64);
        eachPacket(camera, [&](const Ray* rays) {
            PacketRay packet[kPacket];
            int n = 0;
            for (int p = 0; p < kPacket; ++p) {
                Hit hit;
                if (!iso->intersect(rays[p], hit)) continue;
                iso->surface(rays[p], hit);
                const Vec3 normal = hit.normalWS.dot(rays[p].dir) < 0.0 ? hit.normalWS : -hit.normalWS;
                const Vec3 from = hit.pointWS + normal * 1e-4, toward = (light - from).unitSafe();
                PacketRay& r = packet[n++];
                r.o = indexFromWorld.apply(from), r.d = indexFromWorld.applyLinear(toward);
                r.t0 = 1e-4, r.t1 = (light - from).length();
                if (!clipToBox(r.o, r.d, lo, hi, r.t0, r.t1)) r.t0 = 1.0, r.t1 = 0.0;
            }
            if (n < kPacket) return;  // whole packets on the surface only
            ++packets;
            double start[kPacket];
            walked += packetStarts(field, packet, n, skip, start);
        });
    }
    EXPECT_GT(packets, 100);
    EXPECT_LT(walked, packets / 20) << walked << " of " << packets << " packets walked";
}

TEST(PacketWalk, ASceneFindsThePacketsClosestHitsAsItFindsEachRays) {
    Scene scene{ImageDesc{}, RenderDesc{}, Camera(CameraDesc{}, 64, 64), {}, {}, {}, {}, {}, {}, {}};
    scene.add(std::make_unique<Isosurface>(std::make_shared<const BrickField>(model().density, std::size_t(1) << 30),
                                           Affine::fromTransform(model().transform()), IsosurfaceSettings{}));
    scene.add(std::make_unique<SphereObject>(Affine::translation(Vec3(-9, 12, -6)), 6.0));
    scene.add(std::make_unique<PlaneObject>(Affine{}, Vec3(0, -16, 0), Vec3(0, 1, 0)));
    // A torus mesh (Embree's 16-ray test), scaled and turned, around the ball.
    scene.add(std::make_unique<MeshObject>(Affine::fromTRS(Vec3(-9, 0.3, 0.7), Vec3(70, 10, 0), Vec3(1.0, 1.3, 1.0)),
                                           test::torusMesh(15.0, 2.0, 48, 16)));
    int meshHits = 0;
    for (const View& view : views()) {
        const Camera camera(view.camera, 64, 64);
        int objects[4] = {};
        eachPacket(camera, [&](const Ray* rays) {
            Hit together[kPacket];
            bool found[kPacket];
            scene.intersectPacket(rays, together, found, kPacket);
            for (int p = 0; p < kPacket; ++p) {
                Hit alone;
                ASSERT_EQ(scene.intersect(rays[p], alone), found[p]);
                if (!found[p]) continue;
                EXPECT_EQ(alone.object, together[p].object);
                EXPECT_NEAR(alone.t, together[p].t, 2e-3);
                if (alone.object == scene.objects[3].get()) {  // Embree's packet and single-ray tests agree
                    EXPECT_EQ(alone.part, together[p].part);
                    EXPECT_NEAR(alone.u, together[p].u, 1e-4);
                }
                for (int o = 0; o < 4; ++o) objects[o] += alone.object == scene.objects[o].get();
            }
        });
        meshHits += objects[3];
        if (view.camera.eye[1] > -16) {  // above the plane
            EXPECT_GT(objects[0], 100) << view.name << " from " << view.camera.eye;
        }
    }
    EXPECT_GT(meshHits, 1000);
}

// The renderer's batches of camera rays (render/Renderer.cpp: a block's samples, or the samples of
// several blocks, traced together, and the shadow and reflected rays of their hits) color each
// pixel as its rays traced one at a time do. Tiles of one pixel (a batch of one ray: no packet)
// against tiles of 7 (blocks cut short at each tile's edges) and the default, at 1, 2, 3 and 5
// samples a pixel, with a shadowing light and a mirror plane.
TEST(PacketWalk, BatchesOfBlocksAndSamplesColorEachPixelAsItsRaysAlone) {
    const View view = views()[12];  // perspective, from above and aside
    for (const int samples : {1, 2, 3, 5}) {
        const int width = 30, height = 22;
        Scene scene{ImageDesc{width, height, samples}, RenderDesc{}, Camera(view.camera, width, height),
                    {Light{}}, {}, {}, {}, {}, {}, {}};
        scene.lights[0].position = Vec3(40, 90, -60);
        scene.add(std::make_unique<Isosurface>(
            std::make_shared<const BrickField>(model().density, std::size_t(1) << 30),
            Affine::fromTransform(model().transform()), IsosurfaceSettings{}));
        scene.add(std::make_unique<SphereObject>(Affine::translation(Vec3(-9, 12, -6)), 6.0));
        scene.add(std::make_unique<PlaneObject>(Affine{}, Vec3(0, -16, 0), Vec3(0, 1, 0)));
        scene.objects[1]->material.reflection = 0.3;
        scene.objects[2]->material.reflection = 0.4;
        RenderControl alone, sevens, defaults;
        alone.tileSize = 1, sevens.tileSize = 7;
        const Image want = render(scene, "", &alone);
        int lit = 0;
        for (const float a : want.alpha) lit += a > 0.0f;
        EXPECT_GT(lit, width * height / 2) << samples << " samples";
        for (const RenderControl* control : {&sevens, &defaults}) {
            const Image got = render(scene, "", control);
            double worst = 0.0;
            for (std::size_t i = 0; i < want.rgb.size(); ++i)
                worst = std::max(worst, double(std::abs(got.rgb[i] - want.rgb[i])));
            EXPECT_EQ(got.alpha, want.alpha) << samples << " samples";
            // The hits of a packet's march are the same to 2e-3 voxels (above).
            EXPECT_LT(worst, 1e-3) << samples << " samples, tiles of " << control->tileSize;
        }
    }
}

}  // namespace
}  // namespace volt
