add_library(kecra_memory STATIC episode_memory.cpp)
target_link_libraries(kecra_memory
  PUBLIC kecra_agent kecra_kg kecra_llm kecra_vocab
  PRIVATE kecra_options)
