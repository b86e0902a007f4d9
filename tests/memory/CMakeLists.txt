# Long-term memory: unfolding episodes, retrieval at the three points, scopes, refusals.
kecra_add_test(kecra_memory_test SOURCES episode_memory_test.cpp LIBS kecra_memory LABELS kg)

# The same memory over a server's embeddings through the record/replay cache (needs the fake server).
if(TARGET PkgConfig::HTTPLIB)
  kecra_add_test(kecra_memory_openai_test SOURCES openai_memory_test.cpp ${PROJECT_SOURCE_DIR}/tests/llm/fake_openai_server.cpp
                 LIBS kecra_memory kecra_harness PkgConfig::HTTPLIB Threads::Threads LABELS kg llm)
endif()
