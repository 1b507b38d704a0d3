#include "benchmarks/records.h"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace castbench::bench {

std::string ToJsonLine(const Record& r) {
  nlohmann::ordered_json j;
  j["family"] = r.family;
  j["method"] = r.method;
  j["dataset"] = r.dataset;
  j["seed"] = r.seed;
  j["instance"] = r.instance;
  j["termination"] = r.termination;
  j["seconds"] = r.seconds;
  nlohmann::ordered_json m = nlohmann::ordered_json::object();
  for (const auto& [k, v] : r.metrics) {
    if (std::isfinite(v))
      m[k] = v;
    else
      m[k] = nullptr;  // JSON has no NaN; a missing figure is null
  }
  j["metrics"] = m;
  if (!r.labels.empty()) j["labels"] = r.labels;
  return j.dump();
}

Record ParseJsonLine(const std::string& line, const std::string& file, long line_no) {
  const std::string where = file + ":" + std::to_string(line_no) + ": ";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(line);
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + "not a JSON record (" + e.what() + ")");
  }
  try {
    Record r;
    r.family = j.value("family", "");
    r.method = j.at("method").get<std::string>();
    r.dataset = j.at("dataset").get<std::string>();
    r.seed = j.value("seed", std::uint64_t{0});
    r.instance = j.value("instance", 0LL);
    r.termination = j.value("termination", "");
    r.seconds = j.value("seconds", 0.0);
    if (j.contains("metrics")) {
      for (const auto& [k, v] : j.at("metrics").items()) {
        r.metrics[k] = v.is_null() ? std::nan("") : v.get<double>();
      }
    }
    if (j.contains("labels")) {
      for (const auto& [k, v] : j.at("labels").items()) r.labels[k] = v.get<std::string>();
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + "record is missing a field or has a wrong type (" + e.what() +
                             ")");
  }
}

void WriteRecords(const std::string& path, const std::vector<Record>& records) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error(path + ": cannot write");
  for (const auto& r : records) out << ToJsonLine(r) << '\n';
  if (!out) throw std::runtime_error(path + ": write failed");
}

std::vector<Record> ReadRecords(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open records file");
  std::vector<Record> out;
  std::string line;
  long no = 0;
  while (std::getline(in, line)) {
    ++no;
    if (line.empty()) continue;
    out.push_back(ParseJsonLine(line, path, no));
  }
  return out;
}

}  // namespace castbench::bench
