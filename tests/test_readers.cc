// TSPLIB and point-file readers: every layout and metric, and the errors for bad files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "datasets/file_text.h"
#include "datasets/point_file.h"
#include "datasets/tsplib.h"

namespace castbench::datasets {
namespace {

// A 4-node symmetric matrix written in every EXPLICIT layout.
const double kM[4][4] = {{0, 3, 5, 9}, {3, 0, 4, 7}, {5, 4, 0, 2}, {9, 7, 2, 0}};

std::string Explicit(const std::string& format) {
  std::string s =
      "NAME: m4\nTYPE: TSP\nDIMENSION: 4\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
      "EDGE_WEIGHT_FORMAT: " +
      format + "\nEDGE_WEIGHT_SECTION\n";
  auto add = [&](int i, int j) { s += std::to_string(static_cast<int>(kM[i][j])) + " "; };
  for (int i = 0; i < 4; ++i) {
    for (int j = 0; j < 4; ++j) {
      if (format == "FULL_MATRIX")
        add(i, j);
      else if ((format == "UPPER_ROW" || format == "LOWER_COL") && j > i)
        add(i, j);
      else if ((format == "LOWER_ROW" || format == "UPPER_COL") && j < i)
        add(i, j);
      else if ((format == "UPPER_DIAG_ROW" || format == "LOWER_DIAG_COL") && j >= i)
        add(i, j);
      else if ((format == "LOWER_DIAG_ROW" || format == "UPPER_DIAG_COL") && j <= i)
        add(i, j);
    }
    s += "\n";
  }
  return s + "EOF\n";
}

// Every byte of a regular file (NUL and CR included, in one read sized from the file); a file
// whose size the system reports as 0 but which has content (procfs) read to its end; a
// directory and a missing file named.
TEST(FileText, WholeFileWhateverItsReportedSize) {
  const auto path = std::filesystem::temp_directory_path() / "castbench_file_text.bin";
  std::string bytes;
  for (int i = 0; i < 200000; ++i) bytes.push_back(static_cast<char>((i * 7919) % 256));
  {
    std::ofstream out(path, std::ios::binary);
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  EXPECT_EQ(ReadFileText(path.string()), bytes);
  std::filesystem::remove(path);
  const std::string status = ReadFileText("/proc/self/status");
  EXPECT_NE(status.find("Name:"), std::string::npos);
  EXPECT_GT(status.size(), 100u);
  try {
    ReadFileText(std::filesystem::temp_directory_path().string());
    ADD_FAILURE() << "a directory was read";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ReadFileText("/nonexistent/castbench.ply"), FormatError);
}

TEST(Tsplib, EveryExplicitLayout) {
  for (const std::string f :
       {"FULL_MATRIX", "UPPER_ROW", "LOWER_ROW", "UPPER_DIAG_ROW", "LOWER_DIAG_ROW", "UPPER_COL",
        "LOWER_COL", "UPPER_DIAG_COL", "LOWER_DIAG_COL"}) {
    const auto t = ParseTsplib(Explicit(f), f);
    ASSERT_EQ(t.instance.size(), 4) << f;
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) EXPECT_EQ(t.instance(i, j), kM[i][j]) << f << i << j;
  }
}

TEST(Tsplib, CoordinateMetricsFollowTsplib95) {
  const std::string head = "NAME : t\nTYPE : TSP\nDIMENSION : 2\nEDGE_WEIGHT_TYPE : ";
  const std::string body = "\nNODE_COORD_SECTION\n1 0 0\n2 3 4.3\n3 10 0\nEOF\n";
  const std::string head3 = "NAME : t\nTYPE : TSP\nDIMENSION : 3\nEDGE_WEIGHT_TYPE : ";
  EXPECT_EQ(ParseTsplib(head3 + "EUC_2D" + body, "e").instance(0, 1), 5);   // 5.243 -> 5
  EXPECT_EQ(ParseTsplib(head3 + "CEIL_2D" + body, "c").instance(0, 1), 6);  // ceil 5.243
  // ATT: r = sqrt(100 / 10) = 3.162, nint 3 < r, so 4.
  EXPECT_EQ(ParseTsplib(head3 + "ATT" + body, "a").instance(0, 2), 4);
  (void)head;
  const std::string geo =
      "NAME: g\nTYPE: TSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: GEO\n"
      "NODE_COORD_SECTION\n1 38.24 20.42\n2 39.57 26.15\nEOF\n";
  // ulysses16 nodes 1 and 2: the TSPLIB GEO distance is 509.
  EXPECT_EQ(ParseTsplib(geo, "g").instance(0, 1), 509);
}

void ExpectError(const std::string& text, const std::string& fragment) {
  try {
    ParseTsplib(text, "bad.tsp");
    FAIL() << "expected FormatError containing '" << fragment << "'";
  } catch (const FormatError& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("bad.tsp"), std::string::npos) << e.what();
  }
}

TEST(Tsplib, MalformedFilesAreRejectedWithTheirReason) {
  ExpectError("", "empty file");
  ExpectError("NAME: x\nTYPE: TSP\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n",
              "DIMENSION");
  ExpectError(
      "NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"
      "2 1 1\n",
      "ends after 2 of 3");
  ExpectError(
      "NAME: x\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"
      "2 1 abc\n",
      "found 'abc'");
  ExpectError(
      "NAME: x\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"
      "2 1 nan\n",
      "non-finite");
  ExpectError("NAME: x\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_3D\nNODE_COORD_SECTION\n1 0 0\n",
              "unsupported EDGE_WEIGHT_TYPE");
  ExpectError(
      "NAME: x\nTYPE: ATSP\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\n"
      "EDGE_WEIGHT_SECTION\n0 1 2 0\n",
      "not supported");
  ExpectError(
      "NAME: x\nDIMENSION: 3\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: "
      "UPPER_ROW\nEDGE_WEIGHT_SECTION\n1 2\n",
      "file ends early");
  ExpectError(
      "NAME: x\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EXPLICIT\nEDGE_WEIGHT_FORMAT: "
      "FULL_MATRIX\nEDGE_WEIGHT_SECTION\n0 1\n2 0\n",
      "not symmetric");
  ExpectError(
      "NAME: x\nDIMENSION: 2\nEDGE_WEIGHT_TYPE: EUC_2D\nNODE_COORD_SECTION\n1 0 0\n"
      "1 1 1\n",
      "appears twice");
  ExpectError("this is not a tsp file\n", "expected 'KEY : VALUE'");
}

TEST(Tsplib, TourFiles) {
  const auto t =
      ParseTsplibTour("NAME: t\nTYPE: TOUR\nDIMENSION: 3\nTOUR_SECTION\n1\n3\n2\n-1\n", "t");
  EXPECT_EQ(t, (std::vector<int>{0, 2, 1}));
  EXPECT_THROW(ParseTsplibTour("NAME: t\nDIMENSION: 3\nTOUR_SECTION\n1\n3\n", "t"), FormatError);
  EXPECT_THROW(ParseTsplibTour("NAME: t\nDIMENSION: 3\nTOUR_SECTION\n1\n3\n3\n-1\n", "t"),
               FormatError);
  EXPECT_THROW(ParseTsplibTour("NAME: t\nDIMENSION: 3\nTOUR_SECTION\n1\n2\n-1\n", "t"),
               FormatError);
  // Without DIMENSION the tour must still be a permutation of 1..k.
  EXPECT_EQ(ParseTsplibTour("NAME: t\nTOUR_SECTION\n2 1 3\n-1\nEOF\n", "t").size(), 3u);
  EXPECT_THROW(ParseTsplibTour("NAME: t\nTOUR_SECTION\n1 3\n-1\n", "t"), FormatError);
}

TEST(PointFiles, XyzCsvAndNist) {
  const auto a = ParseXyz("# features\n1 2 3\n4,5,6\n\n7\t8\t9\n", "a.xyz");
  ASSERT_EQ(a.points.size(), 3u);
  EXPECT_EQ(a.dims, 3);
  EXPECT_EQ(a.points[1], Vec3(4, 5, 6));
  const auto b = ParseXyz("x,y\n1,2\n3,4\n", "b.csv");
  EXPECT_EQ(b.dims, 2);
  EXPECT_EQ(b.points[1], Vec3(3, 4, 0));
  const auto c = ParseNistDs("2\n1 2 3\n4 5 6\n", "c.ds");
  EXPECT_EQ(c.points.size(), 2u);
}

TEST(PointFiles, BadFilesNameTheLineAndProblem) {
  auto expect = [](auto fn, const std::string& fragment) {
    try {
      fn();
      FAIL() << "expected FormatError with '" << fragment << "'";
    } catch (const FormatError& e) {
      EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
    }
  };
  expect([] { ParseXyz("", "e.xyz"); }, "no points");
  expect([] { ParseXyz("1 2 3\n4 5\n", "m.xyz"); }, "m.xyz:2");
  expect([] { ParseXyz("1 2 3\n4 nan 5\n", "n.xyz"); }, "not finite");
  expect([] { ParseXyz("1 2 3\n4 x 5\n", "x.xyz"); }, "found 'x'");
  expect([] { ParseXyz("1 2 3 4\n", "f.xyz"); }, "2 or 3 coordinates");
  expect([] { ParseNistDs("3\n1 2 3\n", "t.ds"); }, "1 of 3 points");
  expect([] { ParseNistDs("abc\n", "h.ds"); }, "number of points");
  EXPECT_THROW(ReadPlainPointFile("/nonexistent/file.xyz"), FormatError);
  EXPECT_THROW(ReadPlainPointFile("file.obj"), FormatError);
}

}  // namespace
}  // namespace castbench::datasets
