// A case file's [random_manoeuvre] (case_file.hpp) and the design sweep on its draws
// (design_sweep.hpp): the table is read and checked like every other, a draw depends on its
// number alone and stays inside the distribution, and a design sweep's sample on draw j gives
// exactly the numbers of the same instrument and manoeuvre written out as a case file of its own.
#include "gyrobench/casefile/case_file.hpp"
#include "gyrobench/models/roitenberg_closed_forms.hpp"
#include "gyrobench/sweeps/design_sweep.hpp"
#include "gyrobench/sweeps/monte_carlo.hpp"
#include "gyrobench/sweeps/study.hpp"
#include "gyrobench/verify/random.hpp"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <unistd.h>

namespace fs = std::filesystem;
using gyro::CaseFileError;

namespace {

const double kDeg = M_PI / 180;

const std::string kHead =
    "[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[earth]\nlatitude_deg = 60\n[manoeuvre]\nspeed = 8\n"
    "[initial]\nsettled = true\n[output]\nt_end_s = 1200\nintervals = 120\n";
const std::string kRandom =
    "[random_manoeuvre]\nsegments = 6\nduration_s = [60, 300]\nturn_rate_deg_s = [-1, 1]\nstraight_share = 0.3\n"
    "speed = [2, 10]\ncourse_deg = [0, 360]\n";

gyro::CaseFileSpec spec_of(const std::string& text) {
  return gyro::parse_case_spec(text, "r.toml", fs::temp_directory_path());
}

std::string refusal(const std::string& random_table) {
  try {
    spec_of(kHead + random_table);
  } catch (const CaseFileError& e) {
    return e.what();
  }
  return {};
}

}  // namespace

TEST(RandomManoeuvre, TableIsRead) {
  const gyro::CaseFileSpec s = spec_of(kHead + kRandom);
  ASSERT_TRUE(s.random_manoeuvre);
  const gyro::RandomManoeuvreSpec& r = *s.random_manoeuvre;
  EXPECT_EQ(r.segments, 6);
  EXPECT_EQ(r.duration.lo, 60);
  EXPECT_EQ(r.duration.hi, 300);
  EXPECT_DOUBLE_EQ(r.turn_rate.hi, 1 * kDeg);
  EXPECT_EQ(r.straight_share, 0.3);
  EXPECT_DOUBLE_EQ(r.course.hi, 2 * M_PI);
  EXPECT_TRUE(s.settled);
  // A number is a fixed value (lo = hi); the file's own manoeuvre is still the case's.
  const gyro::CaseFileSpec f = spec_of(kHead + "[random_manoeuvre]\nsegments = 2\nspeed = 5\n");
  EXPECT_EQ(f.random_manoeuvre->speed.lo, 5);
  EXPECT_EQ(f.random_manoeuvre->speed.hi, 5);
  EXPECT_FALSE(spec_of(kHead).random_manoeuvre);
}

