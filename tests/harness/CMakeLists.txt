kecra_add_test(harness_test SOURCES harness_test.cpp LIBS kecra_harness kecra_planner kecra_memory LABELS physics)

# Every Table 1 goal is reached by a hand-written plan in physics (one layout per family).
kecra_add_test(table1_physics_test SOURCES table1_physics_test.cpp
               LIBS kecra_harness kecra_scenario kecra_motion LABELS physics)
target_include_directories(table1_physics_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/motion)

# The planner's reading of the scripted operator's phrase book (reported, with a floor).
kecra_add_test(operator_words_test SOURCES operator_words_test.cpp LIBS kecra_operators kecra_planner kecra_dialogue LABELS planner)
