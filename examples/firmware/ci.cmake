# The firmware steps of the test suite (tests/cpp/firmware/CMakeLists.txt registers one
# ctest test per step). Run as  cmake -DSTEP=<step> -D... -P ci.cmake
#   STEP=build   SRC BIN [TOOLCHAIN] [GENERATOR]  configure (once) and build a tree
#                (TOOLCHAIN given: the firmware cross build; none: the QEMU plugin)
#   STEP=fail    BIN TARGET EXPECT                build TARGET, which must fail with EXPECT
#                in its output; then, if ALLOWED is given, build ALLOWED, which must link
#   STEP=run     BIN QEMU NM PLUGIN COMPARE       run the firmware under QEMU with the
#                instruction-count plugin, then compare its torques with the host's
#   STEP=figures BIN PYTHON FIGURES TOOLPREFIX     flash / stack / instruction table
cmake_minimum_required(VERSION 3.16)

function(must_run what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what} failed (${rc})")
  endif()
endfunction()

if(STEP STREQUAL "build")
  if(NOT EXISTS ${BIN}/CMakeCache.txt)
    set(args -S ${SRC} -B ${BIN} -DCMAKE_BUILD_TYPE=Release)
    if(GENERATOR)
      list(APPEND args -G ${GENERATOR})
    endif()
    if(TOOLCHAIN)
      list(APPEND args -DCMAKE_TOOLCHAIN_FILE=${TOOLCHAIN})
    endif()
    must_run("configure ${BIN}" ${CMAKE_COMMAND} ${args})
  endif()
  must_run("build ${BIN}" ${CMAKE_COMMAND} --build ${BIN} -j 2)

elseif(STEP STREQUAL "fail")
  execute_process(COMMAND ${CMAKE_COMMAND} --build ${BIN} --target ${TARGET}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  # CMake wraps long messages at a width that depends on the paths in them: match the
  # expected text with every run of whitespace folded to one space.
  string(REGEX REPLACE "[ \t\r\n]+" " " flat "${out}${err}")
  string(FIND "${flat}" "${EXPECT}" at)
  if(rc EQUAL 0 OR at EQUAL -1)
    message(FATAL_ERROR "${TARGET}: expected the build to fail with \"${EXPECT}\" (exit ${rc}):\n${out}${err}")
  endif()
  message(STATUS "${TARGET}: failed as it must: \"${EXPECT}\"")
  if(ALLOWED)
    execute_process(COMMAND ${CMAKE_COMMAND} --build ${BIN} --target ${ALLOWED}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "${ALLOWED} (the same code, guard off) should link but did not:\n${out}${err}")
    endif()
    message(STATUS "${ALLOWED}: links with the guard off")
  endif()

elseif(STEP STREQUAL "run")
  include(${BIN}/firmware_info.cmake)
  set(elf ${BIN}/pardyn_firmware.elf)
  execute_process(COMMAND ${NM} ${elf} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
  string(REGEX MATCH "([0-9a-f]+) T pardyn_fw_window_begin" _ "${syms}")
  set(begin ${CMAKE_MATCH_1})
  string(REGEX MATCH "([0-9a-f]+) T pardyn_fw_window_end" _ "${syms}")
  set(end ${CMAKE_MATCH_1})
  if(NOT begin OR NOT end)
    message(FATAL_ERROR "no window markers in ${elf}")
  endif()
  # Semihosting output goes to QEMU's stderr; the plugin's to plugin.log.
  execute_process(
    COMMAND ${QEMU} -M ${PARDYN_FW_BOARD} -display none -serial null -monitor none
            -semihosting-config enable=on,target=native -kernel ${elf}
            -plugin ${PLUGIN},begin=0x${begin},end=0x${end},profile=4 -d plugin -D ${BIN}/plugin.log
    INPUT_FILE /dev/null OUTPUT_VARIABLE qout ERROR_FILE ${BIN}/firmware.log RESULT_VARIABLE rc TIMEOUT 60)
  file(READ ${BIN}/firmware.log log)
  string(REGEX REPLACE "\ntau [^\n]*" "" brief "${log}")  # the per-cycle lines are many
  message("${brief}")
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "the firmware exited with ${rc} under ${QEMU} -M ${PARDYN_FW_BOARD}")
  endif()
  must_run("comparison with the host build" ${COMPARE} ${BIN}/firmware.log ${PARDYN_FW_SCALAR})

elseif(STEP STREQUAL "figures")
  must_run("figures" ${PYTHON} ${FIGURES} --build ${BIN} --nm ${TOOLPREFIX}nm
           --objdump ${TOOLPREFIX}objdump --size ${TOOLPREFIX}size)

else()
  message(FATAL_ERROR "unknown STEP '${STEP}'")
endif()
