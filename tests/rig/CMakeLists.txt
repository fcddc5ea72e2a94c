verge_add_test(test_rig SOURCES test_rig.cpp LIBS verge_rig TIMEOUT 600)
