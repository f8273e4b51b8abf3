pardyn_add_gtest(test_delta_kinematics test_delta_kinematics.cpp)
pardyn_add_gtest(test_delta_dynamics test_delta_dynamics.cpp)
pardyn_long_running(test_delta_dynamics)
pardyn_add_gtest(test_delta_reference test_delta_reference.cpp)
# The allocation counter interposes malloc, which the sanitizers' runtime owns.
if(NOT PARDYN_SANITIZE)
  pardyn_add_gtest(test_delta_allocations test_delta_allocations.cpp ../common/alloc_counter.cpp)
endif()
