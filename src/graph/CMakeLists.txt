add_library(kecra_graph STATIC checkpointer.cpp runner.cpp state_graph.cpp)
target_link_libraries(kecra_graph
  PUBLIC kecra_core nlohmann_json::nlohmann_json
  PRIVATE kecra_options)
