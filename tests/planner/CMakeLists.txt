kecra_add_test(planner_test SOURCES reference_planner_test.cpp language_test.cpp
               LIBS kecra_planner yaml-cpp LABELS planner)
