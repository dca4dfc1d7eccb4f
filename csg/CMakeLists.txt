volt_library(csg
  SOURCES Parser.cpp Evaluate.cpp Functions.cpp CsgVolume.cpp
  DEPENDS volt::voxelize)
