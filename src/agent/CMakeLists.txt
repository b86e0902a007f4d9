# The agent (the system under test). It must not link the scenario library: the goal and the
# operator's preferences are the benchmark's, never the agent's (cmake/Layers.cmake checks).
add_library(kecra_agent STATIC agent.cpp episode.cpp prompts.cpp state.cpp)
target_link_libraries(kecra_agent
  PUBLIC kecra_dialogue kecra_graph kecra_llm kecra_perception kecra_render kecra_motion kecra_vocab kecra_sim
         nlohmann_json::nlohmann_json
  PRIVATE kecra_options)
