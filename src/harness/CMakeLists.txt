# The trial harness (the place OMPL's Benchmark has): sets a scenario up at the cell, runs the
# agent with the scripted operator and judges the goal from outside the agent.
add_library(kecra_harness STATIC cell.cpp chat_backend.cpp demonstrations.cpp step_monitor.cpp trial.cpp trial_result.cpp)
target_link_libraries(kecra_harness
  PUBLIC kecra_agent kecra_operators kecra_scenario kecra_motion kecra_llm kecra_graph nlohmann_json::nlohmann_json
  PRIVATE kecra_planner kecra_perception kecra_options)
