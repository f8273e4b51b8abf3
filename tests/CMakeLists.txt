find_package(GTest REQUIRED)
include(GoogleTest)
include(${PROJECT_SOURCE_DIR}/cmake/PardynWarnings.cmake)

set(PARDYN_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

# pardyn_add_gtest(<name> <sources>...): one test program, strict flags, sanitizers when
# PARDYN_SANITIZE is on, each TEST discovered into ctest.
function(pardyn_add_gtest name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE pardyn::pardyn GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/cpp)
  target_compile_definitions(${name} PRIVATE PARDYN_TEST_DATA_DIR="${PARDYN_TEST_DATA_DIR}")
  pardyn_strict_flags(${name})
  if(PARDYN_SANITIZE)
    target_compile_options(${name} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_link_options(${name} PRIVATE -fsanitize=address,undefined -fno-sanitize-recover=all)
  endif()
  gtest_discover_tests(${name} DISCOVERY_MODE PRE_TEST PROPERTIES LABELS "cpp")
endfunction()

# pardyn_long_running(<target>...): programs that simulate or sweep for long run some 20x
# slower at the sanitizer build's -O0; -O1 keeps them to seconds (ASan and UBSan check at any
# optimisation level). No effect outside the sanitizer build.
function(pardyn_long_running)
  if(PARDYN_SANITIZE)
    foreach(target ${ARGN})
      target_compile_options(${target} PRIVATE -O1)
    endforeach()
  endif()
endfunction()

# Each robot family (and each cross-cutting concern) keeps its tests in its own folder.
# PARDYN_TEST_DIRS (a list of folder names) restricts the build to some of them.
set(PARDYN_TEST_DIRS "" CACHE STRING "Only these tests/cpp folders (empty: all)")
file(GLOB _pardyn_test_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/cpp/*)
foreach(dir ${_pardyn_test_dirs})
  get_filename_component(_name ${dir} NAME)
  if(PARDYN_TEST_DIRS AND NOT _name IN_LIST PARDYN_TEST_DIRS)
    continue()
  endif()
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