// Each bad value is one line naming the key (and a typo the nearest key).
TEST(RandomManoeuvre, BadTablesAreRefused) {
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[random_manoeuvre]\nduration_s = 60\n", "needs 'segments'"},
      {"[random_manoeuvre]\nsegments = 0\n", "segments must be a whole number"},
      {"[random_manoeuvre]\nsegments = 2.5\n", "segments must be a whole number"},
      {"[random_manoeuvre]\nsegments = 2\nduration_s = [300, 60]\n", "lo <= hi"},
      {"[random_manoeuvre]\nsegments = 2\nduration_s = [0, 60]\n",
       "duration_s must be [lo, hi] with lo at least 1e-06 s"},
      // Spans the time line does not resolve (were "lti segments do not cover the time line").
      {"[random_manoeuvre]\nsegments = 2\nduration_s = [1e-300, 1e-300]\n", "got lo = 1e-300"},
      {"[random_manoeuvre]\nsegments = 2\nduration_s = [1, 2, 3]\n", "two numbers"},
      {"[random_manoeuvre]\nsegments = 2\nduration_s = [1, \"x\"]\n", "two numbers"},
      {"[random_manoeuvre]\nsegments = 2\nspeed = [-1, 3]\n", "speed must be >= 0"},
      {"[random_manoeuvre]\nsegments = 2\nstraight_share = 1.5\n", "from 0 to 1"},
      {"[random_manoeuvre]\nsegments = 2\nturn_rate = 0.01\nturn_rate_deg_s = 1\n", "give one"},
      {"[random_manoeuvre]\nsegments = 2\nturn_rate_deg = 1\n", "did you mean 'turn_rate_deg_s'"},
      {"[random_manoeuvre]\nsegments = 2\nspeed = inf\n", "finite"},
  };
  for (const auto& [table, want] : bad) {
    const std::string msg = refusal(table);
    EXPECT_NE(msg.find(want), std::string::npos) << table << "\n-> " << msg;
    EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  }
  try {
    spec_of("random_manoeuvre = 3\n" + kHead);
    ADD_FAILURE() << "random_manoeuvre = 3 was accepted";
  } catch (const CaseFileError& e) {
    EXPECT_NE(std::string(e.what()).find("must be a table"), std::string::npos) << e.what();
  }
  // The gyroframe moves smoothly: it has no segment manoeuvres to draw.
  try {
    spec_of(
        "[instrument]\nmodel = \"gyroframe\"\nmoments = \"merkin\"\nB = 100\nml = 1\n[earth]\nlatitude_deg = 45\n"
        "[manoeuvre]\nspeed = 10\n[output]\nt_end_s = 100\n" +
        kRandom);
    ADD_FAILURE() << "a gyroframe file with [random_manoeuvre] was accepted";
  } catch (const CaseFileError& e) {
    EXPECT_NE(std::string(e.what()).find("random_manoeuvre"), std::string::npos) << e.what();
  }
}

// A draw is a function of its number: the same manoeuvre twice, another for another number,
// every drawn value inside its range, the speed continuous and the straight share as asked.
TEST(RandomManoeuvre, DrawsAreKeyedByNumberAndInsideTheDistribution) {
  const gyro::RandomManoeuvreSpec r = *spec_of(kHead + kRandom).random_manoeuvre;
  long straight = 0, turning = 0;
  const long draws = 3000;
  for (long j = 0; j < draws; ++j) {
    const auto m = gyro::draw_manoeuvre(r, j), again = gyro::draw_manoeuvre(r, j);
    ASSERT_EQ(m->segments().size(), 6u);
    const auto a = m->at(0.0);
    EXPECT_GE(a.v, 2);
    EXPECT_LE(a.v, 10);
    EXPECT_GE(a.psi, 0);
    EXPECT_LT(a.psi, 2 * M_PI);
    for (std::size_t i = 0; i < 6; ++i) {
      const auto& sg = m->segments()[i];
      EXPECT_EQ(sg.duration, again->segments()[i].duration);
      EXPECT_EQ(sg.turn_rate, again->segments()[i].turn_rate);
      EXPECT_EQ(sg.accel, again->segments()[i].accel);
      EXPECT_EQ(sg.speed_jump, 0);  // the speed is continuous
      if (i < 5) {
        EXPECT_GE(sg.duration, 60);
        EXPECT_LE(sg.duration, 300);
        // Each leg ends at a speed inside [2, 10] (to rounding of v0 + a d: 1e-13 m/s).
        const double v_end = m->speed_at_start(i) + sg.accel * sg.duration;
        EXPECT_GE(v_end, 2 - 1e-13);
        EXPECT_LE(v_end, 10 + 1e-13);
      } else {
        EXPECT_TRUE(std::isinf(sg.duration));  // the last leg runs to the end
        EXPECT_EQ(sg.accel, 0);
      }
      EXPECT_LE(std::abs(sg.turn_rate), 1 * kDeg);
      (sg.turn_rate == 0 ? straight : turning)++;
    }
  }
  // 18000 legs: the straight share 0.3 has a binomial standard deviation of
  // sqrt(0.3 * 0.7 / 18000) = 0.0034; 5 of them (0.017) fail a wrong share, not chance.
  const double share = static_cast<double>(straight) / static_cast<double>(straight + turning);
  EXPECT_NEAR(share, 0.3, 5 * std::sqrt(0.3 * 0.7 / 18000.0));
  EXPECT_NE(gyro::draw_manoeuvre(r, 0)->at(0.0).v, gyro::draw_manoeuvre(r, 1)->at(0.0).v);
  EXPECT_THROW(gyro::draw_manoeuvre(r, -1), gyro::CaseInputError);
}

