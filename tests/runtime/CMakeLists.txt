frontier_add_test(local_tangent_test SOURCES local_tangent_test.cpp LIBRARIES frontier::runtime)
frontier_add_test(taylor_test SOURCES taylor_test.cpp LIBRARIES frontier::runtime)
frontier_add_test(branch_test SOURCES branch_test.cpp LIBRARIES frontier::runtime)
frontier_add_test(bifurcation_test SOURCES bifurcation_test.cpp LIBRARIES frontier::runtime)
