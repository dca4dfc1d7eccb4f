# A kind of object or light is a file under kinds/ and a row in SceneKinds.cpp (render/SceneKinds.h).
file(GLOB VOLT_SCENE_KINDS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kinds/*.cpp)
volt_library(render
  SOURCES Camera.cpp BrickField.cpp RegionSources.cpp Geometry.cpp Image.cpp Isosurface.cpp IsosurfaceLanes.cpp BatchLanes.cpp CompositeLanes.cpp ExtremeLanes.cpp MeshObject.cpp SeenVolume.cpp PointProjection.cpp ExtremeProjection.cpp AverageProjection.cpp Compositing.cpp PacketWalk.cpp StepOpacity.cpp TransferFunction.cpp VolumeMix.cpp Renderer.cpp Bricks.cpp
          SceneBuild.cpp Frames.cpp SceneFile.cpp SceneDocument.cpp Keyframes.cpp SceneKinds.cpp TomlReader.cpp ${VOLT_SCENE_KINDS}
  DEPENDS volt::volume volt::mesh PkgConfig::TOMLPP)
# Embree's headers only: render/MeshObject.cpp loads the library when a scene first has a mesh.
target_include_directories(volt_render PRIVATE $<TARGET_PROPERTY:embree,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(volt_render PRIVATE ${CMAKE_DL_LIBS})
# The same bits on every CPU path (render/StepOpacity.cpp, render/PacketWalk.cpp), and the lanes'
# march, the composite's batches and its packets, and the maximum's lanes the same as one ray's
# (render/IsosurfaceLanes.cpp, render/BatchLanes.cpp, render/CompositeLanes.cpp,
# render/ExtremeLanes.cpp): no fused multiply-adds.
set_source_files_properties(StepOpacity.cpp PacketWalk.cpp IsosurfaceLanes.cpp BatchLanes.cpp CompositeLanes.cpp ExtremeLanes.cpp PROPERTIES COMPILE_OPTIONS -ffp-contract=off)