// A settled start is settled on the new manoeuvre's start; given angles are kept.
TEST(RandomManoeuvre, WithManoeuvreResettles) {
  const gyro::CaseFileSpec s = spec_of(kHead + kRandom);
  const auto m = gyro::draw_manoeuvre(*s.random_manoeuvre, 7);
  const gyro::CaseFileSpec w = gyro::with_manoeuvre(s, m);
  const auto in0 = m->at(0.0);
  const auto want = gyro::roitenberg::speed_deviation(s.instrument, in0.psi, in0.v);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(w.x0[i], want[i]) << i;
  std::string given = kHead;
  given.replace(given.find("settled = true"), 14, "alpha_arcmin = 3");
  const gyro::CaseFileSpec g = spec_of(given + kRandom);
  EXPECT_FALSE(g.settled);
  EXPECT_EQ(gyro::with_manoeuvre(g, m).x0, g.x0);
}

// The design sweep's sample on draw j is the grid point's instrument on that manoeuvre: the same
// outputs, to the bit, as the manoeuvre written out segment by segment ({:.17g} round-trips a
// double) in a case file of its own with the point's instrument, solved and measured by study's
// deviations.  This covers the draw, the resettling per point and per draw, and the indexing
// (sample i = point i / M, draw i % M).
TEST(RandomManoeuvre, DesignSampleIsTheDrawnManoeuvreAsACaseFile) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-random-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path file = dir / "r.toml";
  std::ofstream(file) << kHead << kRandom;
  const long M = 5;
  const gyro::DesignSweep d = gyro::make_design_sweep(file, {{"s", 0.005, 0.02, 3}, {"free_period_min", 4, 10, 2}},
                                                      gyro::get_solver("expm"), M);
  EXPECT_EQ(d.samples(), 3 * 2 * M);
  const gyro::SolverInfo* expm = gyro::find_solver("expm");
  ASSERT_NE(expm, nullptr);
  for (long index : {0L, 4L, 13L, 29L}) {  // first, a point's last draw, a middle one, the very last
    const gyro::SweepSample got = gyro::design_sample(d, index);
    ASSERT_TRUE(got.failure.empty()) << got.failure;
    const long point = index / M, draw = index % M;
    ASSERT_EQ(got.inputs.back().first, "manoeuvre_draw");
    EXPECT_EQ(got.inputs.back().second, static_cast<double>(draw));
    // The manoeuvre written out, with the point's parameters as the file's own.
    const auto m = gyro::draw_manoeuvre(*d.points[0].random_manoeuvre, draw);
    const auto a = m->at(0.0);
    std::string text = fmt::format(
        "[instrument]\ns = {:.17g}\nk = 0.02\nfree_period_min = {:.17g}\n[earth]\nlatitude_deg = 60\n"
        "[manoeuvre]\nspeed = {:.17g}\ncourse_deg = {:.17g}\n",
        d.axes[0].at(static_cast<int>(point / 2)), d.axes[1].at(static_cast<int>(point % 2)), a.v, a.psi / kDeg);
    for (const auto& sg : m->segments()) {
      text += "[[manoeuvre.segment]]\n";
      if (std::isfinite(sg.duration)) text += fmt::format("duration_s = {:.17g}\n", sg.duration);
      text += fmt::format("turn_rate = {:.17g}\naccel = {:.17g}\n", sg.turn_rate, sg.accel);
    }
    text += "[initial]\nsettled = true\n[output]\nt_end_s = 1200\nintervals = 120\n";
    const gyro::CaseFileSpec own = spec_of(text);
    const gyro::LoadedCase lc = gyro::make_file_case(own);
    const auto run = gyro::build_case(*lc.c);
    const gyro::RunOutput out = run->run(gyro::get_solver("expm"), gyro::sample_options(*run, *expm), false);
    ASSERT_EQ(out.status, gyro::SolveStatus::ok) << out.message;
    const gyro::Deviations dv = gyro::deviations_of(own, out.numeric, false);
    ASSERT_GE(got.outputs.size(), 3u);
    // The file gives the course in degrees, and psi -> degrees -> psi can move psi by an ulp
    // (2e-16 relative), which moves these maxima by about as much.  1e-12 relative is a
    // thousand times that, and a billion times below what a real mistake makes: the wrong draw,
    // point or start changes them by arc minutes.
    const double arcmin = M_PI / (180 * 60);
    EXPECT_EQ(got.outputs[0].first, "max_tilt_arcmin");
    EXPECT_NEAR(got.outputs[0].second, dv.max_tilt / arcmin, 1e-12 * got.outputs[0].second) << index;
    EXPECT_NEAR(got.outputs[1].second, dv.max_alpha / arcmin, 1e-12 * got.outputs[1].second) << index;
    EXPECT_NEAR(got.outputs[2].second, dv.max_beta / arcmin, 1e-12 * got.outputs[2].second) << index;
  }
  // Without [random_manoeuvre], --samples is refused.
  std::ofstream(dir / "plain.toml") << kHead;
  EXPECT_THROW(gyro::make_design_sweep(dir / "plain.toml", {{"s", 0.005, 0.02, 3}}, gyro::get_solver("expm"), 4),
               CaseFileError);
  fs::remove_all(dir);
}

