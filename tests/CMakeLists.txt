include(GoogleTest)

# The tests mirror the layers: tests/<layer>/ holds the suites of that layer (models, solvers,
# results, report, verify, cases, tracks, casefile, sweeps, cli).  Each suite is its own executable so
# that ctest runs them in parallel (-j2).  Labels select subsets: ctest -L exact | asymptotic |
# invariant | unit | cli | slow.
function(gyro_test layer name label)
  add_executable(${name} ${layer}/${name}.cpp)
  target_link_libraries(${name} PRIVATE gyro_sweeps GTest::gtest_main Threads::Threads)
  # A test may reach a layer's private header ("solvers/rodas_coefficients.hpp") from the source root.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR})
  if(NOT label STREQUAL "by-kind")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${label})
  endif()
endfunction()

gyro_test(models test_closed_forms exact)
gyro_test(models test_ballistic_limit exact)
gyro_test(models test_four_gyro_multibody exact)
gyro_test(models test_one_gyro exact)
gyro_test(models test_gyrocompass exact)
gyro_test(models test_track_manoeuvre unit)
gyro_test(verify test_cases_verify by-kind)
gtest_discover_tests(test_cases_verify DISCOVERY_TIMEOUT 60 TEST_FILTER "Exact/*" PROPERTIES LABELS exact)
gtest_discover_tests(test_cases_verify DISCOVERY_TIMEOUT 60 TEST_FILTER "Invariant/*" PROPERTIES LABELS invariant)
gtest_discover_tests(test_cases_verify DISCOVERY_TIMEOUT 60 TEST_FILTER "-Exact/*:Invariant/*" PROPERTIES LABELS unit)
gyro_test(verify test_forms_agree exact)
gyro_test(verify test_edge_cases unit)
gyro_test(solvers test_solver_interface unit)
gyro_test(solvers test_closed_form_step unit)
gyro_test(solvers test_expm_propagator unit)
gyro_test(solvers test_expm_solver unit)
gyro_test(solvers test_registry_threads unit)
gyro_test(verify test_registry unit)
gyro_test(cases test_case_registry unit)
gyro_test(casefile test_case_file unit)
gyro_test(casefile test_case_file_tracks unit)
gyro_test(tracks test_track_csv unit)
gyro_test(tracks test_nmea unit)
gyro_test(tracks test_nmea_clock unit)
gyro_test(tracks test_gpx unit)
gyro_test(tracks test_voyage_formats unit)
target_compile_definitions(test_voyage_formats PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(sweeps test_sweep unit)
gyro_test(sweeps test_sweep_resume unit)
gyro_test(sweeps test_random_manoeuvre unit)
target_compile_definitions(test_case_file PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(results test_results_schema unit)
gyro_test(results test_result_documents unit)
gyro_test(results test_owned_file unit)
gyro_test(results test_source unit)
target_link_libraries(test_results_schema PRIVATE gyro_cli)  # runs verify --json through the CLI
target_link_libraries(test_result_documents PRIVATE gyro_cli)  # and run --json
if(GYRO_BUILD_BENCHMARKS)  # and reads what gyro_benchmarks writes
  target_compile_definitions(test_result_documents PRIVATE GYRO_BENCH_BIN="$<TARGET_FILE:gyro_benchmarks>")
  add_dependencies(test_result_documents gyro_benchmarks)
endif()
gyro_test(cli test_errors unit)
target_link_libraries(test_errors PRIVATE gyro_cli)  # exit_code_of
gyro_test(cases test_claims asymptotic)
gyro_test(cases test_claim_rules asymptotic)
gyro_test(cases test_equations asymptotic)
gyro_test(cases test_geographiclib exact)
target_include_directories(test_geographiclib PRIVATE ${PROJECT_SOURCE_DIR}/cases/merkin)  # tracks.hpp
gyro_test(report test_report unit)
target_link_libraries(test_report PRIVATE gyro_report)  # anchor_of: the contents must link
gyro_test(report test_report_doc unit)
target_link_libraries(test_report_doc PRIVATE gyro_report)
gyro_test(sweeps test_study unit)
target_link_libraries(test_study PRIVATE gyro_report)
gyro_test(report test_report_library unit)
gyro_test(report test_scores_section unit)
target_link_libraries(test_scores_section PRIVATE gyro_report)
target_link_libraries(test_report_library PRIVATE gyro_report)
target_compile_definitions(test_report PRIVATE GYRO_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gyro_test(solvers test_rosenbrock_coefficients unit)
# uBLAS (odeint's rosenbrock4) does not compile as C++20 in Boost 1.74.
set_source_files_properties(solvers/test_rosenbrock_coefficients.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")

# The command line's contract, one ctest test per section (cli.usage, cli.report, ...), and the
# bad-input campaign's regression checks, one per item (cli_safety.1 ... cli_safety.21).
foreach(section usage run-json ballistic sweeps report-refusals report case-file study design track)
  add_test(NAME cli.${section} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.sh $<TARGET_FILE:gyrobench> ${section})
  set_tests_properties(cli.${section} PROPERTIES LABELS cli)
endforeach()
foreach(item RANGE 1 21)
  add_test(NAME cli_safety.${item} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_safety_test.sh $<TARGET_FILE:gyrobench> ${item})
  set_tests_properties(cli_safety.${item} PROPERTIES LABELS cli)
endforeach()
# The data-loss campaign's regression checks, one per defect (cli_data.1 ...).
foreach(item RANGE 1 16)
  add_test(NAME cli_data.${item} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_data_test.sh $<TARGET_FILE:gyrobench>
           ${PROJECT_SOURCE_DIR} ${item})
  set_tests_properties(cli_data.${item} PROPERTIES LABELS cli)
endforeach()
# Every shipped case file verifies with every solver (the recorded tracks: ~200 segments each,
# 10-20 s in a Release build).  The files' numbers, not the compiler, are under test: one
# build checks them (GCC, no sanitizer), which keeps CI's clang and sanitizer jobs short.
if(NOT GYRO_SANITIZE AND NOT GYRO_TSAN AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  add_test(NAME examples.cases COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/examples_cases_test.sh $<TARGET_FILE:gyrobench>
           ${PROJECT_SOURCE_DIR}/examples/cases)
  set_tests_properties(examples.cases PROPERTIES TIMEOUT 600 LABELS "slow;cli")
  # Long recorded tracks (a 4-hour log with every solver, about 15 s; a 10^6-sample track's
  # fixed-step ladder): the same build only, for the same reason.
  add_test(NAME long_tracks COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/long_tracks_test.sh $<TARGET_FILE:gyrobench>)
  set_tests_properties(long_tracks PROPERTIES TIMEOUT 600 LABELS "slow;cli")
endif()
# gpsd's regression logs (tracks/gpsd/logs: BSD-2-Clause, its README gives the source): each read
# as gpsd reads it, sample by sample against gpsd's TPVs, or refused for the reason
# tracks/gpsd/expected.txt gives.  With GYRO_GPSD_TEST_DAEMON set to a gpsd checkout's
# test/daemon, tracks.gpsd_suite compares every log of the suite the same way.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME tracks.gpsd COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpsd/compare_gpsd.py
           $<TARGET_FILE:gyrobench> ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpsd/logs
           --expect ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpsd/expected.txt)
  set_tests_properties(tracks.gpsd PROPERTIES LABELS "cli")
  # gpxpy's GPX test files (tracks/gpxpy: Apache-2.0, its README gives the source): the same
  # intervals and speeds as gpxpy reads them.
  add_test(NAME tracks.gpxpy COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpxpy/compare_gpxpy.py
           $<TARGET_FILE:gyrobench> ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpxpy)
  set_tests_properties(tracks.gpxpy PROPERTIES LABELS "cli")
  if(GYRO_GPSD_TEST_DAEMON)
    add_test(NAME tracks.gpsd_suite COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpsd/compare_gpsd.py
             $<TARGET_FILE:gyrobench> ${GYRO_GPSD_TEST_DAEMON} --expect ${CMAKE_CURRENT_SOURCE_DIR}/tracks/gpsd/expected.txt)
    set_tests_properties(tracks.gpsd_suite PROPERTIES LABELS "cli")
  endif()
  # The papers' machine-read text (GYRO_PAPERS: its folder, 000_*.txt Roitenberg's, 001_*.txt
  # Merkin's; ../shared/seeds beside the checkout where it is there): the inventories of numbered
  # equations and of cross-references hold each one of the text and nothing else.
  set(GYRO_PAPERS "" CACHE PATH "folder of the papers' machine-read text (000_*.txt Roitenberg, 001_*.txt Merkin)")
  set(papers ${GYRO_PAPERS})
  if(NOT papers AND EXISTS ${PROJECT_SOURCE_DIR}/../shared/seeds)
    set(papers ${PROJECT_SOURCE_DIR}/../shared/seeds)
  endif()
  file(GLOB roitenberg_text ${papers}/000_*.txt)
  file(GLOB merkin_text ${papers}/001_*.txt)
  if(papers AND roitenberg_text AND merkin_text)
    add_test(NAME papers.equations COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/scan-equations.py
             --check ${PROJECT_SOURCE_DIR}/cases/equations.tsv ${roitenberg_text} ${merkin_text})
    add_test(NAME papers.cross_references COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/scan-references.py
             --check ${PROJECT_SOURCE_DIR}/cases/cross_references.tsv ${roitenberg_text} ${merkin_text})
    set_tests_properties(papers.equations papers.cross_references PROPERTIES LABELS "unit")
  else()
    message(STATUS "gyrobench: the papers' text is not here (GYRO_PAPERS): papers.equations and "
                   "papers.cross_references are not built")
  endif()
else()
  message(STATUS "gyrobench: no python3: tracks.gpsd and tracks.gpxpy (gpsd's logs, gpxpy's files) are not built")
endif()
# The layers (a check of the sources' includes) and the installed package (an install and a
# program built against it) do not depend on the compiler's instrumentation: the plain build checks
# them, the sanitizer builds skip them (48 s of CI's ASan job).
if(NOT GYRO_SANITIZE AND NOT GYRO_TSAN)
  add_test(NAME layers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/layers_test.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${PROJECT_SOURCE_DIR})
  add_test(NAME install.headers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_headers_test.sh ${PROJECT_SOURCE_DIR})
  # The committed report in Debian's headless Chromium (tests/report/browser_test.py); its
  # screenshots stay in build/browser/.  Skipped (77) where no Chromium is installed.
  if(Python3_Interpreter_FOUND)
    add_test(NAME report.browser COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/report/browser_test.py
      ${PROJECT_SOURCE_DIR}/reports ${PROJECT_BINARY_DIR}/browser)
    set_tests_properties(report.browser PROPERTIES LABELS browser SKIP_RETURN_CODE 77)
  endif()
  # The documents' code blocks run (tests/docs_test.py): README.md, docs/python.md, docs/extending.md.
  if(Python3_Interpreter_FOUND AND GYRO_PYTHON)
    add_test(NAME docs COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py ${PROJECT_SOURCE_DIR}
      ${PROJECT_BINARY_DIR})
    add_test(NAME docs.slow COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/docs_test.py ${PROJECT_SOURCE_DIR}
      ${PROJECT_BINARY_DIR} --slow)
    set_tests_properties(docs PROPERTIES LABELS docs)
    set_tests_properties(docs.slow PROPERTIES LABELS "docs;slow" TIMEOUT 900)
  endif()
  add_test(NAME cli.man_completion COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/man_completion_test.sh
    $<TARGET_FILE:gyrobench> ${PROJECT_BINARY_DIR}/gyrobench.1 ${PROJECT_SOURCE_DIR})
  set_tests_properties(cli.man_completion PROPERTIES LABELS unit)
  set_tests_properties(layers package install.headers PROPERTIES LABELS unit)
  add_test(NAME own_solver COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/own_solver_test.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR} ${CMAKE_CXX_COMPILER} ${CMAKE_BUILD_TYPE})
  set_tests_properties(own_solver PROPERTIES TIMEOUT 600 LABELS "slow;install")
  add_test(NAME package.deb COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_deb_test.sh ${PROJECT_BINARY_DIR}
    ${PROJECT_SOURCE_DIR})
  set_tests_properties(package.deb PROPERTIES TIMEOUT 600 SKIP_RETURN_CODE 77 LABELS "slow;install"
    RESOURCE_LOCK system_packages)
endif()
# The sweeps' byte identity over ranks and threads, under mpirun (skipped, exit 77, without MPI).
add_test(NAME mpi.sweeps COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli/mpi_sweep_test.sh $<TARGET_FILE:gyrobench>
         "$<IF:$<BOOL:${MPI_CXX_FOUND}>,${GYRO_MPIEXEC},none>")
set_tests_properties(mpi.sweeps PROPERTIES LABELS "mpi;cli" SKIP_RETURN_CODE 77 TIMEOUT 600)
