# Prints offline embeddings; the tests run it twice to show the vectors do not change between processes.
add_executable(kecra_llm_embed_probe embed_probe.cpp)
target_link_libraries(kecra_llm_embed_probe PRIVATE kecra_options kecra_llm)

set(_kecra_llm_test_sources
  embedder_test.cpp
  offline_embedder_test.cpp
  request_json_test.cpp
  response_cache_test.cpp
  sha256_test.cpp)
set(_kecra_llm_test_libs kecra_llm Threads::Threads)
if(TARGET PkgConfig::HTTPLIB)
  list(APPEND _kecra_llm_test_sources fake_openai_server.cpp openai_client_test.cpp
       caching_openai_test.cpp)
  list(APPEND _kecra_llm_test_libs PkgConfig::HTTPLIB)
else()
  message(WARNING "cpp-httplib not found: the LLM HTTP tests against a fake server are not built")
endif()

kecra_add_test(kecra_llm_test SOURCES ${_kecra_llm_test_sources} LIBS ${_kecra_llm_test_libs}
               LABELS llm)
# The tests read the private retry helpers of src/llm.
target_include_directories(kecra_llm_test PRIVATE ${PROJECT_SOURCE_DIR}/src/llm)
target_compile_definitions(kecra_llm_test PRIVATE
  KECRA_LLM_EMBED_PROBE="$<TARGET_FILE:kecra_llm_embed_probe>")
add_dependencies(kecra_llm_test kecra_llm_embed_probe)

# `kecra llm ...` run as a user would (needs the kecra executable and the fake server).
if(TARGET PkgConfig::HTTPLIB AND TARGET kecra_app)
  kecra_add_test(kecra_llm_cli_test SOURCES llm_cli_test.cpp fake_openai_server.cpp
                 LIBS kecra_llm PkgConfig::HTTPLIB Threads::Threads LABELS llm cli)
  target_compile_definitions(kecra_llm_cli_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>")
  add_dependencies(kecra_llm_cli_test kecra_app)
endif()
