volt_library(texture
  SOURCES Noise.cpp Procedural.cpp ImageTexture.cpp TextureFunctions.cpp Bake.cpp
  DEPENDS volt::lang volt::volume)
