// One Delta kernel N times, for scripts/instructions.sh (callgrind).
// Usage: delta_instructions <kernel> <double|float> <iterations>   (no args: list kernels)
#include "delta_kernels.hpp"
#include "kernel_table.hpp"

int main(int argc, char** argv) {
  using namespace pardyn_bench;
  return instructions_main<DeltaStates<double>, DeltaStates<float>>(argc, argv, &kernels<double>, &kernels<float>);
}
