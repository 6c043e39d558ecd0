include(GoogleTest)

# Each suite is its own executable so that ctest runs them in parallel (-j2).
function(gyro_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE gyro_verification GTest::gtest_main Threads::Threads)
  # A test may reach a layer's private header ("solvers/rodas_coefficients.hpp") from the source root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

gyro_test(test_closed_forms)
gyro_test(test_ballistic_limit)
gyro_test(test_cases_verify)
gyro_test(test_forms_agree)
gyro_test(test_edge_cases)
gyro_test(test_solver_interface)
gyro_test(test_registry)
gyro_test(test_case_registry)
gyro_test(test_json_writer)
gyro_test(test_results_schema)
target_link_libraries(test_results_schema PRIVATE gyro_cli)  # runs verify --json through the CLI
gyro_test(test_claims)
gyro_test(test_report)
target_compile_definitions(test_report PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(test_rosenbrock_coefficients)
# uBLAS (odeint's rosenbrock4) does not compile as C++20 in Boost 1.74.
set_source_files_properties(test_rosenbrock_coefficients.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

add_test(NAME cli_usage COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:gyrobench>)
add_test(NAME cli_safety COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_safety_test.sh $<TARGET_FILE:gyrobench>)
add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
add_test(NAME own_solver COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/own_solver_test.sh ${PROJECT_BINARY_DIR}
  ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_BUILD_TYPE})
set_tests_properties(own_solver PROPERTIES TIMEOUT 600)
