add_library(kecra_llm STATIC
  chat_model.cpp
  embedder.cpp
  http_json_client.cpp
  llm_error.cpp
  offline_embedder.cpp
  openai_client.cpp
  request_json.cpp
  response_cache.cpp)
target_link_libraries(kecra_llm
  PUBLIC kecra_core nlohmann_json::nlohmann_json
  PRIVATE kecra_options CURL::libcurl Threads::Threads)
