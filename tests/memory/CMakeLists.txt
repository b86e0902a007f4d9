# Long-term memory: unfolding episodes, retrieval at the three points, scopes, refusals.
kecra_add_test(kecra_memory_test SOURCES episode_memory_test.cpp LIBS kecra_memory LABELS kg)
