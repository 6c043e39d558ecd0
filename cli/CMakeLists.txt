# The command line's parsers and validators of numbers, counts and names (args.hpp: CLI11
# validators, no command), a target of their own for the fuzz target that exercises them.
add_library(gyro_cli_args args.cpp)
target_link_libraries(gyro_cli_args PUBLIC gyro_ode CLI11::CLI11)
set_target_properties(gyro_cli_args PROPERTIES EXPORT_NAME cli_args)
# The command line as a library (every command but main), so that tests, the battery and a
# program with its own solvers link its parsers and commands; and the gyrobench program.
add_library(gyro_cli
  run.cpp
  cmd_list.cpp
  cmd_run.cpp
  cmd_verify.cpp
  cmd_report.cpp
  cmd_ballistic.cpp
  cmd_sweep.cpp
  sweep_run.cpp
  sweep_comm.cpp
  cmd_study.cpp
  cmd_track.cpp
  environment.cpp
  output.cpp)
target_link_libraries(gyro_cli PUBLIC gyro_sweeps gyro_report Threads::Threads
                      PRIVATE gyro_cli_args CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
set_target_properties(gyro_cli PROPERTIES EXPORT_NAME cli)
if(MPI_CXX_FOUND)
  message(STATUS "gyrobench: MPI ${MPI_CXX_VERSION} found, sweeps run over ranks under mpirun")
  target_compile_definitions(gyro_cli PRIVATE GYRO_HAVE_MPI=1)
  target_link_libraries(gyro_cli PRIVATE MPI::MPI_CXX)
else()
  message(STATUS "gyrobench: MPI not used (GYRO_WITH_MPI=${GYRO_WITH_MPI}); install libopenmpi-dev for sweeps over ranks")
endif()
add_executable(gyrobench main.cpp)
target_link_libraries(gyrobench PRIVATE gyro_cli)
# At the top of the build folder, where the README, the scripts and the docs run it (build/gyrobench).
set_target_properties(gyrobench PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
# The man page, from the program's --help of every command (scripts/make-man.sh), made with the
# program; not in the sanitizer builds, whose program would run at build time without the tests'
# suppressions.
if(NOT GYRO_SANITIZE AND NOT GYRO_TSAN)
  add_custom_command(OUTPUT ${PROJECT_BINARY_DIR}/gyrobench.1
    COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/make-man.sh $<TARGET_FILE:gyrobench> ${PROJECT_BINARY_DIR}/gyrobench.1
    DEPENDS gyrobench ${PROJECT_SOURCE_DIR}/scripts/make-man.sh
    COMMENT "gyrobench: the man page from --help")
  add_custom_target(gyro_man ALL DEPENDS ${PROJECT_BINARY_DIR}/gyrobench.1)
  install(FILES ${PROJECT_BINARY_DIR}/gyrobench.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endif()
install(FILES ${PROJECT_SOURCE_DIR}/scripts/gyrobench-completion.bash DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
        RENAME gyrobench)
# What the results' environment says about this build: the configuration (configure_file) and
# the commit (cmake/commit_info.cmake, run at every build; it rewrites its header only when the
# commit or the tree's state changes).
set(GYRO_BUILD_CXX_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${GYRO_BUILD_TYPE_UPPER}}")
set(GYRO_BUILD_SUNDIALS "${SUNDIALS_VERSION}")
set(GYRO_BUILD_MPI "")
if(MPI_CXX_FOUND)
  set(GYRO_BUILD_MPI "${MPI_CXX_VERSION}")
endif()
set(GYRO_BUILD_PYTHON "")
if(GYRO_PYTHON)
  set(GYRO_BUILD_PYTHON "${Python3_VERSION}")
endif()
configure_file(${PROJECT_SOURCE_DIR}/cmake/build_config.hpp.in ${PROJECT_BINARY_DIR}/generated/gyrobench_build_config.hpp @ONLY)
add_custom_target(gyro_commit_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DIN=${PROJECT_SOURCE_DIR}/cmake/commit_info.hpp.in
          -DOUT=${PROJECT_BINARY_DIR}/generated/gyrobench_commit.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/commit_info.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/gyrobench_commit.hpp
  COMMENT "gyrobench: recording the source commit")
add_dependencies(gyro_cli gyro_commit_info)
target_include_directories(gyro_cli PRIVATE ${PROJECT_BINARY_DIR}/generated)
