// DICOM: the bytes as one .dcm file, through volt::importScan (GDCM's parser and codecs behind
// the plugin, then the series' checks).
#include "fuzz/FuzzTarget.h"
#include "volume/ScanImport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const auto path = volt::fuzz::writeInput("in.dcm", data, size);
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::importScan(path, {}); });
    return 0;
}
