kecra_add_test(scenario_test SOURCES scenario_test.cpp layout_test.cpp predicates_test.cpp table1_test.cpp
               LIBS kecra_scenario LABELS scenario)
target_compile_definitions(scenario_test PRIVATE
  KECRA_SCENARIO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Every Table 1 goal is reached by a hand-written plan in physics (one layout per family).
kecra_add_test(table1_physics_test SOURCES table1_physics_test.cpp
               LIBS kecra_scenario kecra_motion LABELS physics)
target_include_directories(table1_physics_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/motion)
