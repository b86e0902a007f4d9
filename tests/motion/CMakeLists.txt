kecra_add_test(motion_test SOURCES ik_test.cpp pose_test.cpp LIBS kecra_motion)
kecra_add_test(manipulation_test SOURCES manipulation_test.cpp LIBS kecra_motion LABELS physics)
