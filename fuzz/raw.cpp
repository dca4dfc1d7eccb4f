// Raw arrays: the first 8 bytes give the layout a user would give on the command line (three
// dimensions of 1 to 64, the type, the byte order, a header length), the rest is the file.
#include "fuzz/FuzzTarget.h"
#include "volume/ScanImport.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size < 8) return 0;
    volt::RawLayout layout;
    for (int a = 0; a < 3; ++a) layout.dims[a] = 1 + data[a] % 64;
    layout.type = static_cast<volt::ScalarType>(data[3] % 10);
    layout.bigEndian = data[4] & 1;
    layout.headerBytes = data[5];
    const auto path = volt::fuzz::writeInput("in.raw", data + 8, size - 8);
    volt::ImportOptions options;
    options.raw = layout;
    options.values.normalize = data[6] & 1;
    volt::fuzz::expectCleanFailure(path.string(), volt::fuzz::text(data, size),
                                   [&] { volt::importScan(path, options); });
    return 0;
}
