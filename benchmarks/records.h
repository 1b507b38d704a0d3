// Accuracy records: one JSON object per line per (method, dataset, instance). Reports and the
// regression guard read only these (DESIGN.md, "Data, truth and records").
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace castbench::bench {

struct Record {
  std::string family;   // "tour", "cylinder", ...
  std::string method;   // registry name
  std::string dataset;  // catalogue name or file stem
  std::uint64_t seed = 0;
  long long instance = 0;
  std::string termination;  // ToString(Termination)
  double seconds = 0;
  std::map<std::string, double> metrics;      // named figures (length, gap, n, ...)
  std::map<std::string, std::string> labels;  // extra text fields (the method auto chose, ...)
  // The suite case the record belongs to (0-based, the same in every shard) and the number of
  // cases in the whole suite; -1 when not written by a suite. `castbench merge` orders by case.
  long long case_index = -1, cases = -1;

  double Metric(const std::string& key, double fallback = -1) const {
    auto it = metrics.find(key);
    return it == metrics.end() ? fallback : it->second;
  }
};

// A deterministic 1/n of a suite's cases (`evaluate --shard K/N`, 0 <= K < N): case c belongs
// to shard k iff c mod n == k. Suites enumerate every case in the same order in every shard,
// skip the cases of other shards, and number their records with SetCases.
struct Shard {
  long long k = 0, n = 1;
  bool Take(long long c) const { return c % n == k; }
};
// "K/N"; throws std::invalid_argument naming the problem.
Shard ParseShard(const std::string& text);
// Stamps `cases` (the suite's total) on every record.
void SetCases(std::vector<Record>* records, long long cases);

// Shards' records into one list in the unsharded order (by case, then as written). Throws
// std::invalid_argument when a case appears in two inputs, a case is missing, a record lacks
// its case index, or the inputs disagree on the number of cases. `names` name the inputs.
std::vector<Record> MergeShards(const std::vector<std::vector<Record>>& inputs,
                                const std::vector<std::string>& names);

std::string ToJsonLine(const Record& r);
// Throws std::runtime_error naming the line on malformed input.
Record ParseJsonLine(const std::string& line, const std::string& file, long line_no);

void WriteRecords(const std::string& path, const std::vector<Record>& records);
std::vector<Record> ReadRecords(const std::string& path);

}  // namespace castbench::bench
