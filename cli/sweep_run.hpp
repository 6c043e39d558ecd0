// The sweep command's driver, shared by its kinds (cmd_sweep.cpp): the settings of the command
// line, a kind's plan for the engine, and running it over ranks and threads with the summary
// stored (sweep_run.cpp).
#pragma once

#include "gyrobench/sweeps/sweep.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

namespace gyro::cli::sweep_run {

struct SweepSettings {
  long points = 10000;
  long samples = 10000;
  long block = 0;   // 0: from the sample count
  int threads = 0;  // 0: the cores of this node over its ranks
  std::string json, out;
  bool resume = false;
  std::string case_id, solver;  // solver: default the first registered exact solver
  std::string case_file;
  std::vector<std::string> vary;
  long manoeuvres = 0;  // sweep case --samples: draws of [random_manoeuvre] per point (0: the file's manoeuvre)
};

// What a kind of sweep gives the engine, and how it reads the result.
struct SweepPlan {
  std::string kind;
  SweepJob job;
  nlohmann::ordered_json settings;  // with the job's sample count and block: sweep.json
  std::string case_id, solver;
  SweepFolderLock lock;             // rank 0's hold on --out, until the plan's summary is stored
  std::vector<std::string> inputs;  // the files the sweep reads (an output may not be one)
};

// The threads of this rank: --threads, or the cores of this node over its ranks.
int threads_of(const SweepSettings& set);
// --block, or a block from the sample count.
long block_of(const SweepSettings& set, long samples);
// The statistics of one output of a group (std::logic_error if the sweep has no such output).
const SweepStat& stat(const SweepGroup& g, const std::string& name);
// Runs the plan on every rank; rank 0 writes the summary and returns the groups.  The command's
// own checks (bad input) are done before, on every rank alike.
std::optional<SweepDocument> execute(SweepPlan& plan, const SweepSettings& set);
// The summary to --out's summary.json and --json.
void store(const SweepDocument& d, const SweepSettings& set);
// The first failed sample by index, whatever the split: exit 1 after the summary is stored.
int report_failures(const SweepDocument& d);

}  // namespace gyro::cli::sweep_run
