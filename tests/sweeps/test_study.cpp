// gyrobench study (include/gyrobench/sweeps/study.hpp, report's build_study_report): the
// smallest enclosing circle behind v_m, Bulgakov's bound against the simulated ballistic
// deviation, and the study's document and report.
#include "gyrobench/sweeps/study.hpp"

#include "gyrobench/report/report.hpp"
#include "gyrobench/results/json.hpp"

#include <gtest/gtest.h>

#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>

namespace fs = std::filesystem;

namespace {

double value(const gyro::StudyDocument& d, const std::string& name) {
  for (const auto& [k, v] : d.summary)
    if (k == name) return v;
  ADD_FAILURE() << "no summary value " << name;
  return NAN;
}

// The smallest circle by brute force: every circle on two or three of the points, the smallest
// that holds them all (O(n^4): small n only).
double brute_radius(const std::vector<std::array<double, 2>>& p) {
  auto holds = [&](double cx, double cy, double r) {
    for (const auto& q : p)
      if (std::hypot(q[0] - cx, q[1] - cy) > r * (1 + 1e-9) + 1e-12) return false;
    return true;
  };
  double best = INFINITY;
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::size_t j = i + 1; j < p.size(); ++j) {
      const double cx = 0.5 * (p[i][0] + p[j][0]), cy = 0.5 * (p[i][1] + p[j][1]);
      const double r = 0.5 * std::hypot(p[i][0] - p[j][0], p[i][1] - p[j][1]);
      if (r < best && holds(cx, cy, r)) best = r;
      for (std::size_t k = j + 1; k < p.size(); ++k) {
        const double bx = p[j][0] - p[i][0], by = p[j][1] - p[i][1], qx = p[k][0] - p[i][0], qy = p[k][1] - p[i][1];
        const double d = 2 * (bx * qy - by * qx);
        if (std::abs(d) < 1e-14) continue;
        const double ux = (qy * (bx * bx + by * by) - by * (qx * qx + qy * qy)) / d;
        const double uy = (bx * (qx * qx + qy * qy) - qx * (bx * bx + by * by)) / d;
        const double rr = std::hypot(ux, uy);
        if (rr < best && holds(p[i][0] + ux, p[i][1] + uy, rr)) best = rr;
      }
    }
  return best;
}

}  // namespace

// Random point sets against brute force (relative 1e-12: both are a few operations on the same
// points), plus named edge cases.
TEST(Study, EnclosingCircleIsTheSmallest) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-10, 10);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<std::array<double, 2>> p(2 + trial % 12);
    for (auto& q : p) q = {u(rng), u(rng)};
    EXPECT_NEAR(gyro::enclosing_circle_radius(p), brute_radius(p), 1e-12 * brute_radius(p)) << "trial " << trial;
  }
  // One point: radius 0 (a ship at constant velocity: no bound to speak of, W stays 0).
  EXPECT_EQ(gyro::enclosing_circle_radius({{3, 4}}), 0);
  // Collinear points (a straight run with speed changes only): half the extreme distance.
  EXPECT_NEAR(gyro::enclosing_circle_radius({{0, 0}, {1, 1}, {3, 3}, {2, 2}}), std::sqrt(18.0) / 2, 1e-15);
  // An equilateral triangle: the circumcircle, side/sqrt(3) — larger than half the largest
  // change, which is why v_m is not simply Δv_max/2.
  EXPECT_NEAR(gyro::enclosing_circle_radius({{0, 0}, {1, 0}, {0.5, std::sqrt(3.0) / 2}}), 1 / std::sqrt(3.0), 1e-15);
  // A full circle of velocities (a turning circle at constant speed): its radius, the speed.
  std::vector<std::array<double, 2>> ring;
  for (int i = 0; i < 360; ++i) ring.push_back({8 * std::cos(i * M_PI / 180), 8 * std::sin(i * M_PI / 180)});
  EXPECT_NEAR(gyro::enclosing_circle_radius(ring), 8, 1e-12);
}

