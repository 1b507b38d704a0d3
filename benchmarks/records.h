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

  double Metric(const std::string& key, double fallback = -1) const {
    auto it = metrics.find(key);
    return it == metrics.end() ? fallback : it->second;
  }
};

std::string ToJsonLine(const Record& r);
// Throws std::runtime_error naming the line on malformed input.
Record ParseJsonLine(const std::string& line, const std::string& file, long line_no);

void WriteRecords(const std::string& path, const std::vector<Record>& records);
std::vector<Record> ReadRecords(const std::string& path);

}  // namespace castbench::bench
