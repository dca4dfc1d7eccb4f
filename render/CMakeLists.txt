volt_library(render
  SOURCES Affine.cpp Camera.cpp DenseField.cpp Image.cpp Isosurface.cpp Renderer.cpp Scene.cpp
          SceneFile.cpp TomlReader.cpp
  DEPENDS volt::volume PkgConfig::TOMLPP)
