volt_library(volume
  SOURCES AtomicFile.cpp DeferredLeaves.cpp InputChecks.cpp PngWriter.cpp MemoryBudget.cpp QuietStderr.cpp Volume.cpp VolumeFile.cpp VolumeInfo.cpp Progress.cpp Suggest.cpp ImageFiles.cpp
          VdbCheck.cpp ScanArray.cpp ScanImport.cpp NiftiReader.cpp InrReader.cpp SlcReader.cpp TiffReader.cpp
  DEPENDS OpenVDB::openvdb TBB::tbb ZLIB::ZLIB ${CMAKE_DL_LIBS})

# OpenImageIO behind a plugin that volume/ImageFiles.cpp loads on first use, beside the executables.
add_library(volt_oiio MODULE OiioPlugin.cpp)
target_include_directories(volt_oiio PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(volt_oiio PRIVATE PkgConfig::OIIO)
set_target_properties(volt_oiio PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin PREFIX "lib")
add_dependencies(volt_volume volt_oiio)
