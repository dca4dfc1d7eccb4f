volt_library(render
  SOURCES Affine.cpp Camera.cpp BrickField.cpp Geometry.cpp Image.cpp Isosurface.cpp MeshObject.cpp Projection.cpp TransferFunction.cpp VolumeMix.cpp Renderer.cpp
          Scene.cpp SceneFile.cpp TomlReader.cpp
  DEPENDS volt::volume volt::voxelize PkgConfig::TOMLPP)
target_link_libraries(volt_render PRIVATE embree)
