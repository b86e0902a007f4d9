kecra_add_test(table_test SOURCES table_test.cpp LIBS kecra_runner LABELS runner)
kecra_add_test(runner_test SOURCES runner_test.cpp LIBS kecra_runner LABELS runner)

# The loopback OpenAI-compatible fault server (the reference planner behind injected faults) and
# a whole suite run against it with `kecra run`.
add_executable(kecra_fault_server fault_server.cpp)
target_link_libraries(kecra_fault_server PRIVATE kecra_options kecra_planner kecra_llm Threads::Threads)
if(TARGET kecra_app)
  kecra_add_test(fault_suite_test SOURCES fault_suite_test.cpp LIBS kecra_runner LABELS runner faults)
  target_include_directories(fault_suite_test PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
  target_compile_definitions(fault_suite_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>"
                             KECRA_FAULT_SERVER="$<TARGET_FILE:kecra_fault_server>")
  add_dependencies(fault_suite_test kecra_app kecra_fault_server)
endif()
