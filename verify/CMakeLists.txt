# The verification core (gyrobench/verify/): a case as a value (Case, CaseRun, the problem
# cases), the rules that judge a solver on a case (accuracy, tolerance, order, dense output) and
# a case's claims, the error metrics and the reference solvers.  It names no case: the cases
# come from the layers above (cases/, casefile/).
add_library(gyro_verify
  case.cpp
  metrics.cpp
  verify.cpp
  verify_order.cpp
  order_grid.cpp
  verify_tolerance.cpp
  verify_run.cpp
  run_case.cpp
  listing.cpp
  reference_solvers.cpp)
# fmt: problem_case.hpp formats its messages.
target_link_libraries(gyro_verify PUBLIC gyro_results gyro_models gyro_solvers fmt::fmt)
set_target_properties(gyro_verify PROPERTIES EXPORT_NAME verify)
