// Determinism (docs/robustness.md, "Determinism"): the same inputs give bit-identical
// outputs across calls, across threads and across processes, whatever the outputs held
// before the call; and the float build agrees with the double build within the documented
// tolerance over the workspace.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

#include "robustness/robustness_helpers.hpp"

namespace {

using namespace pardyn;
using namespace pardyn::delta;

// FNV-1a over the bytes of every output.
struct Digest {
  std::uint64_t h = 1469598103934665603ull;
  template <class Derived>
  void add(const Eigen::MatrixBase<Derived>& v) {
    const auto* b = reinterpret_cast<const unsigned char*>(v.derived().data());
    for (std::size_t i = 0; i < sizeof(typename Derived::Scalar) * std::size_t(v.size()); ++i) {
      h ^= b[i];
      h *= 1099511628211ull;
    }
  }
  void add(Status s) { add(Eigen::Matrix<int, 1, 1>(static_cast<int>(s))); }
};

// Deterministic pseudo-random numbers in [lo, hi] (a fixed LCG, not <random>).
struct Lcg {
  std::uint64_t s;
  explicit Lcg(std::uint64_t seed) : s(seed) {}
  double next(double lo, double hi) {
    s = s * 6364136223846793005ull + 1442695040888963407ull;
    return lo + (hi - lo) * double(s >> 11) / double(1ull << 53);
  }
};

template <class S>
struct Sample {
  Vec3<S> p, pd, pdd, th, thd, thdd;
};

template <class S>
std::vector<Sample<S>> samples(int n) {
  std::vector<Sample<S>> out;
  Lcg g(12345);
  for (int k = 0; k < n; ++k) {
    Sample<S> s;
    s.p = Vec3<double>(g.next(-0.45, 0.45), g.next(-0.45, 0.45), g.next(-1.15, -0.45)).cast<S>();
    s.pd = Vec3<double>(g.next(-3, 3), g.next(-3, 3), g.next(-3, 3)).cast<S>();
    s.pdd = Vec3<double>(g.next(-50, 50), g.next(-50, 50), g.next(-50, 50)).cast<S>();
    s.th = Vec3<double>(g.next(-0.6, 1.4), g.next(-0.6, 1.4), g.next(-0.6, 1.4)).cast<S>();
    s.thd = Vec3<double>(g.next(-10, 10), g.next(-10, 10), g.next(-10, 10)).cast<S>();
    s.thdd = Vec3<double>(g.next(-100, 100), g.next(-100, 100), g.next(-100, 100)).cast<S>();
    out.push_back(s);
  }
  return out;
}

// Every Delta kernel on every sample; outputs are pre-filled with `fill` to prove that no
// kernel reads its outputs.
template <class S>
std::uint64_t delta_digest(const std::vector<Sample<S>>& xs, S fill) {
  DeltaModel<S> m;
  Digest d;
  const Method methods[3] = {Method::Lagrange, Method::VirtualWork, Method::NewtonEuler};
  for (const auto& x : xs) {
    Vec3<S> v = Vec3<S>::Constant(fill);
    Mat3<S> M = Mat3<S>::Constant(fill);
    d.add(inverse_kinematics(m, x.p, v)); d.add(v);
    v.setConstant(fill);
    d.add(forward_kinematics(m, x.th, v)); d.add(v);
    d.add(jacobian(m, x.p, M)); d.add(M);
    for (Method me : methods) {
      DynamicsOptions<S> o;
      o.method = me;
      v.setConstant(fill);
      d.add(inverse_dynamics(m, x.p, x.pd, x.pdd, v, o)); d.add(v);
    }
    v.setConstant(fill);
    d.add(inverse_dynamics_joint(m, x.th, x.thd, x.thdd, v)); d.add(v);
    M.setConstant(fill);
    d.add(mass_matrix(m, x.th, M)); d.add(M);
    v.setConstant(fill);
    d.add(bias(m, x.th, x.thd, v)); d.add(v);
    v.setConstant(fill);
    d.add(forward_dynamics(m, x.th, x.thd, x.thdd, v)); d.add(v);
    DeltaMotion<S> mo;
    d.add(motion_from_platform(m, x.p, x.pd, x.pdd, mo));
    if (ok(motion_from_platform(m, x.p, x.pd, x.pdd, mo))) {
      InternalForces<S> F;
      newton_euler(m, mo, ForearmModel<S>::complete(), v, &F);
      d.add(v); d.add(F.axial); d.add(F.rod_difference);
    }
  }
  return d.h;
}

std::uint64_t full_digest() {
  return delta_digest(samples<double>(400), 0.0) ^ (delta_digest(samples<float>(400), 0.0f) * 31u);
}

// Run by the parent test in a child process (another address-space layout).
TEST(Determinism, ChildDigest) {
  if (!std::getenv("PARDYN_DIGEST_CHILD")) GTEST_SKIP() << "runs only as the child of AcrossProcesses";
  std::printf("PARDYN_DIGEST=%016llx\n", static_cast<unsigned long long>(full_digest()));
}

TEST(Determinism, BitIdenticalAcrossCallsAndOutputContents) {
  const auto xs = samples<double>(400);
  const std::uint64_t a = delta_digest(xs, 0.0);
  EXPECT_EQ(a, delta_digest(xs, 0.0));
  EXPECT_EQ(a, delta_digest(xs, std::numeric_limits<double>::quiet_NaN()));
  EXPECT_EQ(a, delta_digest(xs, -1e300));
  const auto xf = samples<float>(400);
  EXPECT_EQ(delta_digest(xf, 0.0f), delta_digest(xf, std::numeric_limits<float>::infinity()));
}

TEST(Determinism, BitIdenticalAcrossThreads) {
  const std::uint64_t ref = full_digest();
  constexpr int kThreads = 4;
  std::uint64_t got[kThreads] = {};
  std::vector<std::thread> pool;
  for (int t = 0; t < kThreads; ++t) pool.emplace_back([&got, t] { got[t] = full_digest(); });
  for (auto& th : pool) th.join();
  for (int t = 0; t < kThreads; ++t) EXPECT_EQ(got[t], ref) << "thread " << t;
}

TEST(Determinism, BitIdenticalAcrossProcesses) {
  char exe[4096];
  const ssize_t n = readlink("/proc/self/exe", exe, sizeof(exe) - 1);
  ASSERT_GT(n, 0);
  exe[n] = 0;
  const std::string cmd = std::string("PARDYN_DIGEST_CHILD=1 '") + exe + "' --gtest_filter=Determinism.ChildDigest";
  char want[64];
  std::snprintf(want, sizeof(want), "PARDYN_DIGEST=%016llx", static_cast<unsigned long long>(full_digest()));
  for (int run = 0; run < 2; ++run) {
    FILE* f = popen(cmd.c_str(), "r");
    ASSERT_NE(f, nullptr);
    std::string out;
    char buf[512];
    while (std::fgets(buf, sizeof(buf), f)) out += buf;
    ASSERT_EQ(pclose(f), 0) << out;
    EXPECT_NE(out.find(want), std::string::npos) << "child printed:\n" << out;
  }
}

// Float against double over the workspace, where the pose is well conditioned (both
// singularity measures >= 0.05). Tolerances (docs/robustness.md): joint angles 2e-5 rad,
// positions 2e-6 m, Jacobian 2e-4 relative, torques 1e-3, mass matrix and gravity 5e-5 relative to the
// largest entry of the double result.
TEST(Determinism, FloatAgreesWithDoubleOverTheWorkspace) {
  DeltaModel<double> md;
  DeltaModel<float> mf;
  const auto xs = samples<double>(3000);
  double e_th = 0, e_p = 0, e_J = 0, e_tau = 0, e_M = 0, e_g = 0;
  int used = 0;
  for (const auto& x : xs) {
    DeltaPose<double> pose;
    if (!ok(inverse_kinematics(md, x.p, pose)) || !ok(factorize(md, pose))) continue;
    if (pose.serial_measure < 0.05 || pose.parallel_measure < 0.05) continue;
    ++used;
    const Vec3<float> pf = x.p.cast<float>(), pdf = x.pd.cast<float>(), pddf = x.pdd.cast<float>();
    Vec3<float> thf, tauf, pff, gf;
    Vec3<double> taud, pfd, gd;
    ASSERT_EQ(inverse_kinematics(mf, pf, thf), Status::Ok);
    e_th = std::max(e_th, (thf.cast<double>() - pose.theta).cwiseAbs().maxCoeff());
    // FK at the double joint angles rounded to float.
    const Vec3<float> th_f = pose.theta.cast<float>();
    ASSERT_EQ(forward_kinematics(mf, th_f, pff), Status::Ok);
    ASSERT_EQ(forward_kinematics(md, Vec3<double>(th_f.cast<double>()), pfd), Status::Ok);
    e_p = std::max(e_p, (pff.cast<double>() - pfd).cwiseAbs().maxCoeff());
    Mat3<float> Jf;
    Mat3<double> Jd;
    ASSERT_EQ(jacobian(mf, pf, Jf), Status::Ok);
    ASSERT_EQ(jacobian(md, x.p, Jd), Status::Ok);
    e_J = std::max(e_J, (Jf.cast<double>() - Jd).cwiseAbs().maxCoeff() / Jd.cwiseAbs().maxCoeff());
    ASSERT_EQ(inverse_dynamics(mf, pf, pdf, pddf, tauf), Status::Ok);
    ASSERT_EQ(inverse_dynamics(md, x.p, x.pd, x.pdd, taud), Status::Ok);
    e_tau = std::max(e_tau, (tauf.cast<double>() - taud).cwiseAbs().maxCoeff() / taud.cwiseAbs().maxCoeff());
    Mat3<float> Mf;
    Mat3<double> Md;
    ASSERT_EQ(mass_matrix(mf, th_f, Mf), Status::Ok);
    ASSERT_EQ(mass_matrix(md, Vec3<double>(th_f.cast<double>()), Md), Status::Ok);
    e_M = std::max(e_M, (Mf.cast<double>() - Md).cwiseAbs().maxCoeff() / Md.cwiseAbs().maxCoeff());
    ASSERT_EQ(gravity_torques(mf, th_f, gf), Status::Ok);
    ASSERT_EQ(gravity_torques(md, Vec3<double>(th_f.cast<double>()), gd), Status::Ok);
    e_g = std::max(e_g, (gf.cast<double>() - gd).cwiseAbs().maxCoeff() / gd.cwiseAbs().maxCoeff());
  }
  std::printf("float vs double over %d workspace samples: theta %.3g rad, p %.3g m, J %.3g, tau %.3g, M %.3g, "
              "gravity %.3g (relative)\n", used, e_th, e_p, e_J, e_tau, e_M, e_g);
  EXPECT_GT(used, 500);
  EXPECT_LT(e_th, 2e-5);
  EXPECT_LT(e_p, 2e-6);
  EXPECT_LT(e_J, 2e-4);
  EXPECT_LT(e_tau, 1e-3);
  EXPECT_LT(e_M, 5e-5);
  EXPECT_LT(e_g, 5e-5);
}

}  // namespace
