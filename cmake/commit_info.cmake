# Run at every build (cmake -P, from the gyro_commit_info target): writes OUT with the source
# tree's commit, and whether the code differs from it.  configure_file rewrites OUT only when
# its text changes, so a build at the same commit recompiles nothing.
#   -DSOURCE_DIR=... -DOUT=... -DIN=cmake/commit_info.hpp.in
find_program(GIT git)
set(GYRO_COMMIT "unknown (not a git checkout)")
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --short HEAD
                  OUTPUT_VARIABLE commit RESULT_VARIABLE rc OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  if(rc EQUAL 0 AND commit)
    set(GYRO_COMMIT "${commit}")
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} status --porcelain -- include models solvers results report
                            verify cases tracks casefile sweeps cli python benchmarks battery cmake CMakeLists.txt
                    OUTPUT_VARIABLE dirty ERROR_QUIET)
    if(dirty)
      set(GYRO_COMMIT "${GYRO_COMMIT} + uncommitted changes")
    endif()
  endif()
endif()
configure_file(${IN} ${OUT} @ONLY)
