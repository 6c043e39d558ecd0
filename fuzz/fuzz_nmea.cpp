// libFuzzer target: the NMEA 0183 track reader (gyrobench/tracks), seeded with the shipped logs;
// the properties are track_properties.hpp's.  The first byte picks the reader's options, so the
// clocks (--time-source), the VTG's epoch (--vtg-epoch) and the hold are fuzzed too: bit 0 a VTG
// between epochs is the next one's, bits 1-3 the clock's sentence (0: by the rule; 1-5: RMC,
// GGA, GNS, GLL, ZDA), bit 4 the hold off.
#include "track_properties.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  gyro::tracks::Options o;
  if (size > 0) {
    const unsigned b = data[0];
    o.vtg_opens_epoch = (b & 1) != 0;
    const unsigned source = (b >> 1) & 7;
    if (source >= 1 && source <= 5) o.time_source = static_cast<gyro::tracks::TimeSentence>(source - 1);
    if (b & 16) o.hold_course_below_speed = 0;
  }
  return fuzz_track::check(data, size, "fuzz.nmea", o);
}
