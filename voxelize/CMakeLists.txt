find_package(CGAL CONFIG REQUIRED)
# CGAL's own FindOpenMesh.cmake on the module path fails: ask for OpenMesh's config.
find_package(OpenMesh CONFIG REQUIRED)
pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)

volt_library(voxelize
  SOURCES Filter.cpp Primitives.cpp Thread.cpp SampleShape.cpp TriangleMesh.cpp MeshRepair.cpp
          WindingNumber.cpp MeshDistance.cpp SelfIntersection.cpp VoxelizeMesh.cpp MeshReader.cpp ObjReader.cpp
          OpenMeshReader.cpp GltfReader.cpp
  DEPENDS volt::volume PkgConfig::OIIO)
target_link_libraries(volt_voxelize PRIVATE CGAL::CGAL OpenMeshCore PkgConfig::TINYGLTF)
# OpenMesh's property containers default-construct vectors GCC cannot see initialized.
set_source_files_properties(OpenMeshReader.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
