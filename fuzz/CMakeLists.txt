# libFuzzer targets (clang only: -DGYRO_FUZZ=ON with CXX=clang++).  Each links the few sources
# it exercises, built with the fuzzer's coverage and AddressSanitizer + UBSan; run by
# scripts/run-fuzz.sh.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "GYRO_FUZZ needs clang (CXX=clang++): libFuzzer is part of clang")
endif()
set(GYRO_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
function(gyro_fuzz name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(${name} PRIVATE Eigen3::Eigen Boost::headers)
  target_compile_options(${name} PRIVATE ${GYRO_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${GYRO_FUZZ_FLAGS})
endfunction()
set(src ${PROJECT_SOURCE_DIR})
gyro_fuzz(fuzz_args ${src}/cli/args.cpp)
gyro_fuzz(fuzz_bench ${src}/results/google_benchmark.cpp ${src}/results/json.cpp ${src}/results/json_documents.cpp
  ${src}/results/names.cpp)
target_link_libraries(fuzz_bench PRIVATE nlohmann_json::nlohmann_json)
# The case-file reader: its TOML and CSV parsing, the track's manoeuvre and the gyroframe's
# keys, no solver; and the track reader alone, seeded with the shipped tracks.
set(case_file_src ${src}/casefile/spec.cpp ${src}/casefile/input.cpp ${src}/casefile/track.cpp
    ${src}/casefile/random.cpp ${src}/casefile/gyroframe_spec.cpp
    ${src}/models/manoeuvre.cpp ${src}/models/roitenberg_closed_forms.cpp ${src}/models/ellipsoid.cpp)
gyro_fuzz(fuzz_case_file ${case_file_src})
target_link_libraries(fuzz_case_file PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
gyro_fuzz(fuzz_track ${case_file_src})
target_link_libraries(fuzz_track PRIVATE tomlplusplus::tomlplusplus fmt::fmt)
