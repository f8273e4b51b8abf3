// One Carpal Wrist kernel N times, for scripts/instructions.sh (callgrind).
// Usage: carpal_instructions <kernel> <double|float> <iterations>   (no args: list kernels)
#include "carpal_kernels.hpp"
#include "kernel_table.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench_carpal;
  return pardyn_bench::instructions_main<CarpalStates<double>, CarpalStates<float>>(argc, argv, &kernels<double>,
                                                                                    &kernels<float>);
}
