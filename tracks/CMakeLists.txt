# A voyage as it was recorded (gyrobench/tracks/track.hpp): the NMEA 0183, GPX and CSV readers
# and the rules they share.  pugixml parses GPX, GeographicLib turns its positions into
# velocities (both found in the top-level CMakeLists.txt).
add_library(gyro_tracks
  input_file.cpp
  source.cpp
  rules.cpp
  csv.cpp
  nmea.cpp
  nmea_sentence.cpp
  nmea_clock.cpp
  gpx.cpp
  positions.cpp
  track.cpp)
target_link_libraries(gyro_tracks PUBLIC gyro_ode fmt::fmt PRIVATE pugixml::pugixml ${GYRO_GEOGRAPHICLIB_LIBRARY})
target_include_directories(gyro_tracks SYSTEM PRIVATE ${GYRO_GEOGRAPHICLIB_INCLUDE_DIR})
set_target_properties(gyro_tracks PROPERTIES EXPORT_NAME tracks)
