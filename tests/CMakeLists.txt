include(GoogleTest)

# The tests labelled `slow`, which the sanitizer build (scripts/sanitize.sh, `ctest -LE slow`)
# leaves out to stay within CI's time; the Release build runs them all. Each one repeats, end to
# end and several times over, code that faster tests run under the sanitizers too.
set(KECRA_SLOW_TESTS
  # tests/cli/runner_cli_test: whole smoke suites through the kecra binary, run two to four times
  # each (kills and resumes, shards and merge, one and two workers, Ctrl-C, videos); the runner's
  # code is run under the sanitizers by tests/runner and by RunnerCliTest's other tests.
  RunnerCliTest.SmokeRunPrintsTable1AndTwoRunsGiveTheSameRows
  RunnerCliTest.OneWorkerGivesTheSameRowsAsTwo
  RunnerCliTest.KilledThreeTimesAndResumedGivesTheSameRows
  RunnerCliTest.CtrlCStopsAfterTheTrialsInFlightAndResumes
  RunnerCliTest.AWorkerThatDiesLeavesACrashRowAndTheSuiteGoesOn
  RunnerCliTest.TwoShardsMergedEqualTheUnshardedRun
  RunnerCliTest.VideosOfFailuresAreH264BesideTheDatabase
  # tests/motion/manipulation_test: a long sequence (stack, handover, move) in physics, nearly all
  # of it in MuJoCo, which is not instrumented; the handover alone and each pick-and-place stay.
  ManipulationTest.LongSequenceStackViaHandoverThenMoveLeftOfPurple
  # tests/harness/table1_physics_test: a hand-written plan for every Table 1 goal, executed in
  # physics (67 families); the same executor and predicates run in the motion and scenario tests.
  Table1PhysicsTest.SingleArmGoalsAreReachable
  Table1PhysicsTest.CrossArmGoalsAreReachable
  Table1PhysicsTest.LongHorizonGoalsAreReachable)

# kecra_add_test(NAME SOURCES... [LIBS libs...] [LABELS labels...] [PROPERTIES name value...]): one
# gtest binary whose TESTs ctest discovers one by one, each with the given labels and test
# properties; the ones in KECRA_SLOW_TESTS get the label `slow` as well.
function(kecra_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS;PROPERTIES" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE kecra_options GTest::gtest_main GTest::gmock ${ARG_LIBS})
  target_compile_definitions(${name} PRIVATE KECRA_TEST_BINARY_DIR="${PROJECT_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
                       PROPERTIES ENVIRONMENT "KECRA_DATA_DIR=${PROJECT_SOURCE_DIR}" ${ARG_PROPERTIES})
  # The labels are set by a script that ctest reads after the discovered list (${name}_TESTS):
  # only there are the tests known one by one (for `slow`), and a list of labels passed through
  # gtest_discover_tests' PROPERTIES would keep only its first.
  set(label_script "${CMAKE_CURRENT_BINARY_DIR}/${name}_labels.cmake")
  file(WRITE "${label_script}"
    "set(slow_tests \"${KECRA_SLOW_TESTS}\")\n"
    "foreach(test IN LISTS ${name}_TESTS)\n"
    "  set(labels \"${ARG_LABELS}\")\n"
    "  list(FIND slow_tests \"\${test}\" at)\n"
    "  if(NOT at EQUAL -1)\n"
    "    list(APPEND labels slow)\n"
    "  endif()\n"
    "  if(labels)\n"
    "    set_tests_properties(\"\${test}\" PROPERTIES LABELS \"\${labels}\")\n"
    "  endif()\n"
    "endforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES "${label_script}")
endfunction()

# Tests mirror the components under src/.
foreach(component core vocab graph sim motion dialogue scenario render perception llm kg memory agent operators planner harness runner report server cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt AND NOT component IN_LIST KECRA_SKIP_COMPONENTS)
    add_subdirectory(${component})
  endif()
endforeach()
# The cluster scripts under scripts/slurm/, through the kecra binary.
if(NOT "cli" IN_LIST KECRA_SKIP_COMPONENTS)
  add_subdirectory(slurm)
endif()
