volt_library(util
  SOURCES AtomicFile.cpp CpuPath.cpp InputChecks.cpp MemoryBudget.cpp Plugin.cpp PngWriter.cpp Progress.cpp QuietStderr.cpp ScalarType.cpp
          Suggest.cpp TextCursor.cpp WholeFile.cpp ImageFiles.cpp VideoFile.cpp LargeStack.cpp BoxTree.cpp Mpi.cpp
  DEPENDS ZLIB::ZLIB ${CMAKE_DL_LIBS})

# OpenImageIO behind a plugin that ImageFiles.cpp loads on first use (util/Plugin.h).
volt_plugin(volt_oiio SOURCES OiioPlugin.cpp DEPENDS PkgConfig::OIIO)
add_dependencies(volt_util volt_oiio)

# FFmpeg's libraries behind a plugin that VideoFile.cpp loads when a video is first written.
volt_plugin(volt_video SOURCES VideoPlugin.cpp DEPENDS PkgConfig::FFMPEG)
add_dependencies(volt_util volt_video)

# MPI behind a plugin that util/Mpi.cpp loads when mpirun started the process.
if(MPI_CXX_FOUND)
  volt_plugin(volt_mpi SOURCES MpiPlugin.cpp DEPENDS MPI::MPI_CXX)
  add_dependencies(volt_util volt_mpi)
endif()
