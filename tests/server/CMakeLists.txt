# The results browser on the report tests' fixture database (tests/report: the report_fixture test makes it).
kecra_add_test(results_browser_test SOURCES results_browser_test.cpp LIBS kecra_server kecra_runner kecra_core LABELS server
               PROPERTIES FIXTURES_REQUIRED report_db)
target_compile_definitions(results_browser_test PRIVATE KECRA_REPORT_FIXTURE="${PROJECT_BINARY_DIR}/report_fixture/fixture.db")
add_dependencies(results_browser_test kecra_app)  # the fixture is made by the kecra binary

# (console tests below)
# The console's JSON API over real HTTP on a loopback port (in process), with the reference planner.
kecra_add_test(console_api_test SOURCES console_api_test.cpp
               LIBS kecra_server kecra_harness kecra_memory kecra_scenario kecra_core PkgConfig::HTTPLIB SQLite::SQLite3 LABELS server
               PROPERTIES TIMEOUT 300)
# `kecra serve` as a process: killed mid-execution and started again on the same files; with
# --llm openai against the fault server (tests/runner) without faults.
kecra_add_test(console_process_test SOURCES console_process_test.cpp LIBS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json LABELS server
               PROPERTIES TIMEOUT 300)
target_compile_definitions(console_process_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>"
                                                        KECRA_FAULT_SERVER="$<TARGET_FILE:kecra_fault_server>")
add_dependencies(console_process_test kecra_app kecra_fault_server)
# The whole operator flow through the page in headless Chromium (Debian's chromium, chromium-driver and
# python3-selenium), with the results browser on the report fixture; screenshots in test-artifacts/console.
add_test(NAME console_browser_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/console_browser_test.py --kecra $<TARGET_FILE:kecra_app>
          --results ${PROJECT_BINARY_DIR}/report_fixture/fixture.db --artifacts ${PROJECT_BINARY_DIR}/test-artifacts/console)
set_tests_properties(console_browser_test PROPERTIES FIXTURES_REQUIRED report_db LABELS "server;browser" TIMEOUT 300
                     ENVIRONMENT "KECRA_DATA_DIR=${PROJECT_SOURCE_DIR}")
