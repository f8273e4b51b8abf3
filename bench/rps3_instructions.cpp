// One 3-RPS kernel N times, for scripts/instructions.sh (callgrind).
// Usage: rps3_instructions <kernel> <double|float> <iterations>   (no args: list kernels)
#include "kernel_table.hpp"
#include "rps3_kernels.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench_rps3;
  return pardyn_bench::instructions_main<RPS3States<double>, RPS3States<float>>(argc, argv, &kernels<double>,
                                                                                &kernels<float>);
}
