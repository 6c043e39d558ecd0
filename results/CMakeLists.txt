# The results schema (records and their JSON): what verification stores and the report reads.
add_library(gyro_results source.cpp json.cpp json_documents.cpp json_scores.cpp names.cpp google_benchmark.cpp owned_file.cpp)
# Public: results/json.hpp declares its functions on nlohmann::ordered_json (json_fwd.hpp).
target_link_libraries(gyro_results PUBLIC gyro_ode nlohmann_json::nlohmann_json PRIVATE fmt::fmt)
set_target_properties(gyro_results PROPERTIES EXPORT_NAME results)
# Every document's header names the version that wrote it (results/record_fields.hpp).
target_compile_definitions(gyro_results PRIVATE GYRO_VERSION="${PROJECT_VERSION}")
