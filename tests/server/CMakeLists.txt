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
# `kecra serve` killed mid-execution and started again on the same files.
kecra_add_test(console_restart_test SOURCES console_restart_test.cpp LIBS PkgConfig::HTTPLIB nlohmann_json::nlohmann_json LABELS server
               PROPERTIES TIMEOUT 300)
target_compile_definitions(console_restart_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>")
add_dependencies(console_restart_test kecra_app)
