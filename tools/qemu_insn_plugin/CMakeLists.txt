# pardyn's QEMU TCG plugin (insn_window.c): a host shared library loaded by
# qemu-system-arm -plugin. Standalone project: cmake -S tools/qemu_insn_plugin -B <dir>.
cmake_minimum_required(VERSION 3.16)
project(pardyn_qemu_insn_plugin LANGUAGES C)
add_library(pardyn_insn_window MODULE insn_window.c)
set_target_properties(pardyn_insn_window PROPERTIES PREFIX "lib" C_STANDARD 11 C_VISIBILITY_PRESET hidden)
target_compile_options(pardyn_insn_window PRIVATE -Wall -Wextra -Wpedantic -Werror -Wconversion)
