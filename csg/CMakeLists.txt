volt_library(csg
  SOURCES Parser.cpp Evaluate.cpp Functions.cpp Solid.cpp SampleSolid.cpp CsgVolume.cpp
  DEPENDS volt::voxelize)