// Bulgakov's (7.37) is a bound over every velocity history inside the circle of radius v_m from
// a settled start: on drawn manoeuvres the largest |W| stays under W_m(inf) (a theorem, so no
// tolerance beyond the propagator's 1e-12 of W's scale), at a damping where it applies.
TEST(RandomManoeuvre, BallisticBoundHoldsOnDraws) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-random-w-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "r.toml") << kHead << kRandom;
  const long M = 40;
  const gyro::DesignSweep d =
      gyro::make_design_sweep(dir / "r.toml", {{"s", 0.005, 0.015, 2}}, gyro::get_solver("expm"), M);
  for (long i = 0; i < d.samples(); ++i) {
    const gyro::SweepSample s = gyro::design_sample(d, i);
    ASSERT_TRUE(s.failure.empty()) << s.failure;
    double W = -1, Wm = -1;
    for (const auto& [k, v] : s.outputs) {
      if (k == "max_W_arcmin") W = v;
      if (k == "W_m_inf_arcmin") Wm = v;
    }
    ASSERT_GT(Wm, 0) << i;  // kr > s^2/4 at both points: (7.37) applies
    EXPECT_LE(W, Wm * (1 + 1e-12)) << "sample " << i;
  }
  fs::remove_all(dir);
}

// LazyMt19937 is std::mt19937 word for word: seeds 0 (the all-but-zero state), 1, the default
// 5489, 2^32 - 1 and a draw's; 2000 words cross the points where the twist reads words it has
// already renewed (227: i + 397 wraps; 623: i + 1 wraps) and three whole blocks of 624.
TEST(RandomManoeuvre, LazyMtIsStdMt19937) {
  for (std::uint32_t seed : {0u, 1u, 5489u, 0xffffffffu, 645u}) {
    std::mt19937 ref(seed);
    gyro::LazyMt19937 lazy(seed);
    for (int i = 0; i < 2000; ++i) ASSERT_EQ(lazy(), ref()) << "seed " << seed << ", word " << i;
  }
  EXPECT_EQ(gyro::LazyMt19937().operator()(), std::mt19937()());  // the default seed
}

// at_sorted is at() at every time, to the bit: on a drawn manoeuvre's output grid, at its segment
// boundaries exactly (where at() takes the later segment), before its start (the first segment
// extended) and on times out of order (it searches again).
TEST(Manoeuvre, AtSortedIsAtEverywhere) {
  const gyro::RandomManoeuvreSpec r = *spec_of(kHead + kRandom).random_manoeuvre;
  const auto m = gyro::draw_manoeuvre(r, 11);
  std::vector<double> ts = {-50.0};
  for (int i = 0; i <= 400; ++i) ts.push_back(3.0 * i);
  for (std::size_t i = 1; i < m->segments().size(); ++i) ts.push_back(m->segment_start(i));
  std::sort(ts.begin(), ts.end());
  ts.push_back(100.0);  // out of order: back inside the first segments
  ts.push_back(m->segment_start(2));
  std::vector<gyro::InputSample> got(ts.size());
  m->at_sorted(ts.data(), ts.size(), got.data());
  for (std::size_t k = 0; k < ts.size(); ++k) {
    const gyro::InputSample want = m->at(ts[k]);
    EXPECT_EQ(got[k].v, want.v) << ts[k];
    EXPECT_EQ(got[k].psi, want.psi) << ts[k];
    EXPECT_EQ(got[k].omega, want.omega) << ts[k];
    EXPECT_EQ(got[k].v_dot, want.v_dot) << ts[k];
  }
}
