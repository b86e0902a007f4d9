add_library(kecra_cli STATIC app.cpp render_command.cpp)
target_link_libraries(kecra_cli PUBLIC kecra_render CLI11::CLI11)
