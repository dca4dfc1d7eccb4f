volt_library(voxelize
  SOURCES Filter.cpp Primitives.cpp Thread.cpp SampleShape.cpp
  DEPENDS volt::volume)
