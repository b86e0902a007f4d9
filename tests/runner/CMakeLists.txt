kecra_add_test(table_test SOURCES table_test.cpp LIBS kecra_runner LABELS runner)
kecra_add_test(runner_test SOURCES runner_test.cpp LIBS kecra_runner LABELS runner)
