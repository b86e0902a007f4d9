# Finds every third-party package kecra uses (all from Debian 12; scripts/setup.sh installs them).

find_package(mujoco 2.2 REQUIRED CONFIG)
# MuJoCo's exported target names /usr/include/libqhull_r, which exists only with libqhull-dev;
# drop the path when it is absent so that configuring does not fail on it.
get_target_property(_mujoco_includes mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mujoco_existing "")
foreach(_dir IN LISTS _mujoco_includes)
  if(EXISTS "${_dir}")
    list(APPEND _mujoco_existing "${_dir}")
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_existing}")

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
# OpenCV: only the four component packages are installed (libopencv-dev, which carries
# OpenCVConfig.cmake, pulls in hundreds of packages kecra does not use), so find them directly.
find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
foreach(_cv core imgproc imgcodecs videoio)
  find_library(OPENCV_${_cv}_LIBRARY NAMES opencv_${_cv} REQUIRED)
  add_library(opencv_${_cv} SHARED IMPORTED)
  set_target_properties(opencv_${_cv} PROPERTIES
    IMPORTED_LOCATION "${OPENCV_${_cv}_LIBRARY}" INTERFACE_INCLUDE_DIRECTORIES "${OPENCV_INCLUDE_DIR}")
endforeach()
find_package(fmt REQUIRED)
find_package(spdlog REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(CURL REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

if(KECRA_GL_BACKEND STREQUAL "osmesa")
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
else()
  find_package(OpenGL REQUIRED COMPONENTS EGL)
endif()

# cpp-httplib: the server of `kecra serve` (and the tests' fake LLM servers).
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
if(KECRA_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(KECRA_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
