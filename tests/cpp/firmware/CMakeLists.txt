# Firmware tests (docs/embedded.md): the Cortex-M4F (float) and Cortex-M7 (double) cross
# builds of examples/firmware, configured and built in their own trees under
# <build>/firmware/, run under qemu-system-arm with the project's instruction-count plugin
# (tools/qemu_insn_plugin), their torques compared with this host build's; plus the
# no-heap and no-soft-double guards shown failing on purpose-built bad code.
# Skipped (not failed) only when the cross toolchain or QEMU is absent; scripts/test.sh
# installs both (scripts/deps_extra.sh).
set(_fw_src ${PROJECT_SOURCE_DIR}/examples/firmware)
set(_fw_bin ${CMAKE_BINARY_DIR}/firmware)
set(_fw_ci ${_fw_src}/ci.cmake)

find_program(PARDYN_ARM_GXX arm-none-eabi-g++)
find_program(PARDYN_QEMU_SYSTEM_ARM qemu-system-arm)
find_package(Python3 COMPONENTS Interpreter)
set(_fw_missing "")
if(NOT PARDYN_ARM_GXX)
  list(APPEND _fw_missing "arm-none-eabi-g++ (gcc-arm-none-eabi)")
else()
  # newlib-nano and the C++ library for the hard-float v7e-m multilib.
  foreach(lib libc_nano.a libstdc++_nano.a)
    execute_process(COMMAND ${PARDYN_ARM_GXX} -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard
                            -print-file-name=${lib} OUTPUT_VARIABLE _p OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT IS_ABSOLUTE "${_p}" OR NOT EXISTS "${_p}")
      list(APPEND _fw_missing "${lib} (libnewlib-arm-none-eabi, libstdc++-arm-none-eabi-newlib)")
    endif()
  endforeach()
endif()
if(NOT PARDYN_QEMU_SYSTEM_ARM)
  list(APPEND _fw_missing "qemu-system-arm")
endif()
if(NOT Python3_Interpreter_FOUND)
  list(APPEND _fw_missing "python3")
endif()
if(_fw_missing)
  string(REPLACE ";" ", " _fw_missing "${_fw_missing}")
  add_test(NAME firmware.toolchain COMMAND sh -c "echo 'firmware tests skipped: missing ${_fw_missing}'; exit 77")
  set_tests_properties(firmware.toolchain PROPERTIES SKIP_RETURN_CODE 77 LABELS "firmware")
  return()
endif()
get_filename_component(_fw_toolbin ${PARDYN_ARM_GXX} DIRECTORY)
set(_fw_toolprefix ${_fw_toolbin}/arm-none-eabi-)

# The host half of the torque comparison.
add_executable(firmware_host_compare ${_fw_src}/host_compare.cpp)
target_include_directories(firmware_host_compare PRIVATE ${_fw_src})
target_link_libraries(firmware_host_compare PRIVATE pardyn::pardyn)
pardyn_strict_flags(firmware_host_compare)

# The QEMU plugin, a host shared library in its own tree.
add_test(NAME firmware.plugin.build
  COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSRC=${PROJECT_SOURCE_DIR}/tools/qemu_insn_plugin
          -DBIN=${_fw_bin}/plugin -DGENERATOR=${CMAKE_GENERATOR} -P ${_fw_ci})
set_tests_properties(firmware.plugin.build PROPERTIES FIXTURES_SETUP fw_plugin TIMEOUT 300 LABELS "firmware")

foreach(target m4f m7)
  if(target STREQUAL "m4f")
    set(toolchain ${PROJECT_SOURCE_DIR}/cmake/toolchains/cortex-m4f.cmake)
  else()
    set(toolchain ${PROJECT_SOURCE_DIR}/cmake/toolchains/cortex-m7.cmake)
  endif()
  set(bin ${_fw_bin}/${target})
  add_test(NAME firmware.${target}.build
    COMMAND ${CMAKE_COMMAND} -DSTEP=build -DSRC=${_fw_src} -DBIN=${bin} -DTOOLCHAIN=${toolchain}
            -DGENERATOR=${CMAKE_GENERATOR} -P ${_fw_ci})
  set_tests_properties(firmware.${target}.build PROPERTIES FIXTURES_SETUP fw_${target} TIMEOUT 900 LABELS "firmware")

  add_test(NAME firmware.${target}.qemu
    COMMAND ${CMAKE_COMMAND} -DSTEP=run -DBIN=${bin} -DQEMU=${PARDYN_QEMU_SYSTEM_ARM} -DNM=${_fw_toolprefix}nm
            -DPLUGIN=${_fw_bin}/plugin/libpardyn_insn_window.so -DCOMPARE=$<TARGET_FILE:firmware_host_compare>
            -P ${_fw_ci})
  set_tests_properties(firmware.${target}.qemu PROPERTIES FIXTURES_REQUIRED "fw_${target};fw_plugin"
                       FIXTURES_SETUP fw_${target}_run TIMEOUT 120 LABELS "firmware")

  add_test(NAME firmware.${target}.figures
    COMMAND ${CMAKE_COMMAND} -DSTEP=figures -DBIN=${bin} -DPYTHON=${Python3_EXECUTABLE}
            -DFIGURES=${_fw_src}/figures.py -DTOOLPREFIX=${_fw_toolprefix} -P ${_fw_ci})
  set_tests_properties(firmware.${target}.figures PROPERTIES FIXTURES_REQUIRED fw_${target}_run TIMEOUT 120 LABELS "firmware")
endforeach()

# The guards, on purpose-built bad code (examples/firmware/bad_*.cpp), in the M4F tree.
foreach(variant malloc vector)
  add_test(NAME firmware.no_heap_guard.${variant}
    COMMAND ${CMAKE_COMMAND} -DSTEP=fail -DBIN=${_fw_bin}/m4f -DTARGET=bad_heap_${variant}
            "-DEXPECT=pardyn no-heap guard" -DALLOWED=bad_heap_${variant}_unguarded -P ${_fw_ci})
  set_tests_properties(firmware.no_heap_guard.${variant} PROPERTIES FIXTURES_REQUIRED fw_m4f TIMEOUT 300 LABELS "firmware")
endforeach()
add_test(NAME firmware.no_soft_double_guard
  COMMAND ${CMAKE_COMMAND} -DSTEP=fail -DBIN=${_fw_bin}/m4f -DTARGET=bad_soft_double
          "-DEXPECT=soft-double helpers" -P ${_fw_ci})
set_tests_properties(firmware.no_soft_double_guard PROPERTIES FIXTURES_REQUIRED fw_m4f TIMEOUT 300 LABELS "firmware")
