kecra_add_test(planner_test SOURCES reference_planner_test.cpp language_test.cpp corpus_test.cpp
               LIBS kecra_planner yaml-cpp LABELS planner)
target_compile_definitions(planner_test PRIVATE KECRA_PLANNER_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
