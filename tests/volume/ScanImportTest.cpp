// Scan importers against files written here byte by byte from each format's specification:
// every sample's value, the voxel spacing and orientation, compressed and byte-swapped variants,
// and the clear errors of broken files.

#include "TempDir.h"
#include "volume/ScanImport.h"
#include "volume/VolumeFile.h"

#include <gtest/gtest.h>
#include <zlib.h>

#include <algorithm>
#include <cstring>

namespace volt {
namespace {

using test::TempDir;

// Appends v in the given byte order.
template <typename T>
void put(std::string& out, T v, bool big = false) {
    char b[sizeof(T)];
    std::memcpy(b, &v, sizeof(T));
    if (big) std::reverse(b, b + sizeof(T));
    out.append(b, sizeof(T));
}
template <typename T>
void putAt(std::string& out, std::size_t offset, T v, bool big = false) {
    std::string b;
    put(b, v, big);
    out.replace(offset, sizeof(T), b);
}

constexpr int kX = 5, kY = 4, kZ = 3;
// The stored sample at (i, j, k): distinct everywhere, negative at the origin, zero at (2, 0, 0).
std::int16_t stored(int i, int j, int k) { return static_cast<std::int16_t>(i + 10 * j + 100 * k - 2); }

// A NIfTI-1 header for a kX x kY x kZ int16 image, spacing 0.5 x 0.75 x 2, value = 2 s + 10.
std::string niftiHeader(bool big, const char* magic) {
    std::string h(348, '\0');
    putAt<std::int32_t>(h, 0, 348, big);
    const std::int16_t dim[8] = {3, kX, kY, kZ, 1, 1, 1, 1};
    for (int a = 0; a < 8; ++a) putAt<std::int16_t>(h, 40 + 2 * a, dim[a], big);
    putAt<std::int16_t>(h, 70, 4, big);   // int16
    putAt<std::int16_t>(h, 72, 16, big);  // bits
    const float pixdim[8] = {1, 0.5f, 0.75f, 2.0f, 1, 1, 1, 1};
    for (int a = 0; a < 8; ++a) putAt<float>(h, 76 + 4 * a, pixdim[a], big);
    putAt<float>(h, 108, 352.0f, big);  // vox_offset
    putAt<float>(h, 112, 2.0f, big);    // scl_slope
    putAt<float>(h, 116, 10.0f, big);   // scl_inter
    h.replace(344, 4, std::string(magic, 4));
    return h;
}

std::string samples(bool big) {
    std::string s;
    for (int k = 0; k < kZ; ++k)
        for (int j = 0; j < kY; ++j)
            for (int i = 0; i < kX; ++i) put<std::int16_t>(s, stored(i, j, k), big);
    return s;
}

void writeGzip(const std::filesystem::path& path, const std::string& bytes) {
    gzFile f = gzopen(path.c_str(), "wb");
    gzwrite(f, bytes.data(), unsigned(bytes.size()));
    gzclose(f);
}

// Every voxel's value is slope * stored + intercept, and index (i, j, k) lies at `world(i, j, k)`.
template <typename World>
void expectScan(const Volume& v, double slope, double intercept, World world) {
    ASSERT_TRUE(v.density);
    EXPECT_EQ(v.kind, VolumeKind::Scalar);
    auto acc = v.density->getConstAccessor();
    int wrong = 0;
    for (int k = 0; k < kZ; ++k)
        for (int j = 0; j < kY; ++j)
            for (int i = 0; i < kX; ++i) {
                const double expected = slope * stored(i, j, k) + intercept;
                wrong += acc.getValue(openvdb::Coord(i, j, k)) != float(expected);
                const openvdb::Vec3d w = v.transform().indexToWorld(openvdb::Vec3d(i, j, k)),
                                     e = world(i, j, k);
                wrong += (w - e).length() > 1e-5;
            }
    EXPECT_EQ(wrong, 0);
}

TEST(ScanImport, NiftiSingleFileCompressedAndByteSwapped) {
    TempDir dir;
    auto scaled = [](int i, int j, int k) { return openvdb::Vec3d(0.5 * i, 0.75 * j, 2.0 * k); };
    for (bool big : {false, true}) {
        const std::string file = niftiHeader(big, "n+1\0") + std::string(4, '\0') + samples(big);
        const auto plain = dir.write(big ? "big.nii" : "little.nii", file);
        expectScan(importScan(plain, {}), 2.0, 10.0, scaled);
        const auto gz = dir / (big ? "big.nii.gz" : "little.nii.gz");
        writeGzip(gz, file);
        expectScan(importScan(gz, {}), 2.0, 10.0, scaled);
    }
}

TEST(ScanImport, NiftiOrientationFromSformAndQform) {
    TempDir dir;
    // sform: x along world y, y along world -x, z scaled by 2, offset (-10, 20, 5).
    std::string sform = niftiHeader(false, "n+1\0");
    putAt<std::int16_t>(sform, 254, 1);
    const float rows[3][4] = {{0, -0.75f, 0, -10}, {0.5f, 0, 0, 20}, {0, 0, 2, 5}};
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 4; ++c) putAt<float>(sform, 280 + 16 * r + 4 * c, rows[r][c]);
    expectScan(importScan(dir.write("s.nii", sform + std::string(4, '\0') + samples(false)), {}), 2.0, 10.0,
               [](int i, int j, int k) { return openvdb::Vec3d(-0.75 * j - 10, 0.5 * i + 20, 2.0 * k + 5); });
    // qform: 90 degrees about z (b = c = 0, d = sin 45), qfac -1 flips z; offset (1, 2, 3).
    std::string qform = niftiHeader(false, "n+1\0");
    putAt<std::int16_t>(qform, 252, 1);
    putAt<float>(qform, 264, float(std::sqrt(0.5)));
    putAt<float>(qform, 76, -1.0f);
    for (int a = 0; a < 3; ++a) putAt<float>(qform, 268 + 4 * a, float(a + 1));
    expectScan(importScan(dir.write("q.nii", qform + std::string(4, '\0') + samples(false)), {}), 2.0, 10.0,
               [](int i, int j, int k) { return openvdb::Vec3d(-0.75 * j + 1, 0.5 * i + 2, -2.0 * k + 3); });
}

TEST(ScanImport, NiftiHeaderAndImagePair) {
    TempDir dir;
    dir.write("pair.hdr", niftiHeader(false, "ni1\0"));
    dir.write("pair.img", samples(false));
    expectScan(importScan(dir / "pair.hdr", {}), 2.0, 10.0,
               [](int i, int j, int k) { return openvdb::Vec3d(0.5 * i, 0.75 * j, 2.0 * k); });
}

TEST(ScanImport, InrimageBigEndianWithSpacing) {
    TempDir dir;
    std::string header =
        "#INRIMAGE-4#{\nXDIM=5\nYDIM=4\nZDIM=3\nVDIM=1\nTYPE=signed fixed\nPIXSIZE=16 bits\n"
        "SCALE=2**0\nCPU=sun\nVX=0.5\nVY=0.75\nVZ=2\n";
    header += std::string(256 - header.size() - 4, '\n') + "##}\n";
    expectScan(importScan(dir.write("a.inr", header + samples(true)), {}), 1.0, 0.0,
               [](int i, int j, int k) { return openvdb::Vec3d(0.5 * i, 0.75 * j, 2.0 * k); });
}

// An SLC file of 8-bit samples s(i, j, k) = (i + 3 j + 7 k) % 4 * 60 (long runs and short ones),
// each slice run-length coded with both literal and repeated runs.
TEST(ScanImport, VolvisSlcRunLengthSlices) {
    TempDir dir;
    auto value = [](int i, int j, int k) { return std::uint8_t((i / 2 + 3 * j + 7 * k) % 4 * 60); };
    const int X = 12, Y = 5, Z = 4;
    std::string file = "11111\n12 5 4\n8\n0.5 0.5 1.5\n0\n0\n0\n1\n2 2 X\n" + std::string(12, '\x7f');
    for (int k = 0; k < Z; ++k) {
        std::string slice;
        for (int j = 0; j < Y; ++j)
            for (int i = 0; i < X; i += 2) {
                if ((i / 2) % 2) {  // a repeated run of 2
                    slice += char(2);
                    slice += char(value(i, j, k));
                } else {  // a literal run of 2
                    slice += char(0x82);
                    slice += char(value(i, j, k));
                    slice += char(value(i + 1, j, k));
                }
            }
        slice += char(0);
        file += std::to_string(slice.size()) + " X" + std::string(1, '\n') + slice;
    }
    const Volume v = importScan(dir.write("a.slc", file), {});
    auto acc = v.density->getConstAccessor();
    int wrong = 0;
    for (int k = 0; k < Z; ++k)
        for (int j = 0; j < Y; ++j)
            for (int i = 0; i < X; ++i) wrong += acc.getValue(openvdb::Coord(i, j, k)) != value(i, j, k);
    EXPECT_EQ(wrong, 0);
    EXPECT_NEAR(v.transform().voxelSize()[2], 1.5, 1e-12);
}

// The grid is as sparse as OpenVDB's copyFromDense makes it: no leaf where a scan's block holds
// only zeros (at its edges too, where a leaf reaches past the scan), a tile where it holds one
// value throughout.
TEST(ScanImport, OnlyBlocksWithVaryingValuesBecomeLeaves) {
    TempDir dir;
    std::string zeros(20 * 20 * 20, '\0');
    zeros[(3 * 20 + 3) * 20 + 3] = 1;  // one voxel, in the first leaf
    const RawLayout layout{{20, 20, 20}, ScalarType::UInt8, false, {1, 1, 1}, 0};
    ImportOptions o;
    o.raw = layout;
    const Volume sparse = importScan(dir.write("one.raw", zeros), o);
    EXPECT_EQ(sparse.density->tree().leafCount(), 1u);
    EXPECT_EQ(sparse.density->activeVoxelCount(), 1u);
    o.raw = RawLayout{{16, 16, 16}, ScalarType::UInt8, false, {1, 1, 1}, 0};
    const Volume constant = importScan(dir.write("five.raw", std::string(16 * 16 * 16, '\5')), o);
    EXPECT_EQ(constant.density->tree().leafCount(), 0u);
    EXPECT_EQ(constant.density->activeVoxelCount(), 16u * 16u * 16u);
    EXPECT_EQ(constant.density->tree().getValue(openvdb::Coord(9, 9, 9)), 5.0f);
}

TEST(ScanImport, RawWithLayoutAndNormalizedValues) {
    TempDir dir;
    const auto path = dir.write("a.raw", std::string(16, 'h') + samples(true));
    RawLayout layout{{kX, kY, kZ}, ScalarType::Int16, true, {0.5, 0.75, 2.0}, 16};
    ImportOptions options;
    options.raw = layout;
    expectScan(importScan(path, options), 1.0, 0.0,
               [](int i, int j, int k) { return openvdb::Vec3d(0.5 * i, 0.75 * j, 2.0 * k); });
    options.values.normalize = true;
    const Volume n = importScan(path, options);
    const double lo = stored(0, 0, 0), hi = stored(kX - 1, kY - 1, kZ - 1);
    EXPECT_NEAR(n.density->tree().getValue(openvdb::Coord(kX - 1, kY - 1, kZ - 1)), 1.0, 1e-6);
    EXPECT_NEAR(n.density->tree().getValue(openvdb::Coord(2, 1, 1)), (stored(2, 1, 1) - lo) / (hi - lo),
                1e-6);
    ASSERT_TRUE(n.valueRange);
    EXPECT_EQ((*n.valueRange)[1], 1.0);
}

// Each broken file: one line naming the file and what is wrong.
// A Gaussian cube of kX x kY x kZ points on oblique axes, two data sets (the second the
// negated first), written as Gaussian writes it: z fastest, six values a line.
std::string cube(bool angstrom) {
    const int sign = angstrom ? -1 : 1;
    std::string c = " a cube\n two orbitals\n   -2    1.0   -2.0    0.5\n";
    c += "  " + std::to_string(sign * kX) + "  0.5  0.0  0.0\n";
    c += "  " + std::to_string(sign * kY) + "  0.25  0.75  0.0\n";
    c += "  " + std::to_string(sign * kZ) + "  0.0  0.1  2.0\n";
    c += "    8    8.0    0.0  0.0  0.0\n    1    1.0    1.5  0.0  0.0\n    2   7   8\n";
    int n = 0;
    for (int i = 0; i < kX; ++i)
        for (int j = 0; j < kY; ++j)
            for (int k = 0; k < kZ; ++k)
                for (int set = 0; set < 2; ++set) {
                    c += ' ';
                    c += std::to_string((set ? -1 : 1) * stored(i, j, k));
                    if (++n % 6 == 0) c += '\n';
                }
    return c + "\n";
}

TEST(ScanImport, GaussianCubeObliqueAxesAndDataSets) {
    TempDir dir;
    auto oblique = [](int i, int j, int k) {
        return openvdb::Vec3d(1.0, -2.0, 0.5) + openvdb::Vec3d(0.5, 0, 0) * i +
               openvdb::Vec3d(0.25, 0.75, 0) * j + openvdb::Vec3d(0, 0.1, 2.0) * k;
    };
    const auto plain = dir.write("orbitals.cube", cube(false));
    const Volume first = importScan(plain, {});
    expectScan(first, 1.0, 0.0, oblique);
    EXPECT_EQ(first.extra.at("units"), "bohr");
    EXPECT_EQ(first.extra.at("atoms"), "8 0 0 0; 1 1.5 0 0");
    EXPECT_EQ(first.extra.at("data_sets"), "2");
    ImportOptions second;
    second.select = 1;
    const auto gz = dir / "orbitals.cube.gz";
    writeGzip(gz, cube(true));
    const Volume negated = importScan(gz, second);
    expectScan(negated, -1.0, 0.0, oblique);  // the signs kept
    EXPECT_EQ(negated.extra.at("units"), "angstrom");

    // One sign of the field: stored(i, j, k) is negative only at the origin (-2) and below x = 2 on
    // the first row; --positive keeps the rest as it is, --negative that part negated.
    for (const auto part : {ValueOptions::Part::Positive, ValueOptions::Part::Negative}) {
        ImportOptions o;
        o.values.part = part;
        const Volume v = importScan(plain, o);
        auto acc = v.density->getConstAccessor();
        int wrong = 0;
        for (int k = 0; k < kZ; ++k)
            for (int j = 0; j < kY; ++j)
                for (int i = 0; i < kX; ++i) {
                    const double s = stored(i, j, k);
                    const double want =
                        part == ValueOptions::Part::Positive ? std::max(s, 0.0) : std::max(-s, 0.0);
                    wrong += acc.getValue(openvdb::Coord(i, j, k)) != float(want);
                    wrong += acc.isValueOn(openvdb::Coord(i, j, k)) != (want != 0.0);
                }
        EXPECT_EQ(wrong, 0);
    }
}

// An XSF file as XCrySDen's examples are: comments, atoms by symbol and number, a 2-D block to
// skip, then a 3-D block of two general grids of kX x kY x kZ points (x fastest) on an oblique
// cell, the second grid the first negated.
std::string xsf() {
    std::string x =
        "# made by ScanImportTest\n ATOMS\n  O   0.0  0.0  0.5   0.1 0.2 0.3\n  1   1.5  0.0  0.0\n";
    x += "BEGIN_BLOCK_DATAGRID_2D\n a plane\n DATAGRID_2D_x\n 2 2\n 0 0 0\n 1 0 0\n 0 1 0\n 1 2 3 4\n";
    x += " END_DATAGRID_2D\nEND_BLOCK_DATAGRID_2D\nBEGIN_BLOCK_DATAGRID_3D\n orbitals\n";
    for (int set = 0; set < 2; ++set) {
        x += set ? " BEGIN_DATAGRID_3D_second\n" : " DATAGRID_3D_first\n";
        x += "  " + std::to_string(kX) + " " + std::to_string(kY) + " " + std::to_string(kZ) + "\n";
        x += "  1.0 -2.0 0.5\n";  // origin; then the cell's spanning vectors, (count - 1) spacings each
        x += "  " + std::to_string(0.5 * (kX - 1)) + " 0 0\n  " + std::to_string(0.25 * (kY - 1)) + " " +
             std::to_string(0.75 * (kY - 1)) + " 0\n  0 " + std::to_string(0.1 * (kZ - 1)) + " " +
             std::to_string(2.0 * (kZ - 1)) + "\n";
        int n = 0;
        for (int k = 0; k < kZ; ++k)
            for (int j = 0; j < kY; ++j)
                for (int i = 0; i < kX; ++i) {
                    x += ' ';
                    x += std::to_string((set ? -1 : 1) * stored(i, j, k));
                    if (++n % 6 == 0) x += '\n';
                }
        x += "\n END_DATAGRID_3D\n";
    }
    return x + "END_BLOCK_DATAGRID_3D\n";
}

TEST(ScanImport, XsfGridsOnAnObliqueCell) {
    TempDir dir;
    auto oblique = [](int i, int j, int k) {
        return openvdb::Vec3d(1.0, -2.0, 0.5) + openvdb::Vec3d(0.5, 0, 0) * i +
               openvdb::Vec3d(0.25, 0.75, 0) * j + openvdb::Vec3d(0, 0.1, 2.0) * k;
    };
    const auto plain = dir.write("orbitals.xsf", xsf());
    const Volume first = importScan(plain, {});
    expectScan(first, 1.0, 0.0, oblique);
    EXPECT_EQ(first.extra.at("units"), "angstrom");
    EXPECT_EQ(first.extra.at("atoms"), "O 0 0 0.5; 1 1.5 0 0");
    EXPECT_EQ(first.extra.at("data_sets"), "2");
    EXPECT_EQ(first.extra.at("data_set_name"), "orbitals first");
    ImportOptions second;
    second.select = 1;
    const auto gz = dir / "orbitals.xsf.gz";
    writeGzip(gz, xsf());
    const Volume negated = importScan(gz, second);
    expectScan(negated, -1.0, 0.0, oblique);
    EXPECT_EQ(negated.extra.at("data_set_name"), "orbitals second");
}

// XCrySDen's oxirane HOMO (a Gaussian cube converted to XSF): 46 x 54 x 50 points whose first axis
// runs along z, both signs, seven atoms.
TEST(ScanImport, XcrysdenOxiraneOrbital) {
    const std::filesystem::path file = "/usr/share/doc/xcrysden/examples/XSF_Files/oxirane_homo.xsf.gz";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "xcrysden-data is not installed";
    const Volume v = importScan(file, {});
    const openvdb::CoordBBox box = v.density->evalActiveVoxelBoundingBox();
    EXPECT_EQ(box.dim(), openvdb::Coord(46, 54, 50));
    const openvdb::Vec3d last = v.transform().indexToWorld(openvdb::Vec3d(45, 53, 49));
    EXPECT_NEAR(last[0], -3.44639857 + 7.54078971, 1e-6);  // the third vector, along x
    EXPECT_NEAR(last[1], -3.93281436 + 8.15636438, 1e-6);
    EXPECT_NEAR(last[2], -3.44639857 + 6.92521504, 1e-6);  // the first, along z
    ASSERT_TRUE(v.valueRange);
    EXPECT_LT((*v.valueRange)[0], -0.6);
    EXPECT_GT((*v.valueRange)[1], 0.6);
    EXPECT_EQ(std::count(v.extra.at("atoms").begin(), v.extra.at("atoms").end(), ';'), 6);
    // The first values of the file, at the first points of its x-fastest order.
    EXPECT_FLOAT_EQ(v.density->tree().getValue(openvdb::Coord(0, 0, 0)), 1.29110e-08f);
    EXPECT_FLOAT_EQ(v.density->tree().getValue(openvdb::Coord(1, 0, 0)), 1.69819e-08f);
    EXPECT_FLOAT_EQ(v.density->tree().getValue(openvdb::Coord(0, 1, 0)), 1.82447e-08f);
}

// XCrySDen's N2O HOMO and LUMO in one cube: 19 x 19 x 31 points in Bohr, two data sets.
TEST(ScanImport, XcrysdenN2OCubeOrbitals) {
    const std::filesystem::path file =
        "/usr/share/doc/xcrysden/examples/GAUSSIAN_files/N2O_homo+lumo.cube.gz";
    if (!std::filesystem::exists(file)) GTEST_SKIP() << "xcrysden-data is not installed";
    ImportOptions lumo;
    lumo.select = 1;
    const Volume homo = importScan(file, {}), second = importScan(file, lumo);
    EXPECT_EQ(homo.extra.at("data_sets"), "2");
    EXPECT_EQ(homo.extra.at("units"), "bohr");
    EXPECT_EQ(homo.density->evalActiveVoxelBoundingBox().dim(), openvdb::Coord(19, 19, 31));
    EXPECT_NE(homo.density->tree().getValue(openvdb::Coord(9, 5, 15)),
              second.density->tree().getValue(openvdb::Coord(9, 5, 15)));
    ASSERT_TRUE(homo.valueRange && second.valueRange);
    EXPECT_LT((*homo.valueRange)[0], 0.0);
    EXPECT_GT((*homo.valueRange)[1], 0.0);
}

TEST(ScanImport, BrokenFilesAreClearErrors) {
    TempDir dir;
    auto errorOf = [](const std::filesystem::path& p, const ImportOptions& o = {}) -> std::string {
        try {
            importScan(p, o);
        } catch (const VolumeError& e) {
            return e.what();
        }
        return "";
    };
    const std::string whole = niftiHeader(false, "n+1\0") + std::string(4, '\0') + samples(false);
    const auto cut = dir.write("cut.nii", whole.substr(0, whole.size() - 5));
    EXPECT_EQ(errorOf(cut), cut.string() + ": truncated: the samples need 472 bytes, the file has 467");
    const auto shortHeader = dir.write("short.nii", whole.substr(0, 100));
    EXPECT_EQ(errorOf(shortHeader), shortHeader.string() + ": truncated NIfTI header (100 bytes)");
    std::string notNifti = whole;
    notNifti.replace(344, 4, std::string("abc\0", 4));
    const auto bad = dir.write("bad.nii", notNifti);
    EXPECT_EQ(errorOf(bad), bad.string() + ": not a NIfTI-1 file (no n+1 or ni1 magic)");
    ImportOptions frame;
    frame.frame = 2;
    EXPECT_EQ(errorOf(dir / "cut.nii", frame),
              (dir / "cut.nii").string() + ": has 1 volume(s); there is no frame 2");
    const std::string good = cube(false);
    const auto cutCube = dir.write("cut.cube", good.substr(0, good.rfind(' ', good.size() - 40)));
    EXPECT_EQ(errorOf(cutCube).rfind(cutCube.string() + ":", 0), 0u);
    EXPECT_NE(errorOf(cutCube).find(": the file ends where a value should be"), std::string::npos)
        << errorOf(cutCube);
    // The first value, on line 10, a word.
    const std::size_t first = good.find("\n -2 2 ");
    const std::string word = good.substr(0, first) + "\n x2" + good.substr(first + 4);
    const auto wordCube = dir.write("word.cube", word);
    EXPECT_EQ(errorOf(wordCube), wordCube.string() + ":10:2: 'x2' is not a number (a value)");
    const std::size_t count = good.find("  4  0.25");
    const std::string mixed = good.substr(0, count) + " -4" + good.substr(count + 3);
    const auto mixedCube = dir.write("mixed.cube", mixed);
    EXPECT_EQ(errorOf(mixedCube),
              mixedCube.string() +
                  ": the point counts (lines 4 to 6) must all be positive (Bohr) or all negative (Angstrom)");
    const auto longer = dir.write("long.cube", good + " 1.0\n");
    EXPECT_NE(errorOf(longer).find(": more values than its grid holds"), std::string::npos)
        << errorOf(longer);
    ImportOptions third;
    third.select = 2;
    const auto two = dir.write("two.cube", good);
    EXPECT_EQ(errorOf(two, third), two.string() + ": has 2 data set(s); there is no data set 2");
    const std::string goodXsf = xsf();
    const auto cutXsf = dir.write("cut.xsf", goodXsf.substr(0, goodXsf.find(" END_DATAGRID_3D")));
    EXPECT_NE(
        errorOf(cutXsf).find(": expected END_DATAGRID_3D after the grid's 60 values, found the file's end"),
        std::string::npos)
        << errorOf(cutXsf);
    std::string badCount = goodXsf;
    badCount.replace(badCount.find("  5 4 3"), 7, "  5 x 3");
    const auto countXsf = dir.write("count.xsf", badCount);
    EXPECT_EQ(errorOf(countXsf), countXsf.string() + ":18:5: 'x' is not a whole number (a point count)");
    const auto noGrid = dir.write("atoms.xsf", " ATOMS\n 6 0 0 0\n");
    EXPECT_EQ(errorOf(noGrid), noGrid.string() + ": has no 3-D data grid (no BEGIN_BLOCK_DATAGRID_3D block)");
    const auto xsfTwo = dir.write("two.xsf", goodXsf);
    EXPECT_EQ(errorOf(xsfTwo, third), xsfTwo.string() + ": has 2 data set(s); there is no data set 2");
    const auto unknown = dir.write("a.xyz", "x");
    EXPECT_EQ(errorOf(unknown).rfind(unknown.string() + ": unknown scan format '.xyz'", 0), 0u);
    const auto slc =
        dir.write("b.slc", "11111\n4 4 1\n8\n1 1 1\n0\n0\n0\n1\n0 0 X\n5 X\n\x90\x01\x02\x03\x04");
    EXPECT_EQ(errorOf(slc), slc.string() + ": SLC slice 0 decodes past its size");
    EXPECT_EQ(errorOf(dir / "missing.nii"), (dir / "missing.nii").string() + ": no such file");
}

}  // namespace
}  // namespace volt

