// castbench merge OUT IN...: the record files of a sharded suite (evaluate --shard K/N) into
// one file in the order of the unsharded run (by case index, then as written). A case found
// in two inputs, a case missing, records without case index or from suites with different
// case counts are errors (exit 2) naming the files.
#include <filesystem>
#include <iostream>

#include "apps/cli.h"
#include "benchmarks/records.h"

namespace castbench::cli {

namespace {

struct MergeArgs {
  std::string out;
  std::vector<std::string> inputs;
};

void RunMerge(const MergeArgs& a) {
  namespace fs = std::filesystem;
  std::vector<std::vector<bench::Record>> inputs;
  for (const auto& in : a.inputs) {
    std::error_code ec;
    if (fs::exists(a.out) && fs::equivalent(a.out, in, ec)) {
      throw UsageError("merge: the output " + a.out + " is also an input");
    }
    if (!fs::is_regular_file(in)) throw UsageError(in + ": not a record file");
    try {
      inputs.push_back(bench::ReadRecords(in));
    } catch (const std::runtime_error& e) {
      throw UsageError(e.what());  // a malformed record file is bad input
    }
  }
  const std::vector<bench::Record> merged = bench::MergeShards(inputs, a.inputs);
  bench::WriteRecords(a.out, merged);
  std::cerr << "castbench: merged " << merged.size() << " records (" << merged.front().cases
            << " cases) from " << a.inputs.size() << " files into " << a.out << "\n";
}

}  // namespace

void AddMergeVerb(CLI::App& app) {
  auto a = std::make_shared<MergeArgs>();
  auto* cmd = app.add_subcommand(
      "merge", "Combine the record files of evaluate --shard K/N runs into one, in case order");
  cmd->add_option("out", a->out, "Merged record file to write")->required();
  cmd->add_option("inputs", a->inputs, "Shard record files (SUITE.shardKofN.jsonl)")
      ->required()
      ->expected(1, -1);
  cmd->callback([a] { RunMerge(*a); });
}

}  // namespace castbench::cli
