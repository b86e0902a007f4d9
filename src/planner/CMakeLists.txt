# The reference planner: depends on the core and the LLM interface only (no agent, scenario or
# simulator), so it cannot see a scenario's goal.
add_library(kecra_planner STATIC
  language.cpp
  lexicon.cpp
  prompt.cpp
  reference_planner.cpp)
target_link_libraries(kecra_planner
  PUBLIC kecra_core kecra_llm
  PRIVATE kecra_options yaml-cpp nlohmann_json::nlohmann_json)
