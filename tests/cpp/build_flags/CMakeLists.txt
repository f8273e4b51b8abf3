# The public headers under the flags firmware builds use, as C++17 and C++20.
foreach(std 17 20)
  set(name kernels_no_exceptions_no_rtti_cxx${std})
  add_executable(${name} kernels_under_strict_flags.cpp)
  target_link_libraries(${name} PRIVATE pardyn::pardyn)
  set_target_properties(${name} PROPERTIES CXX_STANDARD ${std} CXX_STANDARD_REQUIRED ON CXX_EXTENSIONS OFF)
  # -O0: a check of the language flags, kept cheap to compile; the optimised build of the
  # same headers under the same flags is the firmware build (-O2, tests/cpp/firmware).
  target_compile_options(${name} PRIVATE -O0 -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Werror -Wshadow
                                         -Wconversion -Wno-sign-conversion)
  add_test(NAME ${name} COMMAND ${name})
endforeach()

# An outside project finds the installed package with find_package(pardyn) and links pardyn::pardyn.
add_test(NAME find_package_consumer
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer
          -DGENERATOR=${CMAKE_GENERATOR} -P ${PROJECT_SOURCE_DIR}/tests/consumer/run_consumer_test.cmake)
