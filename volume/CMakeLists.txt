volt_library(volume
  SOURCES AtomicFile.cpp DeferredLeaves.cpp InputChecks.cpp PngWriter.cpp MemoryBudget.cpp QuietStderr.cpp Volume.cpp VolumeFile.cpp VolumeInfo.cpp Progress.cpp Suggest.cpp ImageFiles.cpp Plugin.cpp
          VdbCheck.cpp ScanArray.cpp ScanImport.cpp NiftiReader.cpp InrReader.cpp SlcReader.cpp TiffReader.cpp
  DEPENDS OpenVDB::openvdb TBB::tbb ZLIB::ZLIB ${CMAKE_DL_LIBS})

# OpenImageIO behind a plugin that volume/ImageFiles.cpp loads on first use (volume/Plugin.h).
volt_plugin(volt_oiio SOURCES OiioPlugin.cpp DEPENDS PkgConfig::OIIO)
add_dependencies(volt_volume volt_oiio)
