# Every dependency comes from a Debian 12 package (scripts/install-deps.sh installs them).
# Debian's FindOpenVDB.cmake is not on CMake's default module path.
list(APPEND CMAKE_MODULE_PATH /usr/lib/x86_64-linux-gnu/cmake/OpenVDB)
find_package(OpenVDB REQUIRED)
find_package(ZLIB REQUIRED)
# OpenVDB's FindTBB.cmake (through FindOpenVDB) defines TBB::tbb.
find_package(CLI11 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
# OpenImageIO's CMake target names /usr/include/opencv4, absent without OpenCV's headers.
pkg_check_modules(OIIO REQUIRED IMPORTED_TARGET OpenImageIO)
pkg_check_modules(TOMLPP REQUIRED IMPORTED_TARGET tomlplusplus)
pkg_check_modules(TINYGLTF REQUIRED IMPORTED_TARGET tinygltf)
pkg_check_modules(DRACO REQUIRED IMPORTED_TARGET draco)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libswscale libavutil)
find_package(meshoptimizer REQUIRED)
find_package(CGAL CONFIG REQUIRED)
# CGAL's hole fairing (voxelize/HoleFill.cpp) solves with Eigen.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(CGAL_Eigen3_support)
find_package(embree 3 CONFIG REQUIRED)
find_package(GDCM CONFIG REQUIRED)  # DICOM, behind a plugin (volume/DicomPlugin.h)
# MPI for `mpirun volt render` (util/Mpi.h), behind a plugin; without it volt runs one process.
set(MPI_CXX_SKIP_MPICXX ON)  # the C API only
find_package(MPI COMPONENTS CXX)
if(VOLT_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)
endif()
if(VOLT_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)
endif()
