# Volt's public API (docs/architecture.md, "The API"): what a program does with Volt, the calls
# every front end makes - the command line, the navigator, Python, MPI. Errors cross it as
# volt::Error only.
volt_library(api
  SOURCES Error.cpp Volumes.cpp Voxelize.cpp Models.cpp Meshes.cpp Scans.cpp Scenes.cpp Rendering.cpp Distributed.cpp DistributedBricks.cpp
  DEPENDS volt::render volt::csg volt::texture volt::voxelize)
