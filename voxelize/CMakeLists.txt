# Volume sampling: filters, the band sampler, primitives and screw threads, meshes made volumes
# (voxelize/VoxelizeMesh.h) and neuron morphologies.
volt_library(voxelize
  SOURCES Filter.cpp Primitives.cpp ScrewThread.cpp SampleShape.cpp VoxelizeReport.cpp VoxelizeMesh.cpp
          Morphology.cpp SwcReader.cpp VoxelizeMorphology.cpp
  DEPENDS volt::mesh)
