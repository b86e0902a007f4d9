# Reports: one HTML (or Markdown) page per set of results databases, with plots drawn by gnuplot.
add_library(kecra_report STATIC gnuplot.cpp page.cpp report.cpp)
target_link_libraries(kecra_report
  PUBLIC kecra_core
  PRIVATE kecra_runner kecra_harness kecra_agent kecra_vocab kecra_motion opencv_core opencv_imgproc opencv_imgcodecs kecra_options)
