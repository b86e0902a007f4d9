add_library(kecra_motion STATIC executor.cpp grasp.cpp ik.cpp pose.cpp)
target_link_libraries(kecra_motion PUBLIC kecra_sim kecra_vocab nlohmann_json::nlohmann_json)
