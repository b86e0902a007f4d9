kecra_add_test(core_test SOURCES geometry_test.cpp sqlite_test.cpp stable_hash_test.cpp text_units_test.cpp LIBS kecra_core)