#include <OpenImageIO/imageio.h>

namespace volt {
namespace {

// kZ pages of kX x kY uint16 samples stored(i, j, k) + 10 (all positive), 2 pixels per unit and
// ImageJ's slice spacing 2.5: as a multi-page TIFF, and as a folder of single-page slices.
void writeTiffPages(const std::filesystem::path& path, int first, int count) {
    auto out = OIIO::ImageOutput::create(path.string());
    ASSERT_TRUE(out);
    OIIO::ImageSpec spec(kX, kY, 1, OIIO::TypeDesc::UINT16);
    spec.attribute("XResolution", 2.0f);
    spec.attribute("YResolution", 2.0f);
    spec.attribute("ImageDescription", "ImageJ=1.53t\nimages=3\nslices=3\nspacing=2.5\n");
    std::vector<OIIO::ImageSpec> specs(std::size_t(count), spec);
    ASSERT_TRUE(out->open(path.string(), count, specs.data()));
    for (int k = first; k < first + count; ++k) {
        if (k > first) {
            ASSERT_TRUE(out->open(path.string(), spec, OIIO::ImageOutput::AppendSubimage));
        }
        std::vector<std::uint16_t> page;
        for (int j = 0; j < kY; ++j)
            for (int i = 0; i < kX; ++i) page.push_back(std::uint16_t(stored(i, j, k) + 10));
        ASSERT_TRUE(out->write_image(OIIO::TypeDesc::UINT16, page.data()));
    }
    out->close();
}

TEST(ScanImport, TiffStackMultiPageAndFolderOfSlices) {
    TempDir dir;
    auto at = [](int i, int j, int k) { return openvdb::Vec3d(0.5 * i, 0.5 * j, 2.5 * k); };
    writeTiffPages(dir / "stack.tif", 0, kZ);
    expectScan(importScan(dir / "stack.tif", {}), 1.0, 10.0, at);
    std::filesystem::create_directory(dir / "slices");
    for (int k = 0; k < kZ; ++k) writeTiffPages(dir / "slices" / ("z" + std::to_string(k) + ".tif"), k, 1);
    expectScan(importScan(dir / "slices", {}), 1.0, 10.0, at);
    ImportOptions given;
    given.spacing = std::array<double, 3>{1.0, 2.0, 3.0};
    expectScan(importScan(dir / "stack.tif", given), 1.0, 10.0,
               [](int i, int j, int k) { return openvdb::Vec3d(1.0 * i, 2.0 * j, 3.0 * k); });
}

}  // namespace
}  // namespace volt
