// Instructions per call of the four kernels of engines_bench, for callgrind:
//   valgrind --tool=callgrind --collect-atstart=no engines_instructions <case> [calls]
// with <case> one of pardyn_id, pinocchio_id, pardyn_fd, mujoco_forward. Collection is
// switched on only around the timed loop (CALLGRIND_TOGGLE_COLLECT), so the total Ir divided
// by the number of calls is the cost of one call. bench/engines/run.sh does this for all four.
#include <valgrind/callgrind.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>

#include "delta_cases.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: %s pardyn_id|pinocchio_id|pardyn_fd|mujoco_forward [calls]\n", argv[0]);
    return 2;
  }
  const char* which = argv[1];
  const int calls = argc > 2 ? std::atoi(argv[2]) : 1000;
  pardyn::delta::DeltaModel<double> model;
  engines::PinocchioDeltaRoute route(model);
  engines::MujocoDelta mujoco(PARDYN_ENGINES_MJCF);
  const std::vector<engines::DeltaSample> samples = engines::make_samples(model, route, 256);
  double sink = 0;
  auto loop = [&](auto kernel) {
    for (int k = 0; k < 8; ++k) sink += kernel(samples[k % samples.size()]).sum();  // warm caches and lazy init
    CALLGRIND_TOGGLE_COLLECT;
    for (int k = 0; k < calls; ++k) sink += kernel(samples[k % samples.size()]).sum();
    CALLGRIND_TOGGLE_COLLECT;
  };
  if (!std::strcmp(which, "pardyn_id")) {
    loop([&](const engines::DeltaSample& s) { return engines::pardyn_inverse_dynamics(model, s); });
  } else if (!std::strcmp(which, "pinocchio_id")) {
    loop([&](const engines::DeltaSample& s) { return engines::pinocchio_inverse_dynamics(route, s); });
  } else if (!std::strcmp(which, "pardyn_fd")) {
    loop([&](const engines::DeltaSample& s) { return engines::pardyn_forward_dynamics(model, s); });
  } else if (!std::strcmp(which, "mujoco_forward")) {
    loop([&](const engines::DeltaSample& s) { return engines::mujoco_forward(mujoco, s); });
  } else {
    std::fprintf(stderr, "unknown case %s\n", which);
    return 2;
  }
  std::printf("%s calls=%d checksum=%.6g\n", which, calls, sink);
  return 0;
}
