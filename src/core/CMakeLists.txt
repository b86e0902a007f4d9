add_library(kecra_core STATIC geometry.cpp log.cpp paths.cpp sha256.cpp sqlite.cpp stable_hash.cpp stage_clock.cpp text.cpp units.cpp yaml_reader.cpp)
target_link_libraries(kecra_core
  PUBLIC kecra_options Eigen3::Eigen spdlog::spdlog fmt::fmt yaml-cpp
  PRIVATE SQLite::SQLite3)
