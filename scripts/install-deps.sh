#!/usr/bin/env bash
# Installs every Debian 12 package that Volt's build, tests and demo need.
# Idempotent: when all are present it prints nothing and touches nothing.
# `install-deps.sh fuzz` installs what `make fuzz` needs instead: clang with libFuzzer.
set -euo pipefail

packages=(
  build-essential cmake ninja-build ccache pkg-config git
  libopenvdb-dev libopenvdb-tools libboost-iostreams-dev libblosc-dev zlib1g-dev
  libcgal-dev libgmp-dev libmpfr-dev libeigen3-dev  # Eigen: CGAL's hole fairing
  libtinygltf-dev nlohmann-json3-dev libstb-dev libdraco-dev libmeshoptimizer-dev
  libopenimageio-dev
  libtbb-dev
  libcli11-dev
  libtomlplusplus-dev
  libembree-dev
  libavformat-dev libavcodec-dev libswscale-dev libavutil-dev  # videos, behind a plugin (util/VideoFile.h)
  libcpp-httplib-dev  # volt serve's HTTP server (navigator/)
  chromium nodejs  # the navigator's tests drive Debian's chromium with puppeteer-core (tests/browser/)
  libgtest-dev libgmock-dev libbenchmark-dev
  pybind11-dev python3-dev python3-pytest python3-openimageio  # the Python module (python/) and its tests
  mricron-data  # the MRI head and brain templates of the scanned-data samples
  quantum-espresso-data python3-numpy  # the silicon charge density of samples/figure11 and its resampling
  xcrysden-data  # computed orbitals (cube, XSF) for the importers' tests and samples/figure8
  neuron  # NEURON, which reads the traced pyramidal cell of samples/figure9 (pyramid.nrn)
  assimp-testmodels assimp-utils  # real assets for the voxelizer's tests and benchmarks (the engine, Draco)
  libopenmpi-dev openmpi-bin  # mpirun volt render (a plugin, util/Mpi.h)
  libgdcm-dev python3-pydicom  # DICOM through GDCM (a plugin); pydicom's test files and series the tests write
  libcgal-demo  # CGAL's meshes with holes (the elephant, tests/voxelize/HoleFillTest.cpp)
)
[ "${1:-}" = fuzz ] && packages=(clang-14 libclang-rt-14-dev draco gltfpack)  # draco_encoder, gltfpack: fuzz/make-seeds.sh

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
# npm comes with nodesource's nodejs, and as its own package with Debian's.
[ "${1:-}" = fuzz ] || command -v npm > /dev/null || missing+=(npm)
[ ${#missing[@]} -eq 0 ] && exit 0

if [ "$(id -u)" -ne 0 ]; then
  echo "volt: missing packages: ${missing[*]}; run 'make deps' as root or install them with apt-get" >&2
  exit 1
fi
echo "volt: installing ${#missing[@]} Debian packages: ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
