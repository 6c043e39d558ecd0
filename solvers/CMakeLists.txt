# The integrators behind one interface (gyrobench/solvers/solvers.hpp): Boost.Odeint's
# steppers, the exact matrix-exponential propagator and, where found, SUNDIALS CVODE.
add_library(gyro_solvers
  solvers.cpp
  builtin_solvers.cpp
  solve_fixed_step.cpp
  solve_runge_kutta.cpp
  solve_bulirsch_stoer.cpp
  solve_rosenbrock.cpp
  solve_expm.cpp
  closed_form_step.cpp
  expm_limit.cpp)
target_link_libraries(gyro_solvers PUBLIC gyro_ode Boost::headers)
set_target_properties(gyro_solvers PROPERTIES EXPORT_NAME solvers)
# Boost 1.74 uBLAS (used by odeint rosenbrock4) calls std::allocator::construct, removed in C++20.
set_source_files_properties(solve_rosenbrock.cpp PROPERTIES COMPILE_OPTIONS "-std=c++17")
# odeint steppers copy their (not yet sized) scratch arrays when a controller is built from a
# temporary stepper; GCC 12 flags that copy although the arrays are written before use.
target_compile_options(gyro_solvers PRIVATE -Wno-uninitialized
  $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
if(SUNDIALS_FOUND)
  message(STATUS "gyrobench: SUNDIALS ${SUNDIALS_VERSION} found, building cvode_adams and cvode_bdf")
  target_sources(gyro_solvers PRIVATE solve_cvode.cpp)
  target_compile_definitions(gyro_solvers PUBLIC GYRO_HAVE_CVODE=1)
  target_link_libraries(gyro_solvers PUBLIC SUNDIALS::cvode SUNDIALS::nvecserial
    SUNDIALS::sunmatrixdense SUNDIALS::sunlinsoldense SUNDIALS::sunnonlinsolfixedpoint)
else()
  message(STATUS "gyrobench: SUNDIALS CVODE not used (GYRO_WITH_CVODE=${GYRO_WITH_CVODE}); install libsundials-dev for cvode_adams and cvode_bdf")
endif()
# The closed-form step's complex products without C99 Annex G's recovery of infinities from NaN
# results (a test and a library call per product; the step 2x faster under GCC): its values are
# finite, the step's norm below 1e12 (solve_expm.cpp refuses longer steps), and for finite
# values the products are the same bits.  Clang 14 has no such flag; its build (CI's sanitizer
# build) keeps Annex G.
set_source_files_properties(closed_form_step.cpp PROPERTIES COMPILE_OPTIONS "$<$<CXX_COMPILER_ID:GNU>:-fcx-limited-range>")
