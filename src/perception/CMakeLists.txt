add_library(kecra_perception STATIC
  lexicon.cpp segmentation.cpp localisation.cpp encoders.cpp recognition.cpp pipeline.cpp
  description.cpp metrics.cpp layout.cpp overlay.cpp)
target_link_libraries(kecra_perception
  PUBLIC kecra_render opencv_core
  PRIVATE kecra_options opencv_imgproc nlohmann_json::nlohmann_json)
