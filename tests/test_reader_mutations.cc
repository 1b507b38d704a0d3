// Bad files as a new user makes them: every header field of a small PCD and PLY file replaced
// by zeros, negatives, huge and non-numeric values, lines dropped and doubled, the file cut at
// every length and bytes flipped. Each reader must either read a cloud that keeps its contract
// or throw a FormatError that names the file; nothing else (issue 13: 11 of 2,000 mutated
// 60-point PCD files ended in "cannot create std::vector larger than max_size()"). Also the
// regression inputs found by the fuzzers (tests/fixtures/fuzz/, each with the error expected).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "algorithms/core/rng.h"
#include "datasets/calibration_session.h"
#include "datasets/inspect_session.h"
#include "datasets/point_cloud.h"
#include "datasets/point_file.h"
#include "datasets/tsplib.h"

namespace castbench::datasets {
namespace {

namespace fs = std::filesystem;

std::string TempDir() {
  const fs::path dir = fs::temp_directory_path() / ("castbench_mut_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir.string();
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

// 60 labelled points, unorganised (height 1) or as a 10 x 6 grid with two invalid pixels.
CloudFile Sixty(bool organised) {
  CloudFile c;
  c.width = organised ? 10 : 60;
  c.height = organised ? 6 : 1;
  for (int i = 0; i < 60; ++i) {
    const float f = static_cast<float>(i);
    c.xyz.emplace_back(0.5f * f - 3, 1.25f * static_cast<float>(i % 7), 300.0f + 0.01f * f * f);
    c.surface.push_back(i % 4 - 1);
    c.boundary.push_back(static_cast<std::uint8_t>(i % 3 == 0));
  }
  if (organised) {
    const float nan = std::numeric_limits<float>::quiet_NaN();
    c.xyz[7] = c.xyz[33] = Eigen::Vector3f(nan, nan, nan);
  }
  return c;
}

struct Outcome {
  int read = 0, rejected = 0;
};

// Parses `bytes` as `name` (in memory; every 16th case also from a file through
// ReadPointCloud, the path detect-holes takes); fails the test on anything but a valid cloud or
// a FormatError naming the file.
void Check(const std::string& dir, const std::string& name, const std::string& bytes,
           const std::string& what, Outcome* out) {
  static int calls = 0;
  const std::string path = dir + "/" + name;
  try {
    if (calls++ % 16 == 0) {
      Spit(path, bytes);
      const PointCloud pc = ReadPointCloud(path);
      ASSERT_FALSE(pc.points.empty()) << what;
      for (const auto& p : pc.points) ASSERT_TRUE(p.allFinite()) << what;
      ASSERT_TRUE(pc.surface.empty() || pc.surface.size() == pc.points.size()) << what;
      ASSERT_TRUE(pc.boundary.empty() || pc.boundary.size() == pc.points.size()) << what;
    } else {
      const CloudData c = ParseCloudData(bytes, path);
      ASSERT_GE(c.width, 1) << what;
      ASSERT_GE(c.height, 1) << what;
      ASSERT_EQ(static_cast<std::size_t>(c.width) * static_cast<std::size_t>(c.height),
                c.xyz.size())
          << what;
      ASSERT_TRUE(c.surface.empty() || c.surface.size() == c.xyz.size()) << what;
      ASSERT_TRUE(c.boundary.empty() || c.boundary.size() == c.xyz.size()) << what;
    }
    ++out->read;
  } catch (const FormatError& e) {
    ASSERT_NE(std::string(e.what()).find(path), std::string::npos) << what << ": " << e.what();
    ++out->rejected;
  } catch (const std::exception& e) {
    FAIL() << what << ": not a FormatError: " << e.what();
  }
}

// Header values a user or a broken writer might leave.
const char* const kValues[] = {"0",
                               "-1",
                               "1",
                               "2",
                               "59",
                               "61",
                               "4294967295",
                               "4294967296",
                               "18446744073709551615",
                               "99999999999999999999999",
                               "1e9",
                               "x",
                               "",
                               "nan",
                               "3.5",
                               "65536 65536",
                               "-0"};

// Every mutation of one header line: each value for each of its fields, the line dropped,
// doubled, its fields repeated. Then truncations and byte flips over the whole file.
void Mutate(const std::string& dir, const std::string& ext, const std::string& file,
            std::uint64_t seed, Outcome* out) {
  const std::size_t header_end = file.find(ext == ".pcd" ? "DATA" : "end_header");
  ASSERT_NE(header_end, std::string::npos);
  const std::size_t body = file.find('\n', header_end) + 1;
  std::vector<std::string> lines;
  {
    std::istringstream hs(file.substr(0, body));
    std::string l;
    while (std::getline(hs, l)) lines.push_back(l);
  }
  const std::string rest = file.substr(body);
  auto join = [&](const std::vector<std::string>& ls) {
    std::string h;
    for (const auto& l : ls) h += l + "\n";
    return h + rest;
  };
  int n = 0;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    std::istringstream ls(lines[i]);
    std::vector<std::string> words;
    std::string w;
    while (ls >> w) words.push_back(w);
    for (std::size_t k = 0; k < words.size(); ++k) {
      for (const char* v : kValues) {
        auto m = words;
        m[k] = v;
        std::string line;
        for (const auto& x : m) line += (line.empty() ? "" : " ") + x;
        auto copy = lines;
        copy[i] = line;
        Check(dir, "m" + std::to_string(n++) + ext, join(copy),
              "line " + std::to_string(i + 1) + " -> '" + line + "'", out);
      }
    }
    auto dropped = lines;
    dropped.erase(dropped.begin() + static_cast<long>(i));
    Check(dir, "m" + std::to_string(n++) + ext, join(dropped),
          "line " + std::to_string(i + 1) + " dropped", out);
    auto doubled = lines;
    doubled.insert(doubled.begin() + static_cast<long>(i), lines[i]);
    Check(dir, "m" + std::to_string(n++) + ext, join(doubled),
          "line " + std::to_string(i + 1) + " doubled", out);
    auto longer = lines;
    longer[i] += words.size() > 1 ? " " + words.back() : " 1";
    Check(dir, "m" + std::to_string(n++) + ext, join(longer),
          "line " + std::to_string(i + 1) + " -> '" + longer[i] + "'", out);
  }
  // Cut at every length in the header and around the body, then at random lengths.
  Rng rng(seed);
  for (std::size_t len = 0; len < file.size(); len += len < body + 64 ? 1 : 1 + rng.Below(40)) {
    Check(dir, "t" + std::to_string(len) + ext, file.substr(0, len),
          "cut at " + std::to_string(len), out);
  }
  for (int r = 0; r < 400; ++r) {
    std::string m = file;
    const int flips = 1 + static_cast<int>(rng.Below(4));
    for (int f = 0; f < flips; ++f) {
      m[rng.Below(m.size())] = static_cast<char>(rng.Below(256));
    }
    Check(dir, "f" + std::to_string(r) + ext, m, "byte flips, round " + std::to_string(r), out);
  }
}

// The same cloud as a big-endian PLY: the little-endian file with every value swapped.
std::string ToBigEndian(const std::string& le) {
  const std::size_t body = le.find('\n', le.find("end_header")) + 1;
  std::string header = le.substr(0, body);
  header.replace(header.find("binary_little_endian"), 20, "binary_big_endian");
  std::string data = le.substr(body);
  // Sixty(false) through WritePly: x y z float, surface int, boundary uchar per vertex.
  for (std::size_t p = 0; p + 17 <= data.size(); p += 17) {
    for (std::size_t k = 0; k < 4; ++k) std::reverse(&data[p + 4 * k], &data[p + 4 * k + 4]);
  }
  return header + data;
}

TEST(ReaderMutations, PcdFilesNeverCrash) {
  const std::string dir = TempDir();
  Outcome total;
  std::uint64_t seed = 1;
  for (bool organised : {false, true}) {
    for (auto enc : {Encoding::kAscii, Encoding::kBinary, Encoding::kBinaryCompressed}) {
      const std::string p = dir + "/good.pcd";
      WritePcd(p, Sixty(organised), enc);
      const std::string file = Slurp(p);
      ASSERT_EQ(ReadPointCloud(p).points.size(), organised ? 58u : 60u);
      Outcome o;
      Mutate(dir, ".pcd", file, seed++, &o);
      EXPECT_GT(o.rejected, 100);
      total.read += o.read;
      total.rejected += o.rejected;
    }
  }
  RecordProperty("read", total.read);
  RecordProperty("rejected", total.rejected);
  fs::remove_all(dir);
}

TEST(ReaderMutations, PlyFilesNeverCrash) {
  const std::string dir = TempDir();
  std::uint64_t seed = 100;
  for (bool organised : {false, true}) {
    for (auto enc : {Encoding::kAscii, Encoding::kBinary}) {
      const std::string p = dir + "/good.ply";
      WritePly(p, Sixty(organised), enc);
      const std::string file = Slurp(p);
      ASSERT_EQ(ReadPointCloud(p).points.size(), organised ? 58u : 60u);
      Outcome o;
      Mutate(dir, ".ply", file, seed++, &o);
      EXPECT_GT(o.rejected, 100);
      if (enc == Encoding::kBinary && !organised) {
        const std::string be = ToBigEndian(file);
        Spit(p, be);
        const CloudData a = ParseCloudData(file, "a.ply"), b = ReadCloudData(p);
        ASSERT_EQ(a.xyz, b.xyz);
        ASSERT_EQ(a.surface, b.surface);
        ASSERT_EQ(a.boundary, b.boundary);
        Mutate(dir, ".ply", be, seed++, &o);
      }
    }
  }
  fs::remove_all(dir);
}

// A directory given as a file (issue 13: a directory named x.ply ended in std::bad_alloc).
TEST(ReaderMutations, DirectoriesAreNamedAsSuch) {
  const std::string dir = TempDir();
  for (const std::string name : {"x.ply", "x.pcd", "x.xyz", "x.csv", "x.ds"}) {
    const std::string p = dir + "/" + name;
    fs::create_directories(p);
    try {
      ReadPointCloud(p);
      FAIL() << p;
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(p + ": is a directory"), std::string::npos) << e.what();
    }
  }
  fs::create_directories(dir + "/x.tsp");
  EXPECT_THROW(ReadTsplib(dir + "/x.tsp"), FormatError);
  fs::remove_all(dir);
}

// Inputs the fuzzers found (fuzz/, scripts/fuzz.sh), kept as fixtures: MANIFEST lists each
// file with its reader and a fragment of the error it must now give.
TEST(ReaderMutations, FuzzFindingsStayFixed) {
  const std::string root = CASTBENCH_FIXTURES "/fuzz";
  std::ifstream manifest(root + "/MANIFEST");
  ASSERT_TRUE(manifest) << root;
  std::string line;
  int n = 0;
  while (std::getline(manifest, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream ls(line);
    std::string reader, file, fragment;
    ls >> reader >> file;
    std::getline(ls, fragment);
    fragment.erase(0, fragment.find_first_not_of(' '));
    const std::string text = Slurp(root + "/" + file);
    ASSERT_FALSE(text.empty()) << file;
    try {
      if (reader == "tsplib") {
        ParseTsplib(text, file);
      } else if (reader == "tour") {
        ParseTsplibTour(text, file);
      } else if (reader == "xyz") {
        ParseXyz(text, file);
      } else if (reader == "ds") {
        ParseNistDs(text, file);
      } else if (reader == "ply" || reader == "pcd") {
        ParseCloudData(text, file);
      } else if (reader == "session") {
        ReadCalibrationSession(root + "/" + file);
      } else if (reader == "poses") {
        ReadInspectionPoses(root + "/" + file);
      } else if (reader == "calibration") {
        ReadInspectionCalibration(root + "/" + file);
      } else {
        FAIL() << "unknown reader " << reader;
      }
      ADD_FAILURE() << file << ": read, expected an error containing '" << fragment << "'";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos)
          << file << ": " << e.what();
    }
    ++n;
  }
  RecordProperty("fixtures", n);
}

}  // namespace
}  // namespace castbench::datasets
