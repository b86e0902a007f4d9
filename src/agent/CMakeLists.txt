add_library(kecra_agent STATIC agent.cpp episode.cpp prompts.cpp tasks.cpp terminal_operator.cpp)
target_link_libraries(kecra_agent
  PUBLIC kecra_graph kecra_llm kecra_perception kecra_render kecra_scenario kecra_motion kecra_sim
         nlohmann_json::nlohmann_json)
