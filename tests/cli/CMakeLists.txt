kecra_add_test(cli_test SOURCES cli_test.cpp LIBS kecra_core)
target_compile_definitions(cli_test PRIVATE KECRA_BINARY="$<TARGET_FILE:kecra_app>" KECRA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test kecra_app)
