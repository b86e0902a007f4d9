kecra_add_test(scenario_test SOURCES scenario_test.cpp layout_test.cpp predicates_test.cpp table1_test.cpp
               LIBS kecra_scenario LABELS scenario)
target_compile_definitions(scenario_test PRIVATE
  KECRA_SCENARIO_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")

