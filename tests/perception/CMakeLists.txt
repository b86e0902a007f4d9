kecra_add_test(kecra_perception_test
  SOURCES perception_unit_test.cpp perception_scene_test.cpp
  LIBS kecra_perception
  LABELS perception)
target_compile_definitions(kecra_perception_test PRIVATE
  KECRA_PERCEPTION_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
