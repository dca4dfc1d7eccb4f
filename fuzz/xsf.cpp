// XCrySDen XSF: the bytes as an .xsf file, through volt::importScan.
#include "fuzz/FuzzTarget.h"
#include "volume/ScanImport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.xsf", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::importScan(path, {}); });
    return 0;
}
