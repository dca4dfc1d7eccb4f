volt_library(volume
  SOURCES Affine.cpp DeferredLeaves.cpp Volume.cpp VolumeFile.cpp VolumeInfo.cpp VdbCheck.cpp ScanArray.cpp ScanImport.cpp NiftiReader.cpp
          InrReader.cpp SlcReader.cpp TiffReader.cpp
  DEPENDS volt::util OpenVDB::openvdb TBB::tbb ZLIB::ZLIB)
