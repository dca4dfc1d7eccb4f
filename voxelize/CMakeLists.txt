volt_library(voxelize
  SOURCES Filter.cpp Primitives.cpp Thread.cpp SampleShape.cpp TriangleMesh.cpp MeshRepair.cpp
          WindingNumber.cpp Rims.cpp MeshDistance.cpp VoxelizeReport.cpp EdgeIndex.cpp Shell.cpp VoxelizeMesh.cpp MeshReader.cpp ObjReader.cpp
          PlyReader.cpp StlReader.cpp OffReader.cpp GltfReader.cpp MeshoptViews.cpp Morphology.cpp SwcReader.cpp
  DEPENDS volt::volume)
target_link_libraries(volt_voxelize PRIVATE meshoptimizer::meshoptimizer)
target_include_directories(volt_voxelize PRIVATE $<TARGET_PROPERTY:PkgConfig::TINYGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
# tinygltf and Draco behind a plugin that voxelize/GltfReader.cpp loads when it first reads glTF.
volt_plugin(volt_gltf SOURCES GltfPlugin.cpp DracoMesh.cpp DEPENDS PkgConfig::TINYGLTF PkgConfig::DRACO)
add_dependencies(volt_voxelize volt_gltf)
# CGAL compiles with -frounding-math, which keeps GCC from vectorizing floating point: only the
# files that use CGAL get it. Hole fairing solves with Eigen.
add_library(volt_voxelize_cgal OBJECT SelfIntersection.cpp HoleFill.cpp)
target_link_libraries(volt_voxelize_cgal PRIVATE volt::volume CGAL::CGAL CGAL::Eigen3_support)
target_include_directories(volt_voxelize_cgal PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(volt_voxelize PRIVATE volt_voxelize_cgal $<LINK_ONLY:CGAL::CGAL>)
# Lets GCC turn the triangle packets' selects into SIMD blends (Volt never enables FP traps).
set_source_files_properties(MeshDistance.cpp PROPERTIES COMPILE_OPTIONS -fno-trapping-math)
