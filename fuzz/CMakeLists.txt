# libFuzzer targets (clang only: -DGYRO_FUZZ=ON with CXX=clang++), run by scripts/run-fuzz.sh.
# Each links the library target it exercises; in the fuzz build every library is compiled with the
# fuzzer's coverage and AddressSanitizer + UBSan (the root CMakeLists.txt), the targets link the
# fuzzer's driver.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GYRO_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
endif()
set(GYRO_FUZZ_LINK -fsanitize=fuzzer,address,undefined)
function(gyro_fuzz name library)
  add_executable(${name} ${name}.cpp)
  # A layer's private header (cli/args.hpp) from the source root, as the tests reach it.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${library})
  target_link_options(${name} PRIVATE ${GYRO_FUZZ_LINK})
endfunction()
gyro_fuzz(fuzz_args gyro_cli_args)            # the argument parsers and validators
gyro_fuzz(fuzz_bench gyro_results)            # Google Benchmark's JSON and the schema's round trip
gyro_fuzz(fuzz_case_file gyro_casefile_reader)  # the case-file reader: TOML, the track, the gyroframe's keys
gyro_fuzz(fuzz_track gyro_casefile_reader)      # the CSV track reader (and track_manoeuvre)
gyro_fuzz(fuzz_nmea gyro_casefile_reader)       # the NMEA 0183 track reader
gyro_fuzz(fuzz_gpx gyro_casefile_reader)        # the GPX track reader
