#include "gyrobench/sweeps/design_sweep.hpp"

#include "gyrobench/models/constants.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/sweeps/study.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

namespace gyro {

namespace {

// The quantity a key gives (two keys of one quantity cannot both vary).
std::string quantity_of(const std::string& key) {
  if (key == "s" || key == "damping_time_min") return "the damping (s or damping_time_min)";
  if (key == "r" || key == "free_period_min") return "the stiffness (r or free_period_min)";
  return key;
}

}  // namespace

DesignSweep make_design_sweep(const std::filesystem::path& file, const std::vector<DesignAxis>& axes,
                              const Solver& solver, long manoeuvres) {
  if (axes.empty() || axes.size() > 2)
    throw CaseInputError("sweep case: give one or two --vary (a line or a plane of the instrument's parameters)");
  std::set<std::string> quantities;
  const auto& keys = instrument_keys_to_vary();
  for (const auto& a : axes) {
    if (std::find(keys.begin(), keys.end(), a.key) == keys.end())
      throw CaseInputError(fmt::format(
          "--vary {}: not a parameter a sweep can vary (these can: s, damping_time_min, k, r, free_period_min)",
          a.key));
    if (!quantities.insert(quantity_of(a.key)).second)
      throw CaseInputError(fmt::format("--vary {}: {} is varied twice", a.key, quantity_of(a.key)));
  }
  DesignSweep d;
  d.file = file.string();
  d.axes = axes;
  d.solver = &solver;
  const std::string text = read_case_file_text(file);
  const CaseFileSpec base = parse_case_spec(text, file.string(), file.parent_path());
  d.inputs = base.inputs;
  if (base.gyroframe)
    throw CaseFileError(file.string() +
                        ": sweep case varies Roitenberg's vertical's instrument; this file is the gyroframe's");
  d.case_id = base.info.id;
  if (manoeuvres < 0 || manoeuvres > 100'000'000)
    throw CaseInputError("sweep case: --samples must be from 1 to 10^8 manoeuvres per point");
  if (manoeuvres > 0) {
    if (!base.random_manoeuvre)
      throw CaseFileError(file.string() +
                          ": sweep case --samples draws from a [random_manoeuvre] table; this "
                          "file has none (without --samples the file's own [manoeuvre] runs)");
    d.random = true;
    d.samples_per_point = manoeuvres;
  }
  const int n0 = axes[0].n, n1 = axes.size() == 2 ? axes[1].n : 1;
  if (static_cast<long>(n0) * n1 > 1'000'000) throw CaseInputError("sweep case: more than 10^6 grid points");
  if (static_cast<double>(n0) * n1 * static_cast<double>(d.samples_per_point) > 2e9)
    throw CaseInputError("sweep case: more than 2 x 10^9 samples (grid points x --samples)");
  for (int i = 0; i < n0; ++i)
    for (int j = 0; j < n1; ++j) {
      std::vector<std::pair<std::string, double>> v = {{axes[0].key, axes[0].at(i)}};
      if (axes.size() == 2) v.emplace_back(axes[1].key, axes[1].at(j));
      try {
        d.points.push_back(vary_instrument(base, text, file.string(), v));
      } catch (const CaseFileError& e) {
        std::string at;
        for (const auto& [k, x] : v) at += fmt::format("{}{} = {:.6g}", at.empty() ? "" : ", ", k, x);
        throw CaseFileError(fmt::format("sweep case: at {}: {}", at, e.what()));
      }
    }
  return d;
}

const std::vector<std::string>& design_outputs() {
  static const std::vector<std::string> o = {"max_tilt_arcmin", "max_abs_alpha_arcmin", "max_abs_beta_arcmin",
                                             "max_W_arcmin",    "W_m_inf_arcmin",       "max_W_over_W_m_inf"};
  return o;
}

std::vector<std::pair<std::string, double>> design_point_inputs(const DesignSweep& d, long group) {
  const int n1 = d.axes.size() == 2 ? d.axes[1].n : 1;
  std::vector<std::pair<std::string, double>> v = {{d.axes[0].key, d.axes[0].at(static_cast<int>(group / n1))}};
  if (d.axes.size() == 2) v.emplace_back(d.axes[1].key, d.axes[1].at(static_cast<int>(group % n1)));
  return v;
}

CaseFileSpec design_sample_spec(const DesignSweep& d, long index) {
  const CaseFileSpec& point = d.points.at(static_cast<std::size_t>(index / d.samples_per_point));
  if (!d.random) return point;
  return with_manoeuvre(point, draw_manoeuvre(*point.random_manoeuvre, index % d.samples_per_point));
}

SweepSample design_sample(const DesignSweep& d, long index) {
  const long group = index / d.samples_per_point;
  SweepSample s;
  s.inputs = design_point_inputs(d, group);
  if (d.random) s.inputs.emplace_back("manoeuvre_draw", static_cast<double>(index % d.samples_per_point));
  CaseFileSpec spec;
  try {
    spec = design_sample_spec(d, index);
  } catch (const CaseFileError& e) {  // a drawn manoeuvre the file's rules refuse is this sample's failure
    s.failure = e.what();
    return s;
  }
  const LoadedCase lc = make_file_case(spec);
  const std::unique_ptr<CaseRun> run = build_case(*lc.c);
  const RunOutput out = run->run(*d.solver, sample_options(*run, *d.solver), false);
  s.counters = out.counters;
  if (out.status != SolveStatus::ok) {
    s.failure = out.message.empty() ? std::string("the solve failed") : out.message;
    return s;
  }
  const Deviations dv = deviations_of(spec, out.numeric, false);
  using constants::arcmin;
  s.outputs = {{"max_tilt_arcmin", dv.max_tilt / arcmin},
               {"max_abs_alpha_arcmin", dv.max_alpha / arcmin},
               {"max_abs_beta_arcmin", dv.max_beta / arcmin}};
  if (dv.W_m_inf) {
    s.outputs.emplace_back("max_W_arcmin", dv.max_W / arcmin);
    s.outputs.emplace_back("W_m_inf_arcmin", *dv.W_m_inf / arcmin);
    if (*dv.W_m_inf > 0) s.outputs.emplace_back("max_W_over_W_m_inf", dv.max_W / *dv.W_m_inf);  // v_m = 0: none
  }
  return s;
}

}  // namespace gyro
