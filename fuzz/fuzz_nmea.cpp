// libFuzzer target: the NMEA 0183 track reader (gyrobench/tracks), seeded with the shipped logs;
// the properties are track_properties.hpp's.
#include "track_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_track::check(data, size, "fuzz.nmea");
}
