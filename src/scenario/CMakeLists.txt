add_library(kecra_scenario STATIC predicates.cpp scenario.cpp table1.cpp)
target_link_libraries(kecra_scenario PUBLIC kecra_sim kecra_vocab kecra_options PRIVATE yaml-cpp)
