# Benchmarks: not tests. Each prints its figures with the run's context (host, build, versions).
foreach(bench_file IN ITEMS physics_render_bench manipulation_bench perception_bench kg_bench learning_bench)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${bench_file}.cpp)
    add_executable(${bench_file} ${bench_file}.cpp)
    target_link_libraries(${bench_file} PRIVATE kecra::kecra kecra_options)
    set_target_properties(${bench_file} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/bench)
  endif()
endforeach()
