# Cortex-M7 with the double-precision FPU (FPv5-D16), hard-float ABI (e.g. STM32H7 at 480 MHz).
# Use: cmake -DCMAKE_TOOLCHAIN_FILE=<pardyn>/cmake/toolchains/cortex-m7.cmake ...
set(PARDYN_ARM_CPU_FLAGS "-mcpu=cortex-m7 -mthumb -mfpu=fpv5-d16 -mfloat-abi=hard")
set(PARDYN_ARM_TARGET cortex-m7)
include(${CMAKE_CURRENT_LIST_DIR}/arm-none-eabi.cmake)
