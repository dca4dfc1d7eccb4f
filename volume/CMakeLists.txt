volt_library(volume
  SOURCES AtomicFile.cpp Volume.cpp VolumeFile.cpp VolumeInfo.cpp Progress.cpp Suggest.cpp
  DEPENDS OpenVDB::openvdb TBB::tbb)
