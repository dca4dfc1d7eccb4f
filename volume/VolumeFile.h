#pragma once
// Reading and writing the native format: an OpenVDB file with a float grid "density", an
// optional Vec3f grid "color" and volt:* metadata on the density grid.
//
//   volt::writeVolume(v, "out.vdb");         // atomic: a temporary file renamed into place
//   volt::Volume w = volt::readVolume("out.vdb");
//
// readVolume also opens files from other tools: without a grid named "density" it takes the
// first float grid (an OpenVDB level set becomes VolumeKind::LevelSet). Every failure throws
// VolumeError with a one-line message that starts with the file's path.
//
// ReadMode::Deferred reads the density grid's topology and tiles only: its leaves' values stay
// in the file until volume.deferred reads them (volume/DeferredLeaves.h). For the renderer, which
// reads only what its rays reach; every other reader wants the grid whole. A color grid is read
// whole either way.

#include "volume/Volume.h"

#include <filesystem>

namespace volt {

enum class ReadMode { Whole, Deferred };

Volume readVolume(const std::filesystem::path& path, ReadMode mode = ReadMode::Whole);
void writeVolume(const Volume& volume, const std::filesystem::path& path);

/// Calls once per process before any OpenVDB work (readVolume/writeVolume do it themselves).
void initializeOpenVDB();

}  // namespace volt
