add_library(kecra_kg STATIC graph_store.cpp export.cpp)
target_link_libraries(kecra_kg
  PUBLIC kecra_core nlohmann_json::nlohmann_json
  PRIVATE kecra_options)
