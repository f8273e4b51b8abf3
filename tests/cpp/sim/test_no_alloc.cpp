// No step function of the simulation layer allocates: malloc, calloc, realloc and every
// non-aligned operator new are interposed and counted around the calls.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "pardyn/sim.hpp"
#include "robots.hpp"

extern "C" void* __libc_malloc(std::size_t);
extern "C" void* __libc_calloc(std::size_t, std::size_t);
extern "C" void* __libc_realloc(void*, std::size_t);
extern "C" void __libc_free(void*);

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
inline void note() {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
void* checked(void* p) {
  if (!p) std::abort();
  return p;
}
}  // namespace

extern "C" void* malloc(std::size_t n) {
  note();
  return __libc_malloc(n);
}
extern "C" void* calloc(std::size_t n, std::size_t s) {
  note();
  return __libc_calloc(n, s);
}
extern "C" void* realloc(void* p, std::size_t n) {
  note();
  return __libc_realloc(p, n);
}
void* operator new(std::size_t n) {
  note();
  return checked(__libc_malloc(n ? n : 1));
}
void* operator new[](std::size_t n) {
  note();
  return checked(__libc_malloc(n ? n : 1));
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t&) noexcept {
  note();
  return __libc_malloc(n ? n : 1);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, std::size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::size_t) noexcept { __libc_free(p); }

namespace {

using pardyn::Vec3;
using Traits = pardyn::delta::DeltaTraits<double>;
using Motors = pardyn::sim::DCMotorSet<double, 3>;
using Pid3 = pardyn::sim::PidController<double, 3>;
using Ct3 = pardyn::sim::ComputedTorque<Traits, Motors>;
using Ff3 = pardyn::sim::FeedForwardPid<Traits, Motors>;
using PidF = pardyn::sim::PidController<float, 3>;

struct Counting {
  Counting() {
    g_allocations = 0;
    g_counting = true;
  }
  ~Counting() { g_counting = false; }
  long count() const { return g_allocations.load(); }
};

// Called through a volatile pointer so that the compiler cannot elide the allocation.
void* (*volatile g_malloc)(std::size_t) = &std::malloc;
void* (*volatile g_new)(std::size_t) = &::operator new;

TEST(SimNoAlloc, TheCounterSeesAllocations) {
  long seen = 0;
  {
    Counting c;
    void* a = g_malloc(16);
    void* b = g_new(16);
    seen = c.count();
    std::free(a);
    ::operator delete(b);
  }
  EXPECT_EQ(seen, 2);
}

TEST(SimNoAlloc, StepsControllersAndRunnerDoNotAllocate) {
  const auto m = simtest::model(simtest::ruu_params(3.0));
  pardyn::sim::DCMotorParams<double> mp;
  mp.gear = 30;
  Motors motors;
  ASSERT_EQ(Motors::create(mp, motors), pardyn::Status::Ok);
  pardyn::sim::Plant<Traits, Motors> plant;
  plant.model = &m;
  plant.actuators = &motors;
  plant.joint_damping.setConstant(0.01);
  pardyn::sim::HeldCommandDynamics<Traits, Motors> f;
  f.plant = &plant;
  f.command = Vec3<double>(3, -2, 1);
  pardyn::sim::PlantState<double, 3> x;
  ASSERT_EQ(pardyn::delta::inverse_kinematics(m, Vec3<double>(0, 0, -0.2944106), x.q), pardyn::Status::Ok);

  pardyn::sim::PidController<double, 3> pid;
  ASSERT_EQ(Pid3::create(
                pardyn::sim::PidGains<double, 3>::uniform(150, 900, 3, 300, 24), 1e-3, pid),
            pardyn::Status::Ok);
  pardyn::sim::ControlModel<Traits> cm;
  cm.model = &m;
  cm.armature = motors.armature();
  pardyn::sim::ComputedTorque<Traits, Motors> ct;
  ASSERT_EQ(Ct3::create(
                cm, motors, pardyn::sim::ComputedTorqueGains<double, 3>::from_bandwidth(30, 1), 1e-3, ct),
            pardyn::Status::Ok);
  pardyn::sim::FeedForwardPid<Traits, Motors> ff;
  ASSERT_EQ(Ff3::create(
                cm, motors, pardyn::sim::PidGains<double, 3>::uniform(150, 900, 3, 300, 24), 1e-3, ff),
            pardyn::Status::Ok);
  pardyn::sim::DeltaPlatformReference<double, pardyn::sim::CirclePath<double>> ref;
  ref.model = &m;
  ref.path.radius = 0.1;
  static double buf_t[101], buf_q[303], buf_x[303], buf_i[303];
  pardyn::sim::BufferSink<double, 3> sink;
  sink.t = buf_t;
  sink.q = buf_q;
  sink.x = buf_x;
  sink.current = buf_i;
  sink.capacity = 101;
  long seen_calls = 0;
  auto cb = [&seen_calls](const pardyn::sim::Sample<double, 3>&) { return ++seen_calls > 0; };
  pardyn::sim::CallbackSink<decltype(cb)> csink{cb};
  pardyn::sim::RunSettings<double> rs;
  rs.steps = 100;

  long count = -1;
  pardyn::sim::RunResult r1, r2, r3;
  {
    Counting c;
    pardyn::Status st = pardyn::sim::rk4_step(f, 0.0, 1e-3, x);
    if (pardyn::ok(st)) st = pardyn::sim::semi_implicit_euler_step(f, 1e-3, 1e-3, x);
    pardyn::sim::JointReference<double, 3> jr;
    Vec3<double> u;
    if (pardyn::ok(st)) st = ref(0.5, jr);
    if (pardyn::ok(st)) st = pid.update(0.5, x.q, x.qd, jr, u);
    if (pardyn::ok(st)) st = ct.update(0.5, x.q, x.qd, jr, u);
    if (pardyn::ok(st)) st = ff.update(0.5, x.q, x.qd, jr, u);
    r1 = pardyn::sim::run(plant, pid, ref, rs, x, sink, pardyn::sim::DeltaPlatformPoint<double>());
    rs.integrator = pardyn::sim::Integrator::SemiImplicitEuler;
    r2 = pardyn::sim::run(plant, ct, ref, rs, x, csink, pardyn::sim::DeltaPlatformPoint<double>());
    pardyn::sim::NullSink null;
    r3 = pardyn::sim::run(plant, ff, ref, rs, x, null);
    count = c.count();
    EXPECT_EQ(st, pardyn::Status::Ok);
  }
  EXPECT_EQ(count, 0);
  EXPECT_EQ(r1.status, pardyn::Status::Ok);
  EXPECT_EQ(r2.status, pardyn::Status::Ok);
  EXPECT_EQ(r3.status, pardyn::Status::Ok);
  EXPECT_EQ(r1.samples, 101);
  EXPECT_EQ(seen_calls, 101);
}

}  // namespace
