// Transfer function files ("value r g b alpha" lines), through volt::TransferFunction::load.
#include "fuzz/FuzzTarget.h"
#include "render/TransferFunction.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.tf", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::TransferFunction::load(path); });
    return 0;
}
