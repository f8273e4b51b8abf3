# 3-RPS parallel robot tests.
pardyn_add_gtest(rps3_kinematics_test test_rps3_kinematics.cpp)
pardyn_add_gtest(rps3_dynamics_test test_rps3_dynamics.cpp)
# The allocation counter interposes malloc, which the sanitizers' runtime owns.
if(NOT PARDYN_SANITIZE)
  pardyn_add_gtest(rps3_no_alloc_test test_rps3_no_alloc.cpp)
endif()

# The kernel rules' compile flags (no exceptions, no RTTI) as C++17 and C++20, with the
# strict warnings; built with the tests, nothing to run.
# Not in the sanitizer build: nothing here is sanitized (see tests/cpp/build_flags).
if(NOT PARDYN_SANITIZE)
  foreach(std 17 20)
    add_library(rps3_strict_cxx${std} OBJECT rps3_strict_compile.cpp)
    target_link_libraries(rps3_strict_cxx${std} PRIVATE pardyn::pardyn)
    set_target_properties(rps3_strict_cxx${std} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
    target_compile_options(rps3_strict_cxx${std} PRIVATE -O0 -fno-exceptions -fno-rtti)  # a flags check needs no optimiser
    pardyn_strict_flags(rps3_strict_cxx${std})
    add_dependencies(rps3_kinematics_test rps3_strict_cxx${std})
  endforeach()
endif()
