volt_library(csg
  SOURCES Evaluate.cpp Functions.cpp Solid.cpp SampleSolid.cpp CsgVolume.cpp Distances.cpp Profile.cpp
  DEPENDS volt::lang volt::voxelize)
