// SWC morphologies: the bytes as a .swc file, read and made a shape whose distance is probed.
#include "fuzz/FuzzTarget.h"
#include "voxelize/Morphology.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.swc", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size), [&] {
        const volt::MorphologyShape shape(volt::readSwc(path), 0.5);
        (void)shape.signedDistance(shape.boundsWS().getCenter());
    });
    return 0;
}
