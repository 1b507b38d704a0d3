#include "benchmarks/records.h"

#include <algorithm>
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
  if (r.case_index >= 0) {
    j["case"] = r.case_index;
    j["cases"] = r.cases;
  }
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
    r.case_index = j.value("case", -1LL);
    r.cases = j.value("cases", -1LL);
    if (j.contains("labels")) {
      for (const auto& [k, v] : j.at("labels").items()) r.labels[k] = v.get<std::string>();
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw std::runtime_error(where + "record is missing a field or has a wrong type (" + e.what() +
                             ")");
  }
}

Shard ParseShard(const std::string& text) {
  const auto slash = text.find('/');
  auto number = [&](const std::string& t, long long* v) {
    if (t.empty() || t.size() > 9 || t.find_first_not_of("0123456789") != std::string::npos)
      return false;
    *v = std::stoll(t);
    return true;
  };
  Shard s;
  if (slash == std::string::npos || !number(text.substr(0, slash), &s.k) ||
      !number(text.substr(slash + 1), &s.n) || s.n < 1 || s.k >= s.n) {
    throw std::invalid_argument("--shard expects K/N with 0 <= K < N, found '" + text + "'");
  }
  return s;
}

void SetCases(std::vector<Record>* records, long long cases) {
  for (auto& r : *records) r.cases = cases;
}

std::vector<Record> MergeShards(const std::vector<std::vector<Record>>& inputs,
                                const std::vector<std::string>& names) {
  long long cases = -1;
  std::string cases_from;
  std::map<long long, std::size_t> owner;  // case -> input that holds it
  std::vector<std::pair<long long, const Record*>> all;
  for (std::size_t f = 0; f < inputs.size(); ++f) {
    long long line = 0;
    for (const auto& r : inputs[f]) {
      ++line;
      const std::string where = names[f] + ": record " + std::to_string(line);
      if (r.case_index < 0 || r.cases < 1 || r.case_index >= r.cases) {
        throw std::invalid_argument(where + " has no case index (not written by evaluate?)");
      }
      if (cases < 0) {
        cases = r.cases;
        cases_from = names[f];
      } else if (r.cases != cases) {
        throw std::invalid_argument(where + " belongs to a suite of " + std::to_string(r.cases) +
                                    " cases, " + cases_from + " to one of " +
                                    std::to_string(cases) + " (different suite options?)");
      }
      auto [it, fresh] = owner.emplace(r.case_index, f);
      if (!fresh && it->second != f) {
        throw std::invalid_argument("case " + std::to_string(r.case_index) + " is in both " +
                                    names[it->second] + " and " + names[f] +
                                    " (a shard given twice?)");
      }
      all.emplace_back(r.case_index, &r);
    }
  }
  if (cases < 0) throw std::invalid_argument("no records to merge");
  std::string missing;
  long long n_missing = 0;
  for (long long c = 0; c < cases; ++c) {
    if (owner.count(c)) continue;
    if (++n_missing <= 10) missing += (missing.empty() ? "" : ", ") + std::to_string(c);
  }
  if (n_missing > 0) {
    throw std::invalid_argument(std::to_string(n_missing) + " of " + std::to_string(cases) +
                                " cases missing (" + missing + (n_missing > 10 ? ", ..." : "") +
                                "): a shard not run or not given?");
  }
  std::stable_sort(all.begin(), all.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<Record> out;
  out.reserve(all.size());
  for (const auto& [c, r] : all) out.push_back(*r);
  return out;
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
