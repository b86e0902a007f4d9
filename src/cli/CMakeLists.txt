add_library(kecra_cli STATIC app.cpp chat_command.cpp exec_command.cpp session_options.cpp trial_command.cpp perceive_command.cpp llm_command.cpp render_command.cpp)
target_link_libraries(kecra_cli PUBLIC kecra_harness kecra_agent kecra_operators kecra_planner kecra_render kecra_motion kecra_scenario kecra_perception kecra_llm CLI11::CLI11 PRIVATE opencv_imgproc opencv_videoio)
