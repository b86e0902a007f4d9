# The report's tests share one small results database with every trial's video and checkpoint
# images, made by the report_fixture test (a real `kecra run` of tests/report/data/report_suite.yaml).
set(KECRA_REPORT_FIXTURE_DIR ${PROJECT_BINARY_DIR}/report_fixture)
add_test(NAME report_fixture
  COMMAND sh -c "rm -rf '${KECRA_REPORT_FIXTURE_DIR}' && mkdir -p '${KECRA_REPORT_FIXTURE_DIR}' && '$<TARGET_FILE:kecra_app>' run '${CMAKE_CURRENT_SOURCE_DIR}/data/report_suite.yaml' --jobs 2 --quiet --out '${KECRA_REPORT_FIXTURE_DIR}/fixture.db' > '${KECRA_REPORT_FIXTURE_DIR}/run.log' 2>&1 || { cat '${KECRA_REPORT_FIXTURE_DIR}/run.log'; exit 1; }")
set_tests_properties(report_fixture PROPERTIES FIXTURES_SETUP report_db LABELS report ENVIRONMENT "KECRA_DATA_DIR=${PROJECT_SOURCE_DIR}")

kecra_add_test(report_test SOURCES report_test.cpp LIBS kecra_report kecra_runner kecra_core SQLite::SQLite3 LABELS report
               PROPERTIES FIXTURES_REQUIRED report_db)
target_compile_definitions(report_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>" KECRA_REPORT_FIXTURE="${KECRA_REPORT_FIXTURE_DIR}/fixture.db")
add_dependencies(report_test kecra_app)

# The page in a real browser: headless Chromium through chromedriver and Debian's python3-selenium.
add_test(NAME report_browser_test
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py --kecra $<TARGET_FILE:kecra_app>
          --results ${KECRA_REPORT_FIXTURE_DIR}/fixture.db --artifacts ${PROJECT_BINARY_DIR}/test-artifacts/report)
set_tests_properties(report_browser_test PROPERTIES FIXTURES_REQUIRED report_db LABELS "report;browser" TIMEOUT 180
                     ENVIRONMENT "KECRA_DATA_DIR=${PROJECT_SOURCE_DIR}")
