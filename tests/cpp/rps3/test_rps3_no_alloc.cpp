// Every 3-RPS kernel runs without touching the heap. Eigen allocates through std::malloc,
// so malloc, calloc, realloc, free and operator new are all interposed and counted while
// the kernels run (the check is live in every build type, NDEBUG or not).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "rps3/rps3_test_util.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
void note() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

extern "C" {
void* __libc_malloc(size_t);
void* __libc_calloc(size_t, size_t);
void* __libc_realloc(void*, size_t);
void __libc_free(void*);
void* malloc(size_t n) { note(); return __libc_malloc(n); }
void* calloc(size_t a, size_t b) { note(); return __libc_calloc(a, b); }
void* realloc(void* p, size_t n) { note(); return __libc_realloc(p, n); }
void free(void* p) { if (p) note(); __libc_free(p); }
}
void* operator new(std::size_t n) { note(); void* p = __libc_malloc(n ? n : 1); if (!p) throw std::bad_alloc(); return p; }
void* operator new[](std::size_t n) { note(); void* p = __libc_malloc(n ? n : 1); if (!p) throw std::bad_alloc(); return p; }
void operator delete(void* p) noexcept { if (p) note(); __libc_free(p); }
void operator delete[](void* p) noexcept { if (p) note(); __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { if (p) note(); __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { if (p) note(); __libc_free(p); }

namespace {

using namespace pardyn;
using namespace pardyn::rps3;
using namespace rps3_test;

template <class S>
long count_kernel_allocations() {
  const RPS3Model<S> m;
  const Vec3<S> x(S(1.25), S(0.1), S(-0.08)), xd(S(0.1), S(0.3), S(-0.2)), xdd(S(0.5), S(-1), S(0.7));
  DynamicsOptions<S> lag;
  lag.method = Method::Lagrange;
  DynamicsOptions<S> seeded;
  seeded.use_seed = true;
  seeded.seed = x;
  volatile S sink = S(0);
  g_allocations = 0;
  g_counting = true;
  for (Actuation a : {Actuation::Revolute, Actuation::Prismatic}) {
    RPS3Motion<S> mo, mj;
    RPS3Pose<S> pose;
    Vec3<S> tau, p, h, qdd;
    Mat3<S> M;
    Eigen::Matrix<S, 9, 1> mu;
    (void)motion_from_platform(m, x, xd, xdd, mo);
    (void)forward_kinematics(m, a, Vec3<S>(joints(mo.pose, a)), Vec3<S>(m.params().h, S(0), S(0)), pose);
    (void)motion_from_joints(m, a, Vec3<S>(joints(mo.pose, a)), Vec3<S>(joint_rates(mo, a)),
                             Vec3<S>(joint_accelerations(mo, a)), x, mj);
    (void)inverse_dynamics(m, a, x, xd, xdd, tau, DynamicsOptions<S>{}, &p);
    (void)inverse_dynamics(m, a, x, xd, xdd, tau, lag, &p);
    (void)lagrange(m, mo, a, tau, Tolerances<S>{}, &mu);
    (void)inverse_dynamics_joint(m, a, Vec3<S>(joints(mo.pose, a)), Vec3<S>(joint_rates(mo, a)),
                                 Vec3<S>(joint_accelerations(mo, a)), tau, seeded);
    (void)mass_matrix(m, a, Vec3<S>(joints(mo.pose, a)), M, seeded);
    (void)bias(m, a, Vec3<S>(joints(mo.pose, a)), Vec3<S>(joint_rates(mo, a)), h, seeded);
    (void)gravity_efforts(m, a, Vec3<S>(joints(mo.pose, a)), h, seeded);
    (void)forward_dynamics(m, a, Vec3<S>(joints(mo.pose, a)), Vec3<S>(joint_rates(mo, a)), tau, qdd, seeded);
    sink = sink + tau.sum() + M.sum() + qdd.sum() + kinetic_energy(m, mo) + potential_energy(m, mo.pose);
  }
  g_counting = false;
  (void)sink;
  return g_allocations.load();
}

TEST(Rps3NoAlloc, InterposerCountsEigenHeapUse) {
  g_allocations = 0;
  g_counting = true;
  Eigen::MatrixXd big(40, 40);  // a dynamic matrix must be seen
  big.setZero();
  g_counting = false;
  EXPECT_GT(g_allocations.load(), 0);
}

TEST(Rps3NoAlloc, KernelsDoNotAllocateDouble) { EXPECT_EQ(count_kernel_allocations<double>(), 0); }
TEST(Rps3NoAlloc, KernelsDoNotAllocateFloat) { EXPECT_EQ(count_kernel_allocations<float>(), 0); }

}  // namespace
