// .vdb reading: the bytes as a volume file, through volt::readVolume.
#include "fuzz/FuzzTarget.h"
#include "volume/VolumeFile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.vdb", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::readVolume(path); });
    return 0;
}
