# 3-RPS parallel robot tests.
pardyn_add_gtest(rps3_kinematics_test test_rps3_kinematics.cpp)
