// pardyn against Pinocchio (closed-loop inverse dynamics of the Delta: the same torques from
// the same platform states) and pardyn's forward dynamics against MuJoCo's mj_forward on the
// exported model, in one binary and one run. Before timing, the answers are compared and the
// differences reported in the benchmark context (docs/engines.md, docs/performance.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>

#include "delta_cases.hpp"

namespace {

using engines::DeltaSample;

struct Fixture {
  pardyn::delta::DeltaModel<double> model;
  engines::PinocchioDeltaRoute route{model};
  engines::MujocoDelta mujoco{PARDYN_ENGINES_MJCF};
  std::vector<DeltaSample> samples = engines::make_samples(model, route, 256);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

std::string sci(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

// Largest |difference|_inf / |reference|_inf over the samples, for torques and accelerations.
void report_agreement() {
  Fixture& f = fixture();
  double tau_rel = 0, acc_rel = 0, acc_abs = 0;
  for (const DeltaSample& s : f.samples) {
    const Eigen::Vector3d tp = engines::pinocchio_inverse_dynamics(f.route, s);
    tau_rel = std::max(tau_rel, (tp - s.tau).lpNorm<Eigen::Infinity>() / s.tau.lpNorm<Eigen::Infinity>());
    const Eigen::Vector3d fd = engines::pardyn_forward_dynamics(f.model, s);
    const Eigen::Vector3d am = engines::mujoco_forward(f.mujoco, s);
    acc_abs = std::max(acc_abs, (am - fd).lpNorm<Eigen::Infinity>());
    acc_rel = std::max(acc_rel, (am - fd).lpNorm<Eigen::Infinity>() / fd.lpNorm<Eigen::Infinity>());
  }
  benchmark::AddCustomContext("states", std::to_string(f.samples.size()));
  benchmark::AddCustomContext("pinocchio_vs_pardyn_tau_max_rel", sci(tau_rel));
  benchmark::AddCustomContext("mujoco_vs_pardyn_thetadd_max_rel", sci(acc_rel));
  benchmark::AddCustomContext("mujoco_vs_pardyn_thetadd_max_abs_rad_s2", sci(acc_abs));
  benchmark::AddCustomContext("mujoco_model", PARDYN_ENGINES_MJCF);
}

template <class Kernel>
void run(benchmark::State& state, Kernel kernel) {
  const std::vector<DeltaSample>& samples = fixture().samples;
  std::size_t i = 0;
  for (auto _ : state) {
    Eigen::Vector3d out = kernel(samples[i]);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % samples.size();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_InverseDynamics_pardyn(benchmark::State& st) {
  run(st, [](const DeltaSample& s) { return engines::pardyn_inverse_dynamics(fixture().model, s); });
}
void BM_InverseDynamics_pinocchio(benchmark::State& st) {
  run(st, [](const DeltaSample& s) { return engines::pinocchio_inverse_dynamics(fixture().route, s); });
}
void BM_ForwardDynamics_pardyn(benchmark::State& st) {
  run(st, [](const DeltaSample& s) { return engines::pardyn_forward_dynamics(fixture().model, s); });
}
void BM_ForwardDynamics_mujoco(benchmark::State& st) {
  run(st, [](const DeltaSample& s) { return engines::mujoco_forward(fixture().mujoco, s); });
}

}  // namespace

BENCHMARK(BM_InverseDynamics_pardyn);
BENCHMARK(BM_InverseDynamics_pinocchio);
BENCHMARK(BM_ForwardDynamics_pardyn);
BENCHMARK(BM_ForwardDynamics_mujoco);

int main(int argc, char** argv) {
  report_agreement();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
