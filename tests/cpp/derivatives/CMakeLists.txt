# Exact derivatives, closed-form joint-space terms and transition Jacobians (issue 16).
# One translation unit per family where the dual-number instantiations are heavy, so that the
# build compiles them side by side.
pardyn_add_gtest(test_derivatives test_delta_joint_space.cpp test_derivatives.cpp test_derivatives_rps3.cpp
                 test_derivatives_carpal.cpp test_transition.cpp)
pardyn_long_running(test_derivatives)
pardyn_add_alloc_gtest(test_derivatives_allocations TREE_FLAGS test_derivatives_allocations_delta.cpp test_derivatives_allocations_rps3.cpp
                       test_derivatives_allocations_carpal.cpp ../common/alloc_counter.cpp)
