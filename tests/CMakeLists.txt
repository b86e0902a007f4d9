include(GoogleTest)

# kecra_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...] [PROPERTIES name value...]): one
# gtest binary whose TESTs ctest discovers one by one, each with the given test properties.
function(kecra_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE kecra_options GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE KECRA_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  set(properties ENVIRONMENT "KECRA_DATA_DIR=${PROJECT_SOURCE_DIR}")
  if(ARG_LABELS)
    list(APPEND properties LABELS "${ARG_LABELS}")
  endif()
  list(APPEND properties ${ARG_PROPERTIES})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES ${properties})
endfunction()

# Tests mirror the components under src/.
foreach(component core vocab graph sim motion dialogue scenario render perception llm kg memory agent operators planner harness runner report cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt AND NOT component IN_LIST KECRA_SKIP_COMPONENTS)
    add_subdirectory(${component})
  endif()
endforeach()
