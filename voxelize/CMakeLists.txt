volt_library(voxelize
  SOURCES Filter.cpp Sphere.cpp SampleShape.cpp
  DEPENDS volt::volume)
