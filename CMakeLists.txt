cmake_minimum_required(VERSION 3.16)

file(STRINGS include/pardyn/version.hpp _pardyn_version_line REGEX "PARDYN_VERSION_STRING")
string(REGEX MATCH "[0-9]+\\.[0-9]+\\.[0-9]+" PARDYN_VERSION "${_pardyn_version_line}")
project(pardyn VERSION ${PARDYN_VERSION} LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(PARDYN_TOP_LEVEL ON)
else()
  set(PARDYN_TOP_LEVEL OFF)
endif()

option(PARDYN_BUILD_TESTS "Build the C++ tests" ${PARDYN_TOP_LEVEL})
option(PARDYN_BUILD_BENCHMARKS "Build the Google Benchmark programs" ${PARDYN_TOP_LEVEL})
option(PARDYN_BUILD_EXAMPLES "Build the examples" ${PARDYN_TOP_LEVEL})
option(PARDYN_BUILD_PYTHON "Build the pybind11 extension (used by pip install .)" OFF)
option(PARDYN_SANITIZE "Build tests with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
include(GNUInstallDirs)

add_library(pardyn INTERFACE)
add_library(pardyn::pardyn ALIAS pardyn)
target_include_directories(pardyn INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(pardyn INTERFACE Eigen3::Eigen)
target_compile_features(pardyn INTERFACE cxx_std_17)

include(CMakePackageConfigHelpers)
if(NOT PARDYN_BUILD_PYTHON)
  install(TARGETS pardyn EXPORT pardynTargets)
  install(DIRECTORY include/pardyn DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT pardynTargets NAMESPACE pardyn:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pardyn)
  configure_package_config_file(cmake/pardynConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/pardynConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pardyn)
  write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/pardynConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
  install(FILES ${CMAKE_CURRENT_BINARY_DIR}/pardynConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/pardynConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/pardyn)
endif()

if(PARDYN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PARDYN_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(PARDYN_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(PARDYN_BUILD_PYTHON)
  add_subdirectory(python)
endif()
