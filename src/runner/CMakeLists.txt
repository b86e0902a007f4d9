# The benchmark runner: suites, worker processes, the results database, tables and comparisons.
add_library(kecra_runner STATIC demos.cpp results_db.cpp run.cpp suite.cpp table.cpp)
target_link_libraries(kecra_runner
  PUBLIC kecra_harness kecra_memory kecra_scenario kecra_agent kecra_llm kecra_core nlohmann_json::nlohmann_json
  PRIVATE kecra_render mujoco::mujoco SQLite::SQLite3 opencv_core kecra_options)
