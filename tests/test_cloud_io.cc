// PLY / PCD / XYZ round trips with labels and organised grids, and the errors for malformed,
// truncated and inconsistent files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "datasets/point_cloud.h"
#include "generators/scenes.h"

namespace castbench::datasets {
namespace {

namespace fs = std::filesystem;

std::string TempPath(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("castbench_io_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return (dir / name).string();
}

std::string Slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void Spit(const std::string& p, const std::string& text) {
  std::ofstream out(p, std::ios::binary);
  out << text;
}

// A 4 x 3 organised cloud with two invalid pixels.
CloudFile Organised() {
  CloudFile c;
  c.width = 4;
  c.height = 3;
  for (int i = 0; i < 12; ++i) {
    const float f = static_cast<float>(i);
    c.xyz.emplace_back(0.125f * f - 1, 2.5f + 0.001f * f, 400.0f + 0.37f * f);
    c.surface.push_back(i % 3 - 1);
    c.boundary.push_back(static_cast<std::uint8_t>(i % 2));
  }
  const float nan = std::numeric_limits<float>::quiet_NaN();
  c.xyz[5] = Eigen::Vector3f(nan, nan, nan);
  c.xyz[10] = Eigen::Vector3f(nan, nan, nan);
  return c;
}

void ExpectSame(const CloudFile& a, const CloudFile& b, double tol) {
  ASSERT_EQ(a.width, b.width);
  ASSERT_EQ(a.height, b.height);
  ASSERT_EQ(a.xyz.size(), b.xyz.size());
  for (std::size_t i = 0; i < a.xyz.size(); ++i) {
    if (!a.xyz[i].allFinite()) {
      EXPECT_FALSE(b.xyz[i].allFinite()) << i;
      continue;
    }
    EXPECT_LE((a.xyz[i] - b.xyz[i]).norm(), tol) << i;
    EXPECT_EQ(a.surface[i], b.surface[i]) << i;
    EXPECT_EQ(a.boundary[i], b.boundary[i]) << i;
  }
}

void ExpectIdentical(const CloudData& a, const CloudData& b) {
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  ASSERT_EQ(a.xyz.size(), b.xyz.size());
  for (std::size_t i = 0; i < a.xyz.size(); ++i) ASSERT_EQ(a.xyz[i], b.xyz[i]) << i;
  EXPECT_EQ(a.surface, b.surface);
  EXPECT_EQ(a.boundary, b.boundary);
}

// Binary little-endian vertex-only PLY files are read directly, not by PCL: both paths must
// give the same cloud, for our own files and for other property types and orders.
TEST(CloudIo, DirectPlyReaderEqualsPcl) {
  const auto scans = generators::GenerateScene(
      generators::BuildScene("paper-specimen",
                             generators::ResolveParams(*generators::FindScene("paper-specimen"),
                                                       {{"width", "160"}, {"height", "120"}})),
      3);
  const auto sp = generators::Splice(scans);
  CloudFile c;
  c.width = static_cast<int>(sp.points.size());
  for (const auto& q : sp.points) c.xyz.push_back(q.cast<float>());
  c.surface = sp.surface;
  c.boundary = sp.boundary;
  const std::string ply = TempPath("direct.ply");
  WritePly(ply, c, Encoding::kBinary);
  ExpectIdentical(ReadCloudData(ply), ReadPlyDataPcl(ply));
  // double coordinates, a short label, properties in another order, an extra property.
  std::string body;
  auto put = [&body](const auto& v) { body.append(reinterpret_cast<const char*>(&v), sizeof v); };
  for (int i = 0; i < 3; ++i) {
    put(static_cast<std::uint8_t>(i % 2));
    put(0.1 * i + 1e-9);
    put(static_cast<float>(7 * i));
    put(-2.5 * i);
    put(static_cast<double>(i + 100));
    put(static_cast<std::int16_t>(i - 1));
  }
  const std::string mixed = TempPath("mixed.ply");
  Spit(mixed,
       "ply\nformat binary_little_endian 1.0\ncomment hand-made\nelement vertex 3\n"
       "property uchar boundary\nproperty double x\nproperty float intensity\n"
       "property double y\nproperty double z\nproperty short surface\nend_header\n" +
           body);
  const CloudData d = ReadCloudData(mixed);
  ExpectIdentical(d, ReadPlyDataPcl(mixed));
  ASSERT_EQ(d.xyz.size(), 3u);
  EXPECT_EQ(d.xyz[2], Vec3(0.2 + 1e-9, -5.0, 102.0));
  EXPECT_EQ(d.surface, (std::vector<std::int32_t>{-1, 0, 1}));
  EXPECT_EQ(d.boundary, (std::vector<std::uint8_t>{0, 1, 0}));
}

TEST(CloudIo, PlyAndPcdRoundTrips) {
  const CloudFile c = Organised();
  for (const auto enc : {Encoding::kBinary, Encoding::kAscii}) {
    const std::string tag = enc == Encoding::kBinary ? "bin" : "asc";
    const std::string ply = TempPath("rt_" + tag + ".ply"), pcd = TempPath("rt_" + tag + ".pcd");
    WritePly(ply, c, enc);
    ExpectSame(c, ReadPly(ply), enc == Encoding::kBinary ? 0 : 1e-4);
    WritePcd(pcd, c, enc);
    ExpectSame(c, ReadPcd(pcd), enc == Encoding::kBinary ? 0 : 1e-4);
    const PointCloud pc = ReadPointCloud(ply);
    EXPECT_EQ(pc.points.size(), 10u);
    EXPECT_EQ(pc.invalid, 2u);
    EXPECT_EQ(pc.width, 4);
    EXPECT_EQ(pc.height, 3);
    ASSERT_EQ(pc.pixel.size(), 10u);
    EXPECT_EQ(pc.pixel[5], 6u);  // pixel 5 was invalid
    EXPECT_EQ(pc.surface[5], c.surface[6]);
    EXPECT_EQ(ReadPointCloud(pcd).points.size(), 10u);
  }
  // Unlabelled, unorganised.
  CloudFile u;
  u.width = 3;
  u.xyz = {Eigen::Vector3f(1, 2, 3), Eigen::Vector3f(4, 5, 6), Eigen::Vector3f(7, 8, 9)};
  const std::string p = TempPath("plain.ply");
  WritePly(p, u, Encoding::kBinary);
  const PointCloud pc = ReadPointCloud(p);
  EXPECT_EQ(pc.points.size(), 3u);
  EXPECT_TRUE(pc.surface.empty());
  EXPECT_EQ(pc.points[2], Vec3(7, 8, 9));
  const std::string x = TempPath("plain.xyz");
  WriteXyz(x, Organised());
  EXPECT_EQ(ReadPointCloud(x).points.size(), 10u);
}

TEST(CloudIo, DoubleCoordinatesKeepTheirPrecision) {
  const std::string p = TempPath("double.ply");
  Spit(p,
       "ply\nformat ascii 1.0\nelement vertex 2\nproperty double x\nproperty double y\n"
       "property double z\nend_header\n100000.0001 -2.5 3\n1 2 3\n");
  const PointCloud pc = ReadPointCloud(p);
  ASSERT_EQ(pc.points.size(), 2u);
  EXPECT_NEAR(pc.points[0].x(), 100000.0001, 1e-9);
}

// A generated scan survives the trip through PLY and PCD: every valid pixel, its label and its
// grid position; the same seed writes the same bytes and another seed other bytes.
TEST(CloudIo, GeneratedScanRoundTrip) {
  using namespace generators;
  const auto params = ResolveParams(
      *FindScene("casting"), {{"width", "96"}, {"height", "80"}, {"spacing", "2"}, {"views", "2"}});
  auto to_file = [](const Scan& s) {
    CloudFile c;
    c.width = s.width;
    c.height = s.height;
    c.xyz = s.xyz;
    c.surface = s.surface;
    c.boundary = s.boundary;
    return c;
  };
  const SceneSetup setup = BuildScene("casting", params, 3);
  const auto a = GenerateScene(setup, 3), b = GenerateScene(setup, 3), c = GenerateScene(setup, 4);
  const Scan& scan = a.scans[1];
  for (const std::string ext : {".ply", ".pcd"}) {
    const std::string p = TempPath("scan" + ext);
    if (ext == ".ply")
      WritePly(p, to_file(scan), Encoding::kBinary);
    else
      WritePcd(p, to_file(scan), Encoding::kBinary);
    const PointCloud pc = ReadPointCloud(p);
    ASSERT_EQ(pc.points.size(), scan.valid) << ext;
    ASSERT_EQ(pc.invalid, scan.xyz.size() - scan.valid);
    for (std::size_t k = 0; k < pc.points.size(); ++k) {
      const std::size_t i = pc.pixel[k];
      ASSERT_EQ(pc.points[k], scan.xyz[i].cast<double>());
      ASSERT_EQ(pc.surface[k], scan.surface[i]);
      ASSERT_EQ(pc.boundary[k], scan.boundary[i]);
    }
  }
  const std::string pa = TempPath("sa.ply"), pb = TempPath("sb.ply"), pc = TempPath("sc.ply");
  WritePly(pa, to_file(a.scans[1]), Encoding::kBinary);
  WritePly(pb, to_file(b.scans[1]), Encoding::kBinary);
  WritePly(pc, to_file(c.scans[1]), Encoding::kBinary);
  EXPECT_EQ(Slurp(pa), Slurp(pb));
  EXPECT_NE(Slurp(pa), Slurp(pc));
}

TEST(CloudIo, SameCloudSameBytes) {
  const std::string a = TempPath("a.ply"), b = TempPath("b.ply");
  WritePly(a, Organised(), Encoding::kBinary);
  WritePly(b, Organised(), Encoding::kBinary);
  EXPECT_EQ(Slurp(a), Slurp(b));
}

void ExpectRejected(const std::string& path, const std::string& fragment) {
  try {
    ReadPointCloud(path);
    FAIL() << path << ": expected FormatError containing '" << fragment << "'";
  } catch (const FormatError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(path), std::string::npos) << m;
    EXPECT_NE(m.find(fragment), std::string::npos) << m;
  }
}

TEST(CloudIo, BadFilesAreRejected) {
  const CloudFile c = Organised();
  const std::string good_bin = TempPath("good.ply"), good_asc = TempPath("good_a.ply");
  WritePly(good_bin, c, Encoding::kBinary);
  WritePly(good_asc, c, Encoding::kAscii);
  const std::string bin = Slurp(good_bin), asc = Slurp(good_asc);

  const std::string t1 = TempPath("trunc.ply");
  Spit(t1, bin.substr(0, bin.size() - 7));
  ExpectRejected(t1, "truncated");
  const std::string t2 = TempPath("trunc_a.ply");
  Spit(t2, asc.substr(0, asc.find("end_header") + 11 + 40));
  ExpectRejected(t2, "truncated");
  const std::string t3 = TempPath("count.ply");
  std::string bad = bin;
  bad.replace(bad.find("element vertex 10"), 17, "element vertex 11");
  Spit(t3, bad);
  ExpectRejected(t3, "vert");
  const std::string t4 = TempPath("noend.ply");
  Spit(t4, "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n");
  ExpectRejected(t4, "end_header");
  const std::string t5 = TempPath("notply.ply");
  Spit(t5, "hello\n");
  ExpectRejected(t5, "not a PLY");
  const std::string t6 = TempPath("noz.ply");
  Spit(t6,
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nend_header\n1 "
       "2\n");
  ExpectRejected(t6, "'z'");
  const std::string t7 = TempPath("word.ply");
  Spit(t7,
       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "end_header\n1 2 3\n4 five 6\n");
  ExpectRejected(t7, "five");
  const std::string t8 = TempPath("nan.ply");
  Spit(t8,
       "ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "end_header\n1 2 3\n4 nan 6\n");
  ExpectRejected(t8, "non-finite");
  const std::string t9 = TempPath("extra.ply");
  Spit(t9,
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "end_header\n1 2 3\n4 5 6\n");
  ExpectRejected(t9, "trailing");
  ExpectRejected(TempPath("missing.ply"), "cannot open");

  const std::string good_pcd = TempPath("good.pcd");
  WritePcd(good_pcd, c, Encoding::kBinary);
  const std::string pcd = Slurp(good_pcd);
  const std::string p1 = TempPath("trunc.pcd");
  Spit(p1, pcd.substr(0, pcd.find("DATA binary\n") + 12 + 12 * 17 - 5));
  ExpectRejected(p1, "truncated");
  const std::string p2 = TempPath("points.pcd");
  bad = pcd;
  bad.replace(bad.find("POINTS 12"), 9, "POINTS 13");
  Spit(p2, bad);
  ExpectRejected(p2, "WIDTH x HEIGHT");
  const std::string p3 = TempPath("trunc_a.pcd");
  WritePcd(p3, c, Encoding::kAscii);
  const std::string pa = Slurp(p3);
  Spit(p3, pa.substr(0, pa.rfind('\n', pa.size() - 2) + 1));
  ExpectRejected(p3, "truncated");
  const std::string p4 = TempPath("unorg_nan.pcd");
  CloudFile u = c;
  u.width = 12;
  u.height = 1;
  WritePcd(p4, u, Encoding::kBinary);
  ExpectRejected(p4, "unorganised");
  // An ascii PLY whose range grid disagrees with its vertices.
  const std::string t10 = TempPath("grid.ply");
  Spit(t10,
       "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\nproperty "
       "float z\n"
       "element range_grid 2\nproperty list uchar int vertex_indices\nend_header\n1 2 3\n1 0\n1 "
       "1\n");
  ExpectRejected(t10, "range_grid");
}

}  // namespace
}  // namespace castbench::datasets
