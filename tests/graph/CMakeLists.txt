# Runs a graph and kills itself mid-episode; the tests recover the thread from its checkpoints.
add_executable(kecra_graph_crash_probe graph_crash_probe.cpp)
target_link_libraries(kecra_graph_crash_probe PRIVATE kecra_options kecra_graph)

kecra_add_test(kecra_graph_test SOURCES state_graph_test.cpp checkpointer_test.cpp runner_test.cpp
               LIBS kecra_graph SQLite::SQLite3 LABELS graph)
target_compile_definitions(kecra_graph_test PRIVATE
  KECRA_GRAPH_CRASH_PROBE="$<TARGET_FILE:kecra_graph_crash_probe>")
add_dependencies(kecra_graph_test kecra_graph_crash_probe)
