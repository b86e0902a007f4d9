kecra_add_test(sim_test SOURCES kinematics_test.cpp scene_test.cpp LIBS kecra_sim)
