# Strict flags every pardyn test and benchmark target is built with; the kernels must
# compile cleanly under them (-fno-exceptions -fno-rtti where the target allows).
function(pardyn_strict_flags target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Werror -Wshadow -Wconversion -Wno-sign-conversion)
endfunction()
