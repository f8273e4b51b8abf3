# cmake -DNM=<arm-none-eabi-nm> -DELF=<file> -P check_no_soft_double.cmake
# Fails when the ELF links a soft-float double helper of libgcc (__aeabi_d*, __*df*).
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE syms RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "nm failed on ${ELF}")
endif()
string(REGEX MATCHALL "[ \t](__aeabi_d[a-z0-9]+|__aeabi_[fil]2d|__aeabi_ul2d|__[a-z]+df[23]|__extendsfdf2|__truncdfsf2)\n" bad "${syms}")
if(bad)
  string(REPLACE "\n" "" bad "${bad}")
  message(FATAL_ERROR "${ELF}: soft-double helpers linked (a double operation without a double FPU, or a wrong flag):${bad}")
endif()
