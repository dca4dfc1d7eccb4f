#pragma once
// Distribute::Bricks of api/Distributed.h (not part of the API): renderFramesAcross calls it.

#include "api/Rendering.h"
#include "util/Mpi.h"

namespace volt::api {

/// Each frame's largest volume cut into a brick a rank (render/Bricks.h); every rank renders its
/// brick's part of each camera ray, the parts merged by direct send and the image on rank 0.
FramesReport renderBricksAcross(Mpi& mpi, SceneFile& scene, int first, int last, FrameSink* sink,
                                const RenderOptions& options);

}  // namespace volt::api
