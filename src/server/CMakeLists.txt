# `kecra serve`: the operator console (threads of the agent over HTTP) and the results browser.
add_library(kecra_server STATIC console.cpp http_server.cpp job_worker.cpp results_browser.cpp)
target_link_libraries(kecra_server
  PUBLIC kecra_harness kecra_agent kecra_graph kecra_core nlohmann_json::nlohmann_json
  PRIVATE kecra_runner kecra_memory kecra_scenario kecra_render kecra_perception kecra_dialogue kecra_motion kecra_sim kecra_vocab
          kecra_llm PkgConfig::HTTPLIB opencv_core opencv_imgproc opencv_imgcodecs kecra_options)
