# Cortex-M4F, single-precision FPU, hard-float ABI (e.g. STM32F4 at 168 MHz).
# Use: cmake -DCMAKE_TOOLCHAIN_FILE=<pardyn>/cmake/toolchains/cortex-m4f.cmake ...
# The FPU has no double arithmetic: any double left in the code becomes a call to the
# soft-double helpers (__aeabi_d*); the firmware build fails if one is linked.
set(PARDYN_ARM_CPU_FLAGS "-mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard")
set(PARDYN_ARM_TARGET cortex-m4f)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
