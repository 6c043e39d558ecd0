// One Monte Carlo sample of r6-schuler (gyrobench sweep monte-carlo's unit of work, expm) against
// its own limit, in one run (ratios from the same run: the machine is shared):
//
//   mc/sample   monte_carlo_sample: the case built for the seed, solved, its error measured —
//               the sweep's work per sample, over seeds 1..400
//   mc/limit    the same 400 samples' matrix exponentials alone (each segment's augmented matrix
//               for every step length the propagator uses on it: to the first output inside it,
//               the output spacing, to its end) plus the bare x <- Φ x + c loop over the outputs
//               (fixed-size 4 x 4): the arithmetic no implementation can skip
//
// Counter: s_per_sample (CPU seconds per sample).  The target: sample <= 1.3 x limit.
#include "gyrobench/cases/registry.hpp"
#include "gyrobench/models/vertical_model.hpp"
#include "gyrobench/solvers/solvers.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/verify/case.hpp"
#include "gyrobench/verify/problem_case.hpp"

#include <benchmark/benchmark.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

namespace {

using namespace gyro;

constexpr int kSamples = 400;

void per_sample(benchmark::State& st) {
  st.counters["s_per_sample"] =
      benchmark::Counter(kSamples, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_mc_sample(benchmark::State& st) {
  const Case* c = find_case("r6-schuler");
  const SolverInfo* s = find_solver("expm");
  for (auto _ : st) {
    double sink = 0;
    for (long i = 0; i < kSamples; ++i) sink += monte_carlo_sample(*c, *s, i).rel_linf;
    benchmark::DoNotOptimize(sink);
  }
  per_sample(st);
  double exps = 0;
  for (long i = 0; i < kSamples; ++i)
    exps += static_cast<double>(monte_carlo_sample(*c, *s, i).counters.matrix_exponentials);
  st.counters["exps_per_sample"] = exps / kSamples;
}

// What the limit exponentiates: per sample, (segment matrix, step length) for every step length
// the propagator uses on each segment, and the sample's output count.
struct LimitWork {
  using Aug = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 12, 12>;
  std::vector<std::pair<Aug, double>> exps;
  std::size_t outputs = 0;
};

std::vector<LimitWork> limit_work() {
  const Case* c = find_case("r6-schuler");
  std::vector<LimitWork> out;
  for (long i = 0; i < kSamples; ++i) {
    const auto run = build_case(*c, {{"seed", static_cast<double>(i + 1)}});
    const auto* pc = dynamic_cast<const ProblemCaseRun<4>*>(run.get());
    if (!pc || !pc->problem().lti) throw std::logic_error("mc/limit: r6-schuler is not a piecewise-LTI problem");
    const Problem<4>& pr = pc->problem();
    LimitWork w;
    w.outputs = pr.times.size();
    for (std::size_t k = 0; k < pr.lti->size(); ++k) {
      const LtiSegment<4> sg = pr.lti->at(k);
      const Eigen::Index q = sg.z0.size();
      LimitWork::Aug M = LimitWork::Aug::Zero(4 + q, 4 + q);
      M.topLeftCorner(4, 4) = sg.A;
      M.topRightCorner(4, q) = sg.G;
      M.bottomRightCorner(q, q) = sg.F;
      // The distinct step lengths on this segment: to each output inside it, then to its end.
      std::vector<double> hs;
      double t = sg.t_begin;
      auto add = [&](double h) {
        if (h <= 0) return;
        for (double g : hs)
          if (std::abs(g - h) <= 1e-12 * std::max(g, 1.0)) return;
        hs.push_back(h);
      };
      for (double o : pr.times)
        if (o > sg.t_begin && o <= sg.t_end) {
          add(o - t);
          t = o;
        }
      add(sg.t_end - t);
      for (double h : hs) w.exps.emplace_back(M, h);
    }
    out.push_back(std::move(w));
  }
  return out;
}

void BM_mc_limit(benchmark::State& st) {
  static const std::vector<LimitWork> work = limit_work();
  const Eigen::Matrix4d Phi = (Eigen::Matrix4d::Identity() * 0.999 + Eigen::Matrix4d::Constant(1e-4)).eval();
  const Eigen::Vector4d cvec = Eigen::Vector4d::Constant(1e-6);
  for (auto _ : st) {
    double sink = 0;
    for (const LimitWork& w : work) {
      for (const auto& [M, h] : w.exps) {
        const LimitWork::Aug E = (M * h).exp();
        sink += E(0, 0);
      }
      std::vector<std::array<double, 4>> out(w.outputs);
      Eigen::Vector4d x = Eigen::Vector4d::Constant(1e-3);
      for (std::size_t k = 0; k < w.outputs; ++k) {
        x = Phi * x + cvec;
        for (int i = 0; i < 4; ++i) out[k][static_cast<std::size_t>(i)] = x[i];
      }
      sink += out.back()[0];
    }
    benchmark::DoNotOptimize(sink);
  }
  per_sample(st);
  double exps = 0;
  for (const LimitWork& w : work) exps += static_cast<double>(w.exps.size());
  st.counters["exps_per_sample"] = exps / kSamples;
}

}  // namespace

BENCHMARK(BM_mc_sample)->Name("mc/sample")->Unit(benchmark::kMillisecond)->Repetitions(5);
BENCHMARK(BM_mc_limit)->Name("mc/limit")->Unit(benchmark::kMillisecond)->Repetitions(5);
