# Triangle meshes: their readers (one row a format, mesh/MeshReader.cpp), repair, rims and hole
# patches, winding numbers, distances and shells. Below voxelize/ and render/.
volt_library(mesh
  SOURCES TriangleMesh.cpp MeshReader.cpp MeshWriter.cpp IsosurfaceMesh.cpp ObjReader.cpp PlyReader.cpp StlReader.cpp OffReader.cpp GltfReader.cpp
          MeshoptViews.cpp MeshRepair.cpp Rims.cpp EdgeIndex.cpp WindingNumber.cpp MeshDistance.cpp Shell.cpp
  DEPENDS volt::volume)
target_link_libraries(volt_mesh PRIVATE meshoptimizer::meshoptimizer)
target_include_directories(volt_mesh PRIVATE $<TARGET_PROPERTY:PkgConfig::TINYGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
# tinygltf and Draco behind a plugin that mesh/GltfReader.cpp loads when it first reads glTF.
volt_plugin(volt_gltf SOURCES GltfPlugin.cpp DracoMesh.cpp DEPENDS PkgConfig::TINYGLTF PkgConfig::DRACO)
add_dependencies(volt_mesh volt_gltf)
# CGAL compiles with -frounding-math, which keeps GCC from vectorizing floating point: only the
# files that use CGAL get it. Hole fairing solves with Eigen.
add_library(volt_mesh_cgal OBJECT SelfIntersection.cpp HoleFill.cpp)
target_link_libraries(volt_mesh_cgal PRIVATE volt::volume CGAL::CGAL CGAL::Eigen3_support)
target_include_directories(volt_mesh_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(volt_mesh PRIVATE volt_mesh_cgal $<LINK_ONLY:CGAL::CGAL>)
# Lets GCC turn the triangle packets' selects into SIMD blends (Volt never enables FP traps).
set_source_files_properties(MeshDistance.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
