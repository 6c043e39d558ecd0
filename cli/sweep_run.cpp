#include "sweep_run.hpp"

#include "args.hpp"
#include "environment.hpp"
#include "output.hpp"
#include "sweep_comm.hpp"

#include "gyrobench/results/json.hpp"
#include "gyrobench/results/owned_file.hpp"
#include "gyrobench/sweeps/sweep.hpp"
#include "gyrobench/verify/parallel.hpp"

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <thread>

namespace gyro::cli::sweep_run {

int threads_of(const SweepSettings& set) {
  if (set.threads > 0) return set.threads;
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / launch_info().local_size);
}

long block_of(const SweepSettings& set, long samples) {
  // Blocks are the unit of resume and of the ranks' share; the summary does not depend on them.
  return set.block > 0 ? set.block : std::clamp(samples / 64, 1L, 1000L);
}

const SweepStat& stat(const SweepGroup& g, const std::string& name) {
  for (const auto& s : g.outputs)
    if (s.name == name) return s;
  throw std::logic_error("sweep: no output " + name);
}

std::optional<SweepDocument> execute(SweepPlan& plan, const SweepSettings& set) {
  if (!set.json.empty()) {
    check_output_file(set.json, "sweep: --json");
    check_not_an_input(set.json, "sweep: --json", plan.inputs);
    // The sweep folder is the sweep's own: its settings, shards, locks and summary.
    namespace fs = std::filesystem;
    std::error_code ec;
    if (!set.out.empty() && fs::weakly_canonical(fs::absolute(set.json).parent_path(), ec) ==
                                fs::weakly_canonical(fs::absolute(set.out), ec))
      throw UsageError("sweep: --json " + printable(set.json) + " is inside the sweep folder --out " +
                       printable(set.out) +
                       ", whose files the sweep writes (summary.json is the summary); give a "
                       "file outside it");
  }
  if (!set.out.empty()) check_not_an_input(set.out, "sweep: --out", plan.inputs, true);
  auto comm = make_program_comm();
  const int threads = threads_of(set);
  plan.settings["samples"] = plan.job.samples;
  plan.settings["block"] = plan.job.block_size;
  SweepOutput out;
  out.dir = set.out;
  out.resume = set.resume;
  out.settings = plan.settings.dump(1) + '\n';
  // Rank 0 prepares the folder; every rank learns whether it could, and stops alike if not.
  std::string error;
  if (comm->rank() == 0) try {
      plan.lock = prepare_sweep_folder(out);
    } catch (const SweepFolderError& e) {
      error = e.what();
    }
  error = comm->broadcast(error);
  if (!error.empty()) {
    if (comm->rank() == 0) throw UsageError("sweep " + plan.kind + ": " + error);
    return std::nullopt;  // rank 0 says it, once
  }
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult r;
  try {
    r = run_sweep(plan.job, threads, *comm, out);
  } catch (const std::exception& e) {
    if (comm->size() == 1) throw;
    std::fprintf(stderr, "gyrobench: sweep %s: rank %d: %s\n", plan.kind.c_str(), comm->rank(), e.what());
    comm->abort(kExitFailed);
    throw;
  }
  if (comm->rank() != 0) return std::nullopt;
  if (r.rejected_records > 0)
    std::fprintf(stderr,
                 "gyrobench: sweep %s: --resume: %ld block record%s did not check and ran again (the first: %s)\n",
                 plan.kind.c_str(), r.rejected_records, r.rejected_records == 1 ? "" : "s", r.first_rejected.c_str());
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  SweepDocument d;
  d.sweep = plan.kind;
  d.case_id = plan.case_id;
  d.solver = plan.solver;
  d.samples = plan.job.samples;
  d.groups = std::move(r.groups);
  std::printf("sweep %s: %ld samples on %d rank%s x %d thread%s in %.3g s%s\n", plan.kind.c_str(), plan.job.samples,
              comm->size(), comm->size() == 1 ? "" : "s", threads, threads == 1 ? "" : "s", secs,
              r.resumed_blocks > 0
                  ? fmt::format(" ({} of {} blocks done before, resumed)", r.resumed_blocks, r.blocks).c_str()
                  : "");
  return d;
}

void store(const SweepDocument& d, const SweepSettings& set) {
  if (set.out.empty() && set.json.empty()) return;  // nothing is written: nothing to serialise
  // The groups' elements on the sweep's threads (a grid's summary is megabytes of histograms),
  // spliced into the bytes one serialisation gives.
  std::vector<std::string> elements(d.groups.size());
  parallel_for(
      d.groups.size(), threads_of(set), "summary",
      [&](std::size_t i) { elements[i] = sweep_group_element(d.groups[i]); }, false);
  const std::string text = sweep_document_json(d, elements);
  if (!set.out.empty()) write_owned_file(std::filesystem::path(set.out) / "summary.json", text);
  if (!set.json.empty()) write_output_file(set.json, text);
}

int report_failures(const SweepDocument& d) {
  long failed = 0, first = -1;
  std::string why;
  for (const auto& g : d.groups) {
    failed += g.failed;
    if (g.failed > 0 && (first < 0 || g.first_failed < first)) {
      first = g.first_failed;
      why = g.first_failure;
    }
  }
  if (failed == 0) return kExitOk;
  std::fprintf(stderr, "gyrobench: sweep %s: %ld of %ld samples failed; the first, sample %ld: %s\n", d.sweep.c_str(),
               failed, d.samples, first, why.c_str());
  return kExitFailed;
}
}  // namespace gyro::cli::sweep_run
