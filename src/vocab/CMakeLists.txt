# The shared vocabulary of the layers above sim: arms, relations, sub-tasks, poses and their
# problems, with one JSON codec each. Depends on the core alone.
add_library(kecra_vocab STATIC answer.cpp pose.cpp task.cpp)
target_link_libraries(kecra_vocab PUBLIC kecra_core nlohmann_json::nlohmann_json PRIVATE kecra_options)
