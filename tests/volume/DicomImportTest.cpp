// DICOM import against real files: pydicom's test files from Debian (a 5-slice CT series, a
// series with a gap, MR slices in several orientations, one MR slice in each transfer syntax,
// an RT dose of 15 frames, a truncated file, a DICOMDIR of 13 series), each checked voxel by
// voxel against what pydicom and numpy alone make of it (tests/volume/dicom_reference.py); and
// series written by pydicom from mricron-data's MRI head (samples/dicom/write_dicom.py) - shuffled,
// rescaled, RLE, turned obliquely, one enhanced multi-frame file - against the NIfTI import of
// the same scan: every voxel's value and place.

#include "TempDir.h"
#include "support/RunVolt.h"
#include "volume/ScanImport.h"
#include "volume/VolumeFile.h"

#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

namespace volt {
namespace {

namespace fs = std::filesystem;
using test::TempDir;

const fs::path kFiles = "/usr/lib/python3/dist-packages/pydicom/data/test_files";
const fs::path kHead = "/usr/share/mricron/templates/ch2.nii.gz";
const std::string kScripts = std::string(VOLT_SOURCE_DIR) + "/tests/volume/";
const std::string kWriter = std::string(VOLT_SOURCE_DIR) + "/samples/dicom/write_dicom.py ";

// What pydicom makes of `files`: the slices in order, rescaled, and the voxel-to-RAS matrix.
struct Reference {
    std::vector<float> values;
    double m[12];
    int dims[3];
};

Reference reference(const std::vector<fs::path>& files, const TempDir& dir) {
    std::string cmd = "/usr/bin/python3 " + kScripts + "dicom_reference.py " + (dir / "ref.raw").string();
    for (const fs::path& f : files) cmd += " " + f.string();
    const test::Result r = test::shell(cmd);
    EXPECT_EQ(r.code, 0) << r.output;
    Reference ref{};
    std::istringstream in(r.output);
    for (double& v : ref.m) in >> v;
    in >> ref.dims[0] >> ref.dims[1] >> ref.dims[2];
    ref.values.resize(std::size_t(ref.dims[0]) * ref.dims[1] * ref.dims[2]);
    std::ifstream(dir / "ref.raw", std::ios::binary)
        .read(reinterpret_cast<char*>(ref.values.data()), std::streamsize(ref.values.size() * sizeof(float)));
    return ref;
}

// Every voxel's value (inactive ones are 0) and the transform, against the reference.
void expectMatches(const Volume& v, const Reference& ref, float tolerance = 0.0f) {
    ASSERT_TRUE(v.density);
    const openvdb::Mat4d m = v.transform().baseMap()->getAffineMap()->getMat4();
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(m(c, r), ref.m[4 * r + c], 1e-4) << r << "," << c;
    auto acc = v.density->getConstAccessor();
    int wrong = 0;
    for (int k = 0; k < ref.dims[2]; ++k)
        for (int j = 0; j < ref.dims[1]; ++j)
            for (int i = 0; i < ref.dims[0]; ++i) {
                const float expected = ref.values[(std::size_t(k) * ref.dims[1] + j) * ref.dims[0] + i];
                wrong += std::abs(acc.getValue({i, j, k}) - expected) > tolerance * std::max(1.0f, std::abs(expected));
            }
    EXPECT_EQ(wrong, 0);
    const openvdb::CoordBBox box = v.density->evalActiveVoxelBoundingBox();
    EXPECT_TRUE(openvdb::CoordBBox(openvdb::Coord(0), openvdb::Coord(ref.dims[0] - 1, ref.dims[1] - 1, ref.dims[2] - 1))
                    .isInside(box));
}

// A fresh copy of some of pydicom's files, alone in a folder.
fs::path copied(const TempDir& dir, const std::string& name, const std::vector<fs::path>& files) {
    const fs::path folder = dir / name;
    fs::create_directories(folder);
    for (const fs::path& f : files) fs::copy_file(f, folder / f.filename());
    return folder;
}

std::vector<fs::path> filesIn(const fs::path& folder) {
    std::vector<fs::path> files;
    for (const auto& e : fs::directory_iterator(folder)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    return files;
}

TEST(Dicom, ACtSeriesIsOrderedByPositionWithItsSpacingInHounsfieldUnits) {
    TempDir dir;
    const fs::path series = kFiles / "dicomdirtests/98892001/CT5N";
    const Volume v = importScan(series, {});
    expectMatches(v, reference(filesIn(series), dir));
    // 2.5 mm apart along z; file names and positions run opposite ways here.
    EXPECT_NEAR(v.transform().voxelSize()[2], 2.5, 1e-9);
    EXPECT_EQ(v.extra.at("source_type"), "int16");
    EXPECT_EQ(v.extra.at("value_units"), "HU");
    // Any file of the series stands for it.
    expectMatches(importScan(series / "3023", {}), reference(filesIn(series), dir));
}

TEST(Dicom, EveryTransferSyntaxDecodesToTheSameSlice) {
    TempDir dir;
    const Reference plain = reference({kFiles / "MR_small.dcm"}, dir);
    for (const char* name : {"MR_small_RLE.dcm", "MR_small_jp2klossless.dcm", "MR_small_jpeg_ls_lossless.dcm",
                             "MR_small_bigendian.dcm", "MR_small_implicit.dcm", "MR_small_expb.dcm"}) {
        SCOPED_TRACE(name);
        const fs::path folder = copied(dir, name, {kFiles / name});
        expectMatches(importScan(folder / name, {}), plain);
    }
}

TEST(Dicom, AnRtDoseIsOneVolumeOfItsFrames) {
    TempDir dir;
    for (const char* name : {"rtdose.dcm", "rtdose_rle.dcm", "rtdose_expb.dcm"}) {
        SCOPED_TRACE(name);
        const fs::path folder = copied(dir, name, {kFiles / name});
        // Dose in gray: float32 rounding of scaling times the stored integers.
        expectMatches(importScan(folder / name, {}), reference({kFiles / "rtdose.dcm"}, dir), 1e-6f);
    }
}

// The MRI head as pydicom writes it, against the NIfTI import of the same scan.
void expectSameAsNifti(const std::string& options, const TempDir& dir) {
    SCOPED_TRACE(options);
    const fs::path folder = dir / "series", nifti = dir / "head.nii";
    fs::remove_all(folder);
    const test::Result w = test::shell("/usr/bin/python3 " + kWriter + kHead.string() + " " +
                                       folder.string() + " --nifti " + nifti.string() + " " + options);
    ASSERT_EQ(w.code, 0) << w.output;
    const Volume d = importScan(folder, {}), n = importScan(nifti, {});
    const openvdb::Mat4d a = d.transform().baseMap()->getAffineMap()->getMat4(),
                         b = n.transform().baseMap()->getAffineMap()->getMat4();
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c) EXPECT_NEAR(a(r, c), b(r, c), 1e-4) << r << "," << c;
    // Every voxel of the NIfTI's box, active or not, has the same value.
    auto da = d.density->getConstAccessor();
    auto na = n.density->getConstAccessor();
    const openvdb::CoordBBox box = n.density->evalActiveVoxelBoundingBox();
    int wrong = 0;
    for (auto it = box.begin(); it; ++it) wrong += da.getValue(*it) != na.getValue(*it);
    EXPECT_EQ(wrong, 0);
    EXPECT_EQ(d.density->activeVoxelCount(), n.density->activeVoxelCount());
}

TEST(Dicom, AWrittenSeriesMatchesTheNiftiImportVoxelForVoxel) {
    TempDir dir;
    expectSameAsNifti("--shuffle", dir);                         // names and instance numbers out of order
    expectSameAsNifti("--every 4 --rescale --rle --reverse", dir);  // uint16, slope 0.5, RLE
    expectSameAsNifti("--every 4 --oblique 25 --shuffle", dir);     // an oblique frame
    expectSameAsNifti("--every 4 --varying-rescale", dir);          // each slice rescaled alone, to float
    expectSameAsNifti("--every 4 --enhanced --reverse --oblique 40", dir);  // one enhanced multi-frame file
}

TEST(Dicom, ProblemsAreRefusedNamingTheSlicesThatDisagree) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const std::string o = " -o " + out.string();
    const fs::path gap = kFiles / "dicomdirtests/77654033/CT2";
    test::expectRefused("import " + gap.string() + o,
                        gap.string() + ": uneven slice spacing: 17106 at -99.48 mm and 17136 at 103.02 mm are 202.5 mm "
                                       "apart, the others 1.25 mm (a missing slice? Volt does not resample)",
                        out);
    const fs::path turned = kFiles / "dicomdirtests/98892003/MR700";
    test::expectRefused("import " + turned.string() + o,
                        turned.string() + ": its slices differ in orientation: 4467 and 4528 (a localizer's views in "
                                          "one series? Volt does not resample)",
                        out);
    const fs::path cut = copied(dir, "cut", {kFiles / "MR_truncated.dcm"});
    test::expectRefused("import " + (cut / "MR_truncated.dcm").string() + o,
                        (cut / "MR_truncated.dcm").string() +
                            ": truncated: element (7FE0,0010) at byte 1488 declares 8192 bytes, 8130 are left",
                        out);
    const fs::path color = copied(dir, "color", {kFiles / "SC_rgb_rle.dcm"});
    test::expectRefused("import " + (color / "SC_rgb_rle.dcm").string() + o,
                        (color / "SC_rgb_rle.dcm").string() +
                            ": is a color image (3 samples a pixel); Volt imports grayscale scans",
                        out);
    const fs::path empty = dir / "empty";
    fs::create_directories(empty);
    dir.write("empty/notes.txt", "not a scan\n");
    test::expectRefused("import " + empty.string() + o, empty.string() + ": holds no DICOM images", out);
    // A slice of a written series cut short: refused by its name, though the others are whole.
    const fs::path series = dir / "series";
    ASSERT_EQ(test::shell("/usr/bin/python3 " + kWriter + kHead.string() + " " +
                          series.string() + " --every 20")
                  .code,
              0);
    fs::resize_file(series / "IM00004", fs::file_size(series / "IM00004") - 1000);
    const test::Result r = test::volt("import " + series.string() + o);
    EXPECT_EQ(r.code, 1);
    EXPECT_NE(r.output.find((series / "IM00004").string() + ": truncated"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(out));
}

TEST(Dicom, AFolderOfSeveralSeriesListsThemAndSelectChoosesOne) {
    TempDir dir;
    const fs::path out = dir / "out.vdb";
    const fs::path dicomdir = kFiles / "dicomdirtests/DICOMDIR";
    const test::Result listed = test::volt("import " + dicomdir.string() + " -o " + out.string());
    EXPECT_EQ(listed.code, 1);
    EXPECT_EQ(test::lines(listed.output), 14u) << listed.output;  // 13 series, then the error
    EXPECT_NE(listed.output.find(": --select 11: series 5 'SmartScore - Gated 0.5 sec' CT, 16x16 x 5 slices\n"),
              std::string::npos)
        << listed.output;
    EXPECT_NE(listed.output.find("holds 13 series (listed above); choose one with --select N\n"), std::string::npos);
    EXPECT_FALSE(fs::exists(out));
    // The DICOMDIR's series 11 is the CT5N folder's, read through the directory's records.
    ImportOptions eleven;
    eleven.select = 11;
    const fs::path ct5n = kFiles / "dicomdirtests/98892001/CT5N";
    expectMatches(importScan(dicomdir, eleven), reference(filesIn(ct5n), dir));
    // Files that are not DICOM beside a series are passed over.
    const fs::path mixed = copied(dir, "mixed", filesIn(ct5n));
    dir.write("mixed/README.txt", "exported by a scanner\n");
    dir.write("mixed/thumbs.db", std::string(300, '\x01'));
    expectMatches(importScan(mixed, {}), reference(filesIn(ct5n), dir));
    ImportOptions none;
    none.select = 13;
    try {
        importScan(dicomdir, none);
        ADD_FAILURE() << "series 13 of 13 imported";
    } catch (const VolumeError& e) {
        EXPECT_EQ(std::string(e.what()), dicomdir.string() + ": holds 13 series; there is no series 13 (--select 0 to 12)");
    }
}

// Lengths and codes that GDCM would trust (allocating a declared length, asserting on a bad VR)
// are refused before GDCM sees the file, naming the element.
TEST(Dicom, HostileHeadersAreRefusedBeforeGdcmReadsThem) {
    TempDir dir;
    std::ifstream in(kFiles / "MR_small.dcm", std::ios::binary);
    const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    ASSERT_EQ(good.substr(1488, 6), std::string("\xe0\x7f\x10\x00OW", 6));  // PixelData, explicit OW
    auto refused = [&](const std::string& name, const std::string& bytes, const std::string& message) {
        fs::create_directories(dir / name);
        const fs::path file = dir.write(name + "/" + name + ".dcm", bytes);
        try {
            importScan(file, {});
            ADD_FAILURE() << name << " imported";
        } catch (const VolumeError& e) {
            EXPECT_EQ(std::string(e.what()), file.string() + ": " + message) << name;
        }
    };
    std::string huge = good;
    huge.replace(1488 + 8, 4, std::string("\x00\x00\x00\xf0", 4));  // 0xf0000000 bytes of pixels
    refused("huge", huge, "truncated: element (7FE0,0010) at byte 1488 declares 4026531840 bytes, 8330 are left");
    std::string vr = good;
    vr.replace(132 + 4, 2, "TL");  // the meta group's first element
    refused("vr", vr, "its meta group's element (0002,0000) at byte 132 has no valid value representation ('TL')");
    // 40 nested sequences of undefined length, at the end of the data set.
    std::string nested = good.substr(0, 1488);
    for (int i = 0; i < 40; ++i) nested += std::string("\x09\x00\x10\x10SQ\x00\x00\xff\xff\xff\xff\xfe\xff\x00\xe0\xff\xff\xff\xff", 20);
    refused("nested", nested, "its sequences nest deeper than 32");
    // The same bytes unharmed import.
    fs::create_directories(dir / "good");
    EXPECT_NO_THROW(importScan(dir.write("good/good.dcm", good), {}));
}

}  // namespace
}  // namespace volt
