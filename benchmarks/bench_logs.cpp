// The voyage-log readers' rates (gyrobench/tracks), each from a file written once per run:
//
//   logs/nmea     a chartplotter's NMEA 0183 log of 10^6 sentences — every second an RMC, a GGA
//                 and a VTG, and a GSV (skipped) — 250 000 s at 1 Hz, 64 MB, read from the file
//                 (the page cache: after the first iteration the disk is not timed) to samples:
//                 counters sentences_per_s and samples.  The reader streams: its memory is one
//                 1 MiB block and one pending sample, whatever the file's length.
//   logs/gpx      a GPX of 10^5 points at 1 Hz, parsed by pugixml, each interval a WGS84 geodesic
//                 (GeographicLib's inverse and its midpoint): counter points_per_s.
//
// Goals (issue: voyage logs): NMEA >= 5e6 sentences a second; GPX 10^5 points in <= 0.5 s.
#include "gyrobench/tracks/track.hpp"

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

namespace {

namespace fs = std::filesystem;
using namespace gyro;

std::string with_checksum(const std::string& body) {
  unsigned x = 0;
  for (char c : body) x ^= static_cast<unsigned char>(c);
  return fmt::format("${}*{:02X}\n", body, x);
}

// A scratch file of this process, removed when the program ends.
struct Scratch {
  fs::path path;
  explicit Scratch(const std::string& name)
      : path(fs::temp_directory_path() / fmt::format("gyrobench-{}-{}", ::getpid(), name)) {}
  ~Scratch() {
    std::error_code ec;
    fs::remove(path, ec);
  }
};

std::string hms(long s) { return fmt::format("{:02d}{:02d}{:02d}", s / 3600 % 24, s / 60 % 60, s % 60); }

const fs::path& nmea_file() {
  static const Scratch f("1e6.nmea");
  static const bool written = [] {
    std::FILE* out = std::fopen(f.path.c_str(), "w");
    std::string block;
    for (long s = 0; s < 250'000; ++s) {
      const double v = 12 + 2 * std::sin(2 * std::numbers::pi * static_cast<double>(s) / 1800);
      const double c = std::fmod(45 + 20 * std::sin(2 * std::numbers::pi * static_cast<double>(s) / 600) + 360, 360);
      const long day = s / 86400;
      const std::string date = fmt::format("{:02d}1226", 18 + day), t = hms(s) + ".00";
      block += with_checksum(fmt::format("GNRMC,{},A,6000.{:05d},N,00500.{:05d},E,{:.3f},{:.2f},{},,,A", t, s % 100000,
                                         (s * 7) % 100000, v, c, date));
      block += with_checksum(fmt::format("GPGGA,{},6000.{:05d},N,00500.{:05d},E,1,09,0.9,3.0,M,39.0,M,,", t, s % 100000,
                                         (s * 7) % 100000));
      block += with_checksum(fmt::format("IIVTG,{:.2f},T,,M,{:.3f},N,{:.3f},K,A", c, v, v * 1.852));
      block += with_checksum("GPGSV,3,1,09,05,45,120,40,12,30,300,38,15,60,045,42,24,10,200,30");
      if (block.size() > (1 << 20)) std::fputs(block.c_str(), out), block.clear();
    }
    std::fputs(block.c_str(), out);
    std::fclose(out);
    return true;
  }();
  (void)written;
  return f.path;
}

const fs::path& gpx_file() {
  static const Scratch f("1e5.gpx");
  static const bool written = [] {
    std::FILE* out = std::fopen(f.path.c_str(), "w");
    std::fputs(
        "<?xml version=\"1.0\"?>\n<gpx version=\"1.1\" xmlns=\"http://www.topografix.com/GPX/1/1\"><trk><trkseg>\n",
        out);
    double lat = 60, lon = 5;
    for (long s = 0; s < 100'000; ++s) {
      const double c =
          (45 + 20 * std::sin(2 * std::numbers::pi * static_cast<double>(s) / 600)) * std::numbers::pi / 180;
      lat += 6 * std::cos(c) / 111'320.0;
      lon += 6 * std::sin(c) / (111'320.0 * std::cos(lat * std::numbers::pi / 180));
      std::fputs(fmt::format("<trkpt lat=\"{:.9f}\" lon=\"{:.9f}\"><time>2026-12-{:02d}T{}:{}:{}Z</time></trkpt>\n",
                             lat, lon, 18 + s / 86400, hms(s).substr(0, 2), hms(s).substr(2, 2), hms(s).substr(4, 2))
                     .c_str(),
                 out);
    }
    std::fputs("</trkseg></trk></gpx>\n", out);
    std::fclose(out);
    return true;
  }();
  (void)written;
  return f.path;
}

void BM_nmea(benchmark::State& state) {
  const fs::path& file = nmea_file();
  std::size_t samples = 0;
  for (auto _ : state) {
    samples = 0;
    const tracks::Summary s = tracks::read_track(file, tracks::Options{}, [&](const tracks::Sample&) { ++samples; });
    benchmark::DoNotOptimize(s.samples);
  }
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["sentences_per_s"] = benchmark::Counter(1e6, benchmark::Counter::kIsIterationInvariantRate);
}

void BM_gpx(benchmark::State& state) {
  const fs::path& file = gpx_file();
  for (auto _ : state) {
    const tracks::Summary s = tracks::read_track(file, tracks::Options{}, {});
    benchmark::DoNotOptimize(s.samples);
  }
  state.counters["points_per_s"] = benchmark::Counter(1e5, benchmark::Counter::kIsIterationInvariantRate);
}

}  // namespace

BENCHMARK(BM_nmea)->Name("logs/nmea")->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3);
BENCHMARK(BM_gpx)->Name("logs/gpx")->Unit(benchmark::kMillisecond)->Iterations(3)->Repetitions(3);