// A study of a short manoeuvre with two solvers: from a settled start W starts at 0 (to
// rounding: 1e-12 of W_m), stays inside Bulgakov's bound (7.37) — the theorem the bound is, on a
// history that is not the worst case — every solver reaches 1e-6, and the document survives the
// schema and becomes a report with its figures.
TEST(Study, ShortManoeuvreStaysInsideTheBound) {
  const auto spec = gyro::parse_case_spec(
      "id = \"s-turn\"\n[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[earth]\nlatitude_deg = 45\n[manoeuvre]\n"
      "speed = 6\n[[manoeuvre.segment]]\nduration_s = 60\nturn_rate_deg_s = 1.5\n[[manoeuvre.segment]]\n"
      "duration_s = 60\nturn_rate_deg_s = -1.5\naccel = 0.05\n[[manoeuvre.segment]]\nspeed_jump = -2\n"
      "[initial]\nsettled = true\n[output]\nt_end_s = 600\nintervals = 120\n",
      "s.toml", fs::temp_directory_path());
  gyro::StudyOptions opt;
  opt.solvers = {&gyro::get_solver("dopri5"), &gyro::get_solver("rk4"), &gyro::get_solver("expm")};
  opt.repetitions = 1;
  opt.min_batch_seconds = 1e-4;
  const gyro::StudyDocument d = gyro::run_study(spec, opt);
  const double wm = value(d, "W_m_inf_arcmin"), w = value(d, "max_W_arcmin");
  EXPECT_LE(value(d, "start_W_Theta_arcmin"), 1e-12 * wm);
  EXPECT_GT(w, 0.01 * wm);  // the manoeuvre does move the vertical
  EXPECT_LE(w, wm);
  // v_m: speed 6 → 9 → 7 over a 90° and back turn: at least half the largest change.
  EXPECT_GE(value(d, "v_m_m_s"), 0.5 * value(d, "largest_velocity_change_m_s") * (1 - 1e-12));
  for (const char* s : {"dopri5", "rk4", "expm"}) {
    bool reached = false;
    for (const auto& r : d.rows) reached = reached || (r.solver == s && r.rel_error <= 1e-6);
    EXPECT_TRUE(reached) << s;
  }
  const gyro::StudyDocument back = gyro::parse_study_document(gyro::study_document_json(d), "study.json");
  EXPECT_EQ(back.rows.size(), d.rows.size());
  EXPECT_EQ(back.summary, d.summary);
  EXPECT_EQ(back.c.figures.size(), 1u);
  const gyro::report::Report rep = gyro::report::build_study_report(d);
  ASSERT_EQ(rep.figures.size(), 2u);
  EXPECT_EQ(rep.figures[0].stem, "s-turn-deviations");
  EXPECT_NE(rep.doc.markdown().find("Target 1e-10"), std::string::npos);
  bool has_json = false;
  for (const auto& [name, text] : rep.files) has_json = has_json || name == "study.json";
  EXPECT_TRUE(has_json);
}

// An over-damped instrument (kr < s²/4) is outside (7.20)–(7.38): the study says so instead
// of a bound.
TEST(Study, OverDampedHasNoBound) {
  const auto spec = gyro::parse_case_spec(
      "[instrument]\ns = 0.1\nk = 0.02\nr = 0.02\n[manoeuvre]\nspeed = 6\n[[manoeuvre.segment]]\n"
      "duration_s = 60\nturn_rate_deg_s = 1.5\n[[manoeuvre.segment]]\n[output]\nt_end_s = 300\nintervals = 30\n",
      "o.toml", fs::temp_directory_path());
  gyro::StudyOptions opt;
  opt.solvers = {&gyro::get_solver("expm")};
  opt.repetitions = 1;
  opt.min_batch_seconds = 1e-4;
  const gyro::StudyDocument d = gyro::run_study(spec, opt);
  for (const auto& [k, v] : d.summary) EXPECT_NE(k, "W_m_inf_arcmin");
  bool said = false;
  for (const auto& n : d.notes) said = said || n.find("over-damped") != std::string::npos;
  EXPECT_TRUE(said);
}

// A study of a recorded track shows what was read: the summary as the table "track" (the same
// facts gyrobench track prints) and the speed, the course and, for a log with positions, the path
// as figures; a manoeuvre of segments has none of them.
TEST(Study, ARecordedTrackIsShownAsRead) {
  const fs::path dir = fs::temp_directory_path() / ("gyro-study-track-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  {
    std::ofstream t(dir / "log.nmea");
    for (int s = 0; s <= 60; ++s) {
      const std::string body =
          fmt::format("GPRMC,1200{:02d},A,6000.{:03d},N,00500.000,E,10.0,0.0,181226,,,A", s, 3 * s);
      unsigned x = 0;
      for (char c : body) x ^= static_cast<unsigned char>(c);
      t << fmt::format("${}*{:02X}\n", body, x);
    }
  }
  const auto spec = gyro::parse_case_spec(
      "id = \"log\"\n[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[manoeuvre]\ntrack = \"log.nmea\"\n[output]\n"
      "t_end_s = 60\nintervals = 12\n",
      "log.toml", dir);
  gyro::StudyOptions opt;
  opt.solvers = {&gyro::get_solver("expm")};
  opt.repetitions = 1;
  opt.min_batch_seconds = 1e-4;
  const gyro::StudyDocument d = gyro::run_study(spec, opt);
  const gyro::Table* track = nullptr;
  for (const auto& t : d.c.tables)
    if (t.name == "track") track = &t;
  ASSERT_NE(track, nullptr);
  std::map<std::string, std::string> rows;
  for (const auto& r : track->rows) rows[r[0]] = r[1];
  EXPECT_EQ(rows["samples"].rfind("61 over 60.0 s", 0), 0u) << rows["samples"];
  EXPECT_EQ(rows["t = 0"], "2026-12-18T12:00:00Z");
  std::vector<std::string> names;
  for (const auto& f : d.c.figures) names.push_back(f.name);
  for (const char* want : {"deviations", "track-speed", "track-course", "track-path"})
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  const auto plain = gyro::run_study(
      gyro::parse_case_spec("id = \"p\"\n[instrument]\ns = 0.01\nk = 0.02\nr = 0.02\n[manoeuvre]\nspeed = 5\n[output]\n"
                            "t_end_s = 60\nintervals = 12\n",
                            "p.toml", dir),
      opt);
  EXPECT_TRUE(plain.c.tables.empty());
  fs::remove_all(dir);
}
