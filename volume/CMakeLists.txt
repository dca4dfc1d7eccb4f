# A scan format is a reader under readers/ and a row in ScanImport.cpp (volume/ScanImport.h).
file(GLOB VOLT_SCAN_READERS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/readers/*.cpp)
volt_library(volume
  SOURCES Affine.cpp DicomCheck.cpp DeferredLeaves.cpp Volume.cpp VolumeFile.cpp VolumeInfo.cpp VdbCheck.cpp ScanArray.cpp ScanImport.cpp
          ${VOLT_SCAN_READERS}
  DEPENDS volt::util OpenVDB::openvdb TBB::tbb ZLIB::ZLIB)

# GDCM behind a plugin that the DICOM reader loads on first use (volume/DicomPlugin.h).
volt_plugin(volt_dicom SOURCES DicomPlugin.cpp DicomRle.cpp DEPENDS gdcmMSFF)
add_dependencies(volt_volume volt_dicom)
