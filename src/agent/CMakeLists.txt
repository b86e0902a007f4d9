add_library(kecra_agent STATIC tasks.cpp)
target_link_libraries(kecra_agent PUBLIC kecra_motion kecra_sim nlohmann_json::nlohmann_json)
