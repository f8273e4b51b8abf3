// The outside check: brinker2015 torques from two independent references (a symbolic
// Lagrange derivation and a Pinocchio spanning tree), tests/data/delta_brinker2015_reference.json.
#include <gtest/gtest.h>

#include <cstdio>

#include <pardyn/delta.hpp>

#include "common/json_lite.hpp"

using namespace pardyn;
using namespace pardyn::delta;
using pardyn_test::Json;

namespace {
Vec3<double> row(const Json& a, std::size_t i) { return Vec3<double>(a[i][0].number, a[i][1].number, a[i][2].number); }
}  // namespace

TEST(DeltaReference, Brinker2015TorquesMatchIndependentReferences) {
  const Json ref = Json::parse_file(std::string(PARDYN_TEST_DATA_DIR) + "/delta_brinker2015_reference.json");
  const Json& prm = ref["params"];
  DeltaParams<double> p;
  p.R = prm["R"].number; p.r = prm["r"].number; p.L = prm["L"].number; p.l = prm["l"].number;
  p.m1 = prm["m1"].number; p.m2 = prm["m2"].number; p.mP = prm["mP"].number;
  p.c1 = prm["c1"].number; p.I1 = prm["I1"].number; p.Im = prm["Im"].number; p.mE = prm["mE"].number;
  p.g0 = prm["g0"].number;
  p.gamma = Vec3<double>(prm["gamma"][0].number, prm["gamma"][1].number, prm["gamma"][2].number);
  DeltaModel<double> m;
  ASSERT_EQ(DeltaModel<double>::create(p, m), Status::Ok);
  const struct { const char* key; ForearmModel<double> f; } models[] = {
      {"complete", ForearmModel<double>::complete()}, {"A", ForearmModel<double>::model_A()}, {"B", ForearmModel<double>::model_B()}};
  const Json& trajs = ref["trajectories"];
  ASSERT_GE(trajs.size(), 6u);
  for (std::size_t t = 0; t < trajs.size(); ++t) {
    const Json& tr = trajs[t];
    const double scale = tr["tau_scale"].number;
    for (const auto& model : models) {
      for (int method = 0; method < 3; ++method) {
        DynamicsOptions<double> o;
        o.forearm = model.f;
        o.method = static_cast<Method>(method);
        // The near-edge motion is by design close to the singular sets: loosen the floor.
        o.tol = Tolerances<double>{1e-6, 1e-6};
        double worst = 0, worst_theta = 0, worst_rates = 0;
        for (std::size_t k = 0; k < tr["p"].size(); ++k) {
          Vec3<double> tau;
          ASSERT_EQ(inverse_dynamics(m, row(tr["p"], k), row(tr["pdot"], k), row(tr["pddot"], k), tau, o), Status::Ok)
              << tr["name"].string << " row " << k;
          worst = std::max(worst, (tau - row(tr["tau"][model.key], k)).cwiseAbs().maxCoeff() / scale);
          DeltaMotion<double> mo;
          ASSERT_EQ(motion_from_platform(m, row(tr["p"], k), row(tr["pdot"], k), row(tr["pddot"], k), mo, o.tol), Status::Ok);
          worst_theta = std::max(worst_theta, (mo.pose.theta - row(tr["theta"], k)).cwiseAbs().maxCoeff());
          worst_rates = std::max(worst_rates, (mo.thetad - row(tr["thetadot"], k)).cwiseAbs().maxCoeff() +
                                                  (mo.thetadd - row(tr["thetaddot"], k)).cwiseAbs().maxCoeff() * 1e-2);
        }
        EXPECT_LT(worst, 1e-9) << tr["name"].string << " " << model.key << " method " << method;
        EXPECT_LT(worst_theta, 1e-10) << tr["name"].string;
        EXPECT_LT(worst_rates, 1e-8) << tr["name"].string;
        if (method == 0)
          std::printf("[reference] %-14s %-8s max |tau - ref| / tau_scale = %.2e (theta %.1e rad)\n", tr["name"].string.c_str(),
                      model.key, worst, worst_theta);
      }
    }
  }
}
