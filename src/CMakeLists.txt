# One static library per component; dependencies point one way:
# see docs/architecture.md and cmake/Layers.cmake for the order.
foreach(component core vocab graph sim motion dialogue scenario render perception llm kg agent memory operators planner harness runner report server cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt AND NOT component IN_LIST KECRA_SKIP_COMPONENTS)
    add_subdirectory(${component})
  endif()
endforeach()

# The umbrella library the command line and the tests link against.
add_library(kecra INTERFACE)
add_library(kecra::kecra ALIAS kecra)
target_link_libraries(kecra INTERFACE kecra_cli)

add_executable(kecra_app apps/kecra_main.cpp)
set_target_properties(kecra_app PROPERTIES OUTPUT_NAME kecra RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bin)
target_link_libraries(kecra_app PRIVATE kecra::kecra kecra_options)

include(${PROJECT_SOURCE_DIR}/cmake/Layers.cmake)
kecra_check_layers()
