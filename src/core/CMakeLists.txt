add_library(kecra_core STATIC geometry.cpp log.cpp paths.cpp sha256.cpp sqlite.cpp stable_hash.cpp text.cpp units.cpp)
target_link_libraries(kecra_core
  PUBLIC kecra_options Eigen3::Eigen spdlog::spdlog fmt::fmt
  PRIVATE SQLite::SQLite3)
