#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "benchmarks/records.h"
#include "reports/markdown.h"

namespace castbench::bench {
namespace {

TEST(Records, RoundTripThroughJsonLines) {
  Record r;
  r.family = "tour";
  r.method = "held_karp";
  r.dataset = "uniform_fov_n8";
  r.seed = 3;
  r.instance = 2;
  r.termination = "optimal";
  r.seconds = 0.25;
  r.metrics["length"] = 1234.5;
  r.metrics["lower_bound"] = std::nan("");
  r.labels["ran"] = "held_karp";
  const std::string path =
      (std::filesystem::temp_directory_path() / "castbench_records_test.jsonl").string();
  WriteRecords(path, {r, r});
  const auto back = ReadRecords(path);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[1].method, "held_karp");
  EXPECT_EQ(back[1].seed, 3u);
  EXPECT_EQ(back[1].Metric("length"), 1234.5);
  EXPECT_TRUE(std::isnan(back[1].Metric("lower_bound")));  // NaN travels as null
  EXPECT_EQ(back[1].labels.at("ran"), "held_karp");
  std::filesystem::remove(path);
}

TEST(Records, MalformedLinesNameTheLine) {
  try {
    ParseJsonLine("{\"method\": 3}", "r.jsonl", 7);
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("r.jsonl:7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(ParseJsonLine("not json", "r.jsonl", 1), std::runtime_error);
}

TEST(Markdown, TablesAndNumbers) {
  reports::Table t({"a", "b"});
  t.Row({"1", "2"});
  EXPECT_EQ(t.Markdown(), "| a | b |\n|---|---:|\n| 1 | 2 |\n");
  // A pipe inside a cell (|dD|) is escaped, so it does not start a new column.
  reports::Table p({"|dD|", "b"});
  p.Row({"|x| / y", "2"});
  EXPECT_EQ(p.Markdown(), "| \\|dD\\| | b |\n|---|---:|\n| \\|x\\| / y | 2 |\n");
  EXPECT_EQ(reports::Fmt(1.23456, 2), "1.23");
  EXPECT_EQ(reports::Percent(0.069), "6.9 %");
  EXPECT_EQ(reports::Fmt(-1, 2, true), "—");
}

}  // namespace
}  // namespace castbench::bench
