#pragma once
// Rendering across the ranks of an MPI job (util/Mpi.h): the frames api::renderFrames makes, the
// work shared out and the images gathered on rank 0, which alone writes them. Every rank calls it
// with the same scene file and range.
//
//   Distribute::Tiles   every rank builds each frame's scene; the image's tiles are dealt out one
//                       at a time from a counter on rank 0 (a rank that is faster takes more),
//                       and the ranks' tiles summed into rank 0's image: byte for byte the image
//                       one process renders (the same tiles, each rendered whole by one rank;
//                       an adaptive render merges its first pass on every rank between passes).
//   Distribute::Frames  frame f is rank (f - first) mod N's, whole; the others send theirs to
//                       rank 0 in order.
//   Distribute::Bricks  the scene's largest volume cut into a brick a rank of about equal stored
//                       content (render/Bricks.h); each rank reads and renders only its brick's
//                       part of every camera ray, and the parts are merged sample by sample
//                       (direct send: each rank merges a strip of rows): within rounding of one
//                       process's image. Scenes whose rays leave a brick (shadows, reflections)
//                       are refused in one line.
//
//   volt::Mpi& mpi = volt::Mpi::world();
//   std::unique_ptr<volt::FrameSink> sink;                   // rank 0's only
//   mpi.agree([&] { if (mpi.rank() == 0) sink = volt::api::openFrames("f-%04d.png", 0, 59, 24); });
//   volt::api::renderFramesAcross(mpi, scene, 0, 59, sink.get(), {}, volt::api::Distribute::Tiles);
//
// Errors: a scene that fails to build on any rank, or a render that fails on one, ends the call
// on every rank - rank 0 throws the lowest failing rank's error, the others ErrorElsewhere.

#include "api/Rendering.h"
#include "util/Mpi.h"

namespace volt::api {

enum class Distribute { Tiles, Frames, Bricks };

/// `sink` on rank 0 (ignored elsewhere). The report is rank 0's: each frame's time is from its
/// build (or the previous frame) to its image in the sink.
FramesReport renderFramesAcross(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink,
                                const RenderOptions& options, Distribute how);

}  // namespace volt::api
