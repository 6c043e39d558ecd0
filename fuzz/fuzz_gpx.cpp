// libFuzzer target: the GPX track reader (gyrobench/tracks: pugixml and GeographicLib's geodesics),
// seeded with the shipped GPX; the properties are track_properties.hpp's.
#include "track_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_track::check(data, size, "fuzz.gpx");
}
