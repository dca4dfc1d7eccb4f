#include "api/Scans.h"

#include "api/Error.h"

namespace volt::api {

Volume importScan(const std::filesystem::path& input, const ImportOptions& options) {
    return guarded([&] { return volt::importScan(input, options); });
}

const std::vector<ScanFormat>& scanFormats() { return volt::scanFormats(); }

}  // namespace volt::api
