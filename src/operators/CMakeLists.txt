# The operators at the checkpoints: the benchmark's scripted operator (it knows the scenario's goal
# and preferences), the terminal operator for people, and a scripted answer list for tests.
add_library(kecra_operators STATIC phrasebook.cpp scripted_answers.cpp scripted_operator.cpp terminal_operator.cpp)
target_link_libraries(kecra_operators PUBLIC kecra_dialogue kecra_graph kecra_scenario kecra_sim kecra_vocab PRIVATE kecra_options yaml-cpp)
