// Distribute::Bricks (api/Distributed.h): each rank renders its brick's part of every camera ray
// (render/Bricks.h), and the parts are merged by direct send - rank r takes every rank's parts
// of its strip of rows, merges them sample by sample, and sends rank 0 the strip's pixels.
#include "api/DistributedBricks.h"

#include "api/RenderSetup.h"
#include "render/Bricks.h"
#include "render/Scene.h"

#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <optional>
#include <stdexcept>
#include <vector>

namespace volt::api {
namespace {

constexpr int kCountTag = 20, kPartsTag = 21, kStripTag = 22;

// A sample's part, and which sample of the strip of rows it is (row by row, x, then the sample).
struct Part {
    std::uint32_t sample;
    RayPart part;
};

// Rows [rowsOf(r), rowsOf(r + 1)) are rank r's to merge.
int rowsOf(int rank, int ranks, int height) { return int(static_cast<long long>(height) * rank / ranks); }

}  // namespace

FramesReport renderBricksAcross(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink,
                                const RenderOptions& o) {
    FramesReport report;
    const Clock::time_point start = Clock::now();
    const int rank = mpi.rank(), ranks = mpi.size();
    const bool root = rank == 0;
    RenderControl base;
    mpi.agree([&] { base = prepare(scene, o); });
    for (int f = first; f <= last; ++f) {
        const Clock::time_point frameStart = Clock::now();
        std::optional<Scene> built;
        BrickPlan plan;
        mpi.agree([&] {
            const SceneDesc desc = scene.frame(f);
            built.emplace(scene.build(desc));
            plan = planBricks(*built, ranks, desc.file.string());
            const double stripSamples = double(built->image.width) * built->image.samples *
                                        std::ceil(double(built->image.height) / ranks);
            if (stripSamples >= 4294967296.0)  // Part::sample
                throw std::runtime_error(desc.file.string() + ": --distribute bricks: more than 2^32 samples in a "
                                         "rank's strip of rows; use more ranks or fewer samples");
            if (root) sink->expect(built->image.width, built->image.height);
        });
        if (root && f == first) {
            report.notes = built->notes, report.details = built->details;
            std::size_t least = ~std::size_t(0), most = 0;
            for (const Brick& b : plan.bricks) least = std::min(least, b.leaves), most = std::max(most, b.leaves);
            report.notes.push_back("--distribute bricks: " + plan.volume + " cut into " +
                                   std::to_string(plan.bricks.size()) + " bricks of " + std::to_string(least) +
                                   (most > least ? " to " + std::to_string(most) : "") + " leaves");
        }
        const int width = built->image.width, height = built->image.height, spp = built->image.samples;
        const Vec3 background = built->render.background;
        built->render.background = Vec3(0.0);  // each part's own light alone; the merge adds it

        // This rank's parts of the samples' rays that saw something, by the strip of rows (one a
        // rank) that holds them, kept by each thread as it renders: a rank holds and sends what its
        // brick shows, not an image.
        const std::size_t perRow = std::size_t(width) * spp;
        std::vector<int> owner(static_cast<std::size_t>(height));
        for (int r = 0; r < ranks; ++r)
            std::fill(owner.begin() + rowsOf(r, ranks, height), owner.begin() + rowsOf(r + 1, ranks, height), r);
        using Strips = std::vector<std::vector<Part>>;
        tbb::enumerable_thread_specific<Strips> found([&] { return Strips(static_cast<std::size_t>(ranks)); });
        RenderControl control = base;
        control.tileDone = nullptr;  // render() keeps no pixels here (the parts are the output)
        const Brick* brick = rank < int(plan.bricks.size()) ? &plan.bricks[std::size_t(rank)] : nullptr;
        control.cutCameraRay = [&](Ray& ray) {
            if (brick)
                brick->cut(plan.indexFromWorld, ray);
            else
                ray.tMax = ray.tMin;
        };
        control.sampleDone = [&](int x, int y, int s, const Ray& ray, const Vec3& color, const SampleSeen& seen) {
            if (seen.through >= 1.0 && color == Vec3(0.0)) return;  // nothing of this ray is in the brick
            const int r = owner[std::size_t(y)];
            Part p;
            p.sample = std::uint32_t(std::size_t(y - rowsOf(r, ranks, height)) * perRow + std::size_t(x) * spp +
                                     std::size_t(s));
            for (int c = 0; c < 3; ++c) p.part.color[c] = float(color[c]);
            p.part.through = float(seen.through), p.part.tIn = float(ray.tMin), p.part.key = float(seen.key);
            found.local()[std::size_t(r)].push_back(p);
        };
        mpi.agree([&] {
            inArena(o.threads, [&] { return render(*built, root && o.terminalProgress ? "render" : "", &control); });
        });
        if (f == last) built.reset(), scene.releaseVolumes();  // their memory for the parts and the image

        // Direct send: a ring of exchanges, each rank's parts of a strip (in sample order) to the
        // rank that merges it, first their count.
        const Clock::time_point merging = Clock::now();
        float sent[2] = {0.0f, 0.0f};  // bytes of parts to other ranks, and of pixels to rank 0
        const int y0 = rowsOf(rank, ranks, height), y1 = rowsOf(rank + 1, ranks, height);
        Strips received(static_cast<std::size_t>(ranks));
        for (int step = 0; step < ranks; ++step) {
            const int to = (rank + step) % ranks, from = (rank - step + ranks) % ranks;
            std::vector<Part> out;
            for (Strips& mine : found) {
                std::vector<Part>& theirs = mine[std::size_t(to)];
                out.insert(out.end(), theirs.begin(), theirs.end());
                std::vector<Part>().swap(theirs);
            }
            tbb::parallel_sort(out.begin(), out.end(), [](const Part& a, const Part& b) { return a.sample < b.sample; });
            if (step == 0) {
                received[std::size_t(rank)] = std::move(out);
                continue;
            }
            std::uint64_t count = out.size(), incoming = 0;
            mpi.exchange(&count, sizeof count, to, &incoming, sizeof incoming, from, kCountTag);
            std::vector<Part>& in = received[std::size_t(from)];
            in.resize(incoming);
            sent[0] += float(out.size() * sizeof(Part));
            mpi.exchange(out.data(), out.size() * sizeof(Part), to, in.data(), in.size() * sizeof(Part), from,
                         kPartsTag);
        }

        const Clock::time_point exchanged = Clock::now();
        // Each sample merged, then the pixel as one process makes it: the mean of its samples'
        // colors over the background, its coverage the share of samples that saw something. Rank
        // 0 merges into the image, the others into their strip of it, which they send rank 0.
        const std::size_t pixelCount = std::size_t(y1 - y0) * width;
        std::vector<float> rgb(pixelCount * 3), alpha(pixelCount);
        float* outRgb = rgb.data();
        float* outAlpha = alpha.data();
        std::vector<std::size_t> next(static_cast<std::size_t>(ranks), 0);  // each rank's first part not yet merged
        std::vector<RayPart> parts;
        for (std::size_t i = 0; i < pixelCount; ++i) {
            double sum[3] = {0.0, 0.0, 0.0};
            int hits = 0;
            for (int s = 0; s < spp; ++s) {
                const std::uint32_t sample = std::uint32_t(i * spp + std::size_t(s));
                parts.clear();
                for (int r = 0; r < ranks; ++r) {
                    const std::vector<Part>& theirs = received[std::size_t(r)];
                    std::size_t& at = next[std::size_t(r)];
                    if (at < theirs.size() && theirs[at].sample == sample) parts.push_back(theirs[at++].part);
                }
                const RayPart whole = mergeParts(parts.data(), int(parts.size()), plan.merge);
                for (int c = 0; c < 3; ++c) sum[c] += double(whole.color[c]) + background[c] * double(whole.through);
                hits += whole.through < 1.0f;
            }
            for (int c = 0; c < 3; ++c) outRgb[i * 3 + std::size_t(c)] = float(sum[c] / spp);
            outAlpha[i] = float(hits) / float(spp);
        }
        received = {};
        const double mergeSeconds = since(exchanged), exchangeSeconds = std::chrono::duration<double>(exchanged - merging).count();

        // The strips to rank 0, into the image.
        Image image(root ? width : 0, root ? height : 0);
        if (!root) {
            sent[1] = float((rgb.size() + alpha.size()) * sizeof(float));
            mpi.send(rgb.data(), rgb.size() * sizeof(float), 0, kStripTag);
            mpi.send(alpha.data(), alpha.size() * sizeof(float), 0, kStripTag);
        } else {
            std::copy(rgb.begin(), rgb.end(), image.rgb.begin() + std::ptrdiff_t(y0) * width * 3);
            std::copy(alpha.begin(), alpha.end(), image.alpha.begin() + std::ptrdiff_t(y0) * width);
            std::vector<float>().swap(rgb), std::vector<float>().swap(alpha);
            for (int r = 1; r < ranks; ++r) {
                const std::size_t at = std::size_t(rowsOf(r, ranks, height)) * width,
                                  n = std::size_t(rowsOf(r + 1, ranks, height)) * width - at;
                mpi.receive(image.rgb.data() + at * 3, n * 3 * sizeof(float), r, kStripTag);
                mpi.receive(image.alpha.data() + at, n * sizeof(float), r, kStripTag);
            }
        }
        // What crossed the network, for --verbose (docs/distributed.md's projection is made of it).
        const double gatherSeconds = since(exchanged) - mergeSeconds;
        mpi.sumToRoot(sent, 2);
        if (root && f == first) {
            char line[240];
            std::snprintf(line, sizeof line,
                          "--distribute bricks: %.1f MB of ray parts exchanged, %.1f MB of pixels sent to rank 0; rank "
                          "0: exchange %.3f s (with waiting for the others' renders), merge %.3f s, gather %.3f s",
                          sent[0] / 1e6, sent[1] / 1e6, exchangeSeconds, mergeSeconds, gatherSeconds);
            report.details.push_back(line);
        }
        mpi.agree([&] {
            if (root) sink->add(f, image);
        });
        report.seconds.push_back(since(frameStart));
        if (o.frameDone) o.frameDone(f, f - first + 1);
    }
    mpi.agree([&] {
        if (root) sink->finish();
    });
    report.total = since(start);
    return report;
}

}  // namespace volt::api
