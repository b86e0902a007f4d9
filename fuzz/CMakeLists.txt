# libFuzzer targets for every parser of outside input (clang only; -DKECRA_FUZZ=ON, which builds
# the whole project with AddressSanitizer, UndefinedBehaviorSanitizer and fuzzer coverage).
# scripts/fuzz.sh builds and runs them with the seed corpora under fuzz/corpus/.
function(kecra_add_fuzz_target name)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE kecra_options ${ARG_LIBS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

kecra_add_fuzz_target(fuzz_pose_list LIBS kecra_vocab)
kecra_add_fuzz_target(fuzz_task_list LIBS kecra_vocab)
kecra_add_fuzz_target(fuzz_llm_bodies LIBS kecra_llm)
kecra_add_fuzz_target(fuzz_reference_planner LIBS kecra_planner kecra_core)
kecra_add_fuzz_target(fuzz_yaml_files LIBS kecra_runner kecra_scenario kecra_sim)
kecra_add_fuzz_target(fuzz_stored_records LIBS kecra_harness kecra_agent)
kecra_add_fuzz_target(fuzz_operator_feedback LIBS kecra_operators kecra_agent kecra_planner kecra_graph)
