# The papers' models and closed forms (gyrobench/models/): Roitenberg's (2.11), (2.12), (7.7)
# and their solutions; Merkin's ellipsoid, geographic model and gyroframe.  No solver.
add_library(gyro_models
  manoeuvre.cpp
  vertical_model.cpp
  roitenberg_closed_forms.cpp
  roitenberg_asymptotics.cpp
  full_model.cpp
  four_gyro_multibody.cpp
  one_gyro_pendulum.cpp
  gyrocompass.cpp
  ballistic.cpp
  worst_case_manoeuvre.cpp
  roitenberg_table1.cpp
  geographic_model.cpp
  ellipsoid.cpp
  gyroframe.cpp)
target_link_libraries(gyro_models PUBLIC gyro_ode PRIVATE Boost::headers)  # Boost.Math: brent_min
set_target_properties(gyro_models PROPERTIES EXPORT_NAME models)
