volt_library(voxelize
  SOURCES Filter.cpp Primitives.cpp Thread.cpp SampleShape.cpp TriangleMesh.cpp MeshRepair.cpp
          WindingNumber.cpp MeshDistance.cpp SelfIntersection.cpp VoxelizeMesh.cpp MeshReader.cpp ObjReader.cpp
          OpenMeshReader.cpp GltfReader.cpp
  DEPENDS volt::volume)
target_link_libraries(volt_voxelize PRIVATE CGAL::CGAL OpenMeshCore PkgConfig::TINYGLTF)
# OpenMesh's property containers default-construct vectors GCC cannot see initialized.
set_source_files_properties(OpenMeshReader.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
