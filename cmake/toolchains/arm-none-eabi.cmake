# Common part of the bare-metal Arm toolchain files (Debian's gcc-arm-none-eabi with
# newlib). Not used on its own: include it from a per-CPU file that sets
# PARDYN_ARM_CPU_FLAGS first (cortex-m4f.cmake, cortex-m7.cmake).
set(CMAKE_SYSTEM_NAME Generic)
set(CMAKE_SYSTEM_PROCESSOR arm)

find_program(PARDYN_ARM_GXX arm-none-eabi-g++ REQUIRED)
get_filename_component(_pardyn_arm_bin "${PARDYN_ARM_GXX}" DIRECTORY)
set(CMAKE_C_COMPILER ${_pardyn_arm_bin}/arm-none-eabi-gcc)
set(CMAKE_CXX_COMPILER ${_pardyn_arm_bin}/arm-none-eabi-g++)
set(CMAKE_ASM_COMPILER ${_pardyn_arm_bin}/arm-none-eabi-gcc)
set(CMAKE_OBJCOPY ${_pardyn_arm_bin}/arm-none-eabi-objcopy CACHE FILEPATH "")
set(CMAKE_SIZE ${_pardyn_arm_bin}/arm-none-eabi-size CACHE FILEPATH "")
set(CMAKE_NM ${_pardyn_arm_bin}/arm-none-eabi-nm CACHE FILEPATH "")

# A bare-metal executable cannot be linked without a linker script, so let CMake's
# compiler checks build a static library instead.
set(CMAKE_TRY_COMPILE_TARGET_TYPE STATIC_LIBRARY)

# No exceptions, no RTTI, no unwind tables: what firmware builds use. Dead code is dropped
# per function (-ffunction-sections -fdata-sections with --gc-sections at link time).
set(_pardyn_arm_common "${PARDYN_ARM_CPU_FLAGS} -ffunction-sections -fdata-sections")
set(CMAKE_C_FLAGS_INIT "${_pardyn_arm_common}")
set(CMAKE_ASM_FLAGS_INIT "${_pardyn_arm_common}")
set(CMAKE_CXX_FLAGS_INIT
    "${_pardyn_arm_common} -fno-exceptions -fno-rtti -fno-asynchronous-unwind-tables -fno-unwind-tables -fno-threadsafe-statics -fno-use-cxa-atexit")
# newlib-nano, and the nosys stubs (whose _sbrk the no-heap guard looks for).
set(CMAKE_EXE_LINKER_FLAGS_INIT "${PARDYN_ARM_CPU_FLAGS} --specs=nano.specs --specs=nosys.specs -Wl,--gc-sections")

# Eigen is header-only: the host's Debian copy is used as is.
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE BOTH)
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
