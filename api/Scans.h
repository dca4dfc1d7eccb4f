#pragma once
// Scanned and computed data through the API (what `volt import` does): each format a row of
// volume/ScanImport.cpp's table, chosen by extension (seen through .gz), or a raw array
// described by its layout. Throws volt::Error (api/Error.h).
//
//   volt::Volume head = volt::api::importScan("ch2.nii.gz", {});
//   volt::ImportOptions o;  o.raw = volt::RawLayout{{256, 256, 128}, volt::ScalarType::UInt16};
//   volt::Volume cells = volt::api::importScan("stack.raw", o);
//   for (const volt::ScanFormat& f : volt::api::scanFormats()) std::puts(f.name);

#include "volume/ScanImport.h"

namespace volt::api {

Volume importScan(const std::filesystem::path& input, const ImportOptions& options);
/// The formats, in the order the help lists them.
const std::vector<ScanFormat>& scanFormats();

}  // namespace volt::api
