# pardyn against Pinocchio and MuJoCo (docs/engines.md). Both come from their pip wheels
# (`pin`, which needs `cmeel-urdfdom-headers` for its CMake config, and `mujoco`); when either
# is not found this folder is skipped, not failed.
find_program(PARDYN_ENGINES_PYTHON NAMES python3 python)
if(NOT PARDYN_ENGINES_PYTHON)
  message(STATUS "bench/engines: skipped (no python3 to locate the pin and mujoco wheels)")
  return()
endif()

# Pinocchio: its CMake config sits under the wheel's cmeel.prefix.
execute_process(
  COMMAND ${PARDYN_ENGINES_PYTHON} -c
    "import pathlib, pinocchio; p = pathlib.Path(pinocchio.__file__).resolve(); print(next(str(a) for a in p.parents if a.name == 'cmeel.prefix'))"
  OUTPUT_VARIABLE _cmeel_prefix OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _pin_rc)
if(NOT _pin_rc EQUAL 0 OR NOT EXISTS "${_cmeel_prefix}/lib/cmake/pinocchio")
  message(STATUS "bench/engines: skipped (Pinocchio wheel `pin` not found)")
  return()
endif()
list(APPEND CMAKE_PREFIX_PATH "${_cmeel_prefix}")
set(Boost_NO_WARN_NEW_VERSIONS ON)  # the wheel's Boost is newer than this CMake knows
find_package(pinocchio CONFIG QUIET PATHS "${_cmeel_prefix}" NO_DEFAULT_PATH)
if(NOT TARGET pinocchio::pinocchio_headers)
  message(STATUS "bench/engines: skipped (Pinocchio's CMake config failed; is cmeel-urdfdom-headers installed?)")
  return()
endif()

# MuJoCo: headers and the shared library inside the wheel.
execute_process(
  COMMAND ${PARDYN_ENGINES_PYTHON} -c "import os, mujoco; print(os.path.dirname(os.path.realpath(mujoco.__file__)))"
  OUTPUT_VARIABLE _mujoco_dir OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE _mj_rc)
file(GLOB _mujoco_lib "${_mujoco_dir}/libmujoco.so*")
if(NOT _mj_rc EQUAL 0 OR NOT EXISTS "${_mujoco_dir}/include/mujoco/mujoco.h" OR NOT _mujoco_lib)
  message(STATUS "bench/engines: skipped (MuJoCo wheel `mujoco` not found)")
  return()
endif()
list(GET _mujoco_lib 0 _mujoco_lib)
add_library(pardyn_engines_mujoco SHARED IMPORTED)
set_target_properties(pardyn_engines_mujoco PROPERTIES
  IMPORTED_LOCATION "${_mujoco_lib}"
  INTERFACE_INCLUDE_DIRECTORIES "${_mujoco_dir}/include")
message(STATUS "bench/engines: Pinocchio ${pinocchio_VERSION} (${_cmeel_prefix}), MuJoCo (${_mujoco_lib})")

# The exported model of the brinker2015 Delta, regenerated when the exporter changes.
set(_mjcf "${CMAKE_CURRENT_BINARY_DIR}/delta_brinker2015.xml")
set(_exporter_sources
  ${CMAKE_CURRENT_SOURCE_DIR}/export_mjcf.py
  ${PROJECT_SOURCE_DIR}/python/pardyn/engines/mjcf.py
  ${PROJECT_SOURCE_DIR}/python/pardyn/engines/tree.py
  ${PROJECT_SOURCE_DIR}/python/pardyn/engines/_spec.py)
add_custom_command(OUTPUT ${_mjcf}
  COMMAND ${PARDYN_ENGINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_mjcf.py ${_mjcf}
  DEPENDS ${_exporter_sources} COMMENT "Exporting the Delta to MJCF")
# The Carpal Wrist prototype with its benchmark states as keyframes.
set(_carpal_mjcf "${CMAKE_CURRENT_BINARY_DIR}/carpal_canfield1997.xml")
add_custom_command(OUTPUT ${_carpal_mjcf}
  COMMAND ${PARDYN_ENGINES_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/export_carpal_mjcf.py ${_carpal_mjcf}
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/export_carpal_mjcf.py
    ${PROJECT_SOURCE_DIR}/python/pardyn/engines/mjcf_carpal.py
    ${PROJECT_SOURCE_DIR}/python/pardyn/engines/tree_carpal.py
    ${PROJECT_SOURCE_DIR}/python/pardyn/engines/pinocchio_carpal.py
    ${PROJECT_SOURCE_DIR}/python/pardyn/engines/mjcf.py
  COMMENT "Exporting the Carpal Wrist to MJCF")
add_custom_target(engines_mjcf DEPENDS ${_mjcf} ${_carpal_mjcf})

# Pinocchio and MuJoCo are compiled once (engines_cases.cpp: Pinocchio's headers are heavy),
# pardyn's kernels in a small unit of their own (engines_pardyn.cpp).
add_library(pardyn_engines_cases STATIC engines_cases.cpp engines_pardyn.cpp carpal_cases.cpp carpal_pardyn.cpp)
target_link_libraries(pardyn_engines_cases PUBLIC pardyn::pardyn pinocchio::pinocchio_headers pardyn_engines_mujoco)
foreach(name engines_bench engines_instructions)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE pardyn_engines_cases)
  target_compile_definitions(${name} PRIVATE PARDYN_ENGINES_MJCF="${_mjcf}" PARDYN_ENGINES_CARPAL_MJCF="${_carpal_mjcf}")
  set_target_properties(${name} PROPERTIES BUILD_RPATH "${_mujoco_dir}")
  add_dependencies(${name} engines_mjcf)
endforeach()
target_link_libraries(engines_bench PRIVATE benchmark::benchmark)
