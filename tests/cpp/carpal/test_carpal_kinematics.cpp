// Carpal Wrist kinematics: FK and IK invert each other, the distal plate is the mirror
// image of the base, the Jacobian and the accelerations match finite differences, and
// failures are reported with zeroed outputs.
#include <gtest/gtest.h>

#include <cmath>

#include "carpal/carpal_fixtures.hpp"

using namespace pardyn;
using namespace pardyn::carpal;
using pardyn_test::CarpalSampler;

namespace {

const double kPi = 3.14159265358979323846;

// s = (N_1, N_2, p_d) of a joint vector by forward kinematics.
Vec3<double> normal_coords(const CarpalModel<double>& m, const Vec3<double>& th) {
  CarpalPose<double> pose;
  EXPECT_EQ(forward_kinematics(m, th, pose), Status::Ok);
  return Vec3<double>(pose.normal.x(), pose.normal.y(), pose.plunge);
}

CarpalPose<double> pose_at(const CarpalModel<double>& m, const Vec3<double>& th) {
  CarpalPose<double> pose;
  EXPECT_EQ(forward_kinematics(m, th, pose), Status::Ok);
  EXPECT_EQ(factorize(m, pose), Status::Ok);
  return pose;
}

}  // namespace

TEST(CarpalKinematics, InverseThenForwardOverTheWorkspace) {
  const CarpalModel<double> m;
  double worst_pose = 0, worst_theta = 0;
  int n = 0;
  for (double p = 0.015; p <= 0.0601; p += 0.005)
    for (double beta = 0.0; beta <= 1.75; beta += 0.125)
      for (double alpha = -kPi; alpha < kPi; alpha += kPi / 12) {
        const Vec3<double> x(alpha, beta, p);
        CarpalPose<double> ik;
        if (!ok(inverse_kinematics(m, x, ik))) continue;
        CarpalPose<double> fk;
        ASSERT_EQ(forward_kinematics(m, ik.theta, fk), Status::Ok);
        worst_pose = std::max(worst_pose, (fk.normal - normal_from_pointing(alpha, beta)).norm() / 1.0);
        worst_pose = std::max(worst_pose, std::abs(fk.plunge - p) / m.params().l);
        if (beta > 1e-3) {  // alpha is undefined at beta = 0
          worst_pose = std::max(worst_pose, std::abs(std::remainder(fk.alpha - alpha, 2 * kPi)));
          worst_pose = std::max(worst_pose, std::abs(fk.beta - beta));
        }
        // And back: the forward solution's inverse returns the same joint angles.
        CarpalPose<double> ik2;
        ASSERT_EQ(inverse_kinematics_normal(m, fk.normal, fk.plunge, ik2), Status::Ok);
        worst_theta = std::max(worst_theta, (ik2.theta - ik.theta).cwiseAbs().maxCoeff());
        // The documented branch: theta in (0, 2 pi) and dg/dth = N . dm/dth < 0.
        for (int i = 0; i < 3; ++i) {
          EXPECT_GT(ik.theta(i), 0.0);
          EXPECT_LT(ik.theta(i), 2 * kPi);
          EXPECT_LE(ik.legs[i].lever, 0.0);
        }
        ++n;
      }
  EXPECT_GT(n, 1000);
  EXPECT_LT(worst_pose, 1e-13);
  EXPECT_LT(worst_theta, 1e-13);
  std::printf("round trip over %d poses: pose %.2e, joints %.2e rad\n", n, worst_pose, worst_theta);
}

TEST(CarpalKinematics, HomePoseIsSymmetric) {
  const CarpalModel<double> m;
  CarpalPose<double> pose;
  ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0, 0, 0.04), pose), Status::Ok);
  // sin th = h / l on every leg, th > 90 deg (node outside the base joint circle).
  const double th = kPi - std::asin(0.04 / 0.07);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(pose.theta(i), th, 1e-14);
  EXPECT_NEAR((pose.R - Mat3<double>::Identity()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((pose.centre - Vec3<double>(0, 0, 0.08)).norm(), 0.0, 1e-15);
}

TEST(CarpalKinematics, DistalPlateIsTheMirrorImageOfTheBase) {
  const CarpalModel<double> m;
  CarpalSampler sampler(m, 7);
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> x = sampler.tool();
    CarpalPose<double> P;
    ASSERT_EQ(inverse_kinematics(m, x, P), Status::Ok);
    const Vec3<double>& N = P.normal;
    for (int i = 0; i < 3; ++i) {
      const Vec3<double>& d = P.distal_joints[i];
      const Vec3<double>& b = m.joint(i);
      // The midplane bisects b_i d_i at right angles; the distal leg has length l.
      EXPECT_NEAR(N.dot((b + d) / 2) - P.height, 0.0, 1e-15);
      EXPECT_NEAR((d - b).cross(N).norm(), 0.0, 1e-15);
      EXPECT_NEAR((d - P.legs[i].node).norm(), m.params().l, 1e-15);
      EXPECT_NEAR(N.dot(P.legs[i].node) - P.height, 0.0, 1e-15);
      // The distal frame: origin at the centre, x_D towards d_1, distal joints at radius b.
      EXPECT_NEAR((d - P.centre).norm(), m.params().b, 1e-15);
      EXPECT_NEAR((P.R.transpose() * (d - P.centre) - m.joint(i)).norm(), 0.0, 1e-15);
    }
    // z_D is the normal of the distal triangle, away from the base.
    const Vec3<double> nd = (P.distal_joints[1] - P.distal_joints[0]).cross(P.distal_joints[2] - P.distal_joints[1]);
    EXPECT_NEAR((nd.normalized() - P.R.col(2)).norm(), 0.0, 1e-13);
    EXPECT_NEAR((P.R.transpose() * P.R - Mat3<double>::Identity()).norm(), 0.0, 1e-14);
    EXPECT_NEAR(P.R.determinant(), 1.0, 1e-14);
    // Sec. 5.3.1: the tool axis has twice the deflection of the midplane normal.
    EXPECT_NEAR(std::acos(std::min(1.0, P.R(2, 2))), 2 * std::acos(N.z()), 1e-7);
    // Eqs. 5.3-5.5: the third column of R is (ca sb, sa sb, cb) and sin(beta/2) = |(N_1, N_2)|.
    const double a = P.alpha, bt = P.beta;
    EXPECT_NEAR((P.R.col(2) - Vec3<double>(std::cos(a) * std::sin(bt), std::sin(a) * std::sin(bt), std::cos(bt))).norm(),
                0.0, 1e-14);
    EXPECT_NEAR(std::sin(bt / 2), std::hypot(N.x(), N.y()), 1e-15);
    // The source's plunge: the centre is p_d (z_B + z_D) (Eqs. 5.7, 5.11).
    EXPECT_NEAR((P.centre - P.plunge * (Vec3<double>::UnitZ() + P.R.col(2))).norm(), 0.0, 1e-15);
    // Zero roll: R = Rz(a) Ry(b) Rz(-a), Eq. 5.5 followed by a roll of -alpha about z_D.
    const Mat3<double> Rsrc = (Eigen::AngleAxisd(a, Vec3<double>::UnitZ()) * Eigen::AngleAxisd(bt, Vec3<double>::UnitY()))
                                  .toRotationMatrix();
    EXPECT_NEAR((P.R - Rsrc * Eigen::AngleAxisd(-a, Vec3<double>::UnitZ()).toRotationMatrix()).norm(), 0.0, 1e-14);
  }
}

TEST(CarpalKinematics, JacobianMatchesFiniteDifferences) {
  const CarpalModel<double> m;
  CarpalSampler sampler(m, 11);
  double worst = 0;
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> th = sampler.theta();
    Mat3<double> J;
    ASSERT_EQ(jacobian(m, th, J), Status::Ok);
    const double h = 1e-6;
    Mat3<double> Jfd;
    for (int j = 0; j < 3; ++j) {
      const Vec3<double> e = Vec3<double>::Unit(j) * h;
      Jfd.col(j) = (-normal_coords(m, th + 2 * e) + 8 * normal_coords(m, th + e) - 8 * normal_coords(m, th - e) +
                    normal_coords(m, th - 2 * e)) / (12 * h);
    }
    worst = std::max(worst, (J - Jfd).norm() / J.norm());
    // Inverse velocity is the exact inverse.
    const Vec3<double> thd = sampler.vector(1.0);
    const CarpalPose<double> P = pose_at(m, th);
    Vec3<double> sd, back;
    normal_velocity(P, thd, sd);
    joint_velocity(P, m.params().l, sd, back);
    EXPECT_LT((back - thd).norm(), 1e-12 * thd.norm());
  }
  EXPECT_LT(worst, 1e-8);
  std::printf("Jacobian vs finite differences: %.2e relative\n", worst);
}

TEST(CarpalKinematics, AccelerationsMatchFiniteDifferences) {
  const CarpalModel<double> m;
  CarpalSampler sampler(m, 13);
  double worst = 0, worst_plate = 0;
  for (int k = 0; k < 200; ++k) {
    const auto st = sampler.state();
    const auto rates = [&](double t, Vec3<double>& s, Vec3<double>& sd, CarpalMotion<double>& mo) {
      const Vec3<double> th = st.theta + st.thetad * t + st.thetadd * (t * t / 2), thd = st.thetad + st.thetadd * t;
      ASSERT_EQ(motion_from_joints(m, th, thd, st.thetadd, mo), Status::Ok);
      s = Vec3<double>(mo.pose.normal.x(), mo.pose.normal.y(), mo.pose.plunge);
      sd = mo.sd;
    };
    const double h = 1e-5;
    Vec3<double> s[4], sd[4];
    CarpalMotion<double> mo[4], mo0;
    const double ts[4] = {-2 * h, -h, h, 2 * h};
    for (int j = 0; j < 4; ++j) rates(ts[j], s[j], sd[j], mo[j]);
    Vec3<double> s0, sd0;
    rates(0, s0, sd0, mo0);
    const auto d = [&](const Vec3<double> (&v)[4]) -> Vec3<double> { return (v[0] - 8 * v[1] + 8 * v[2] - v[3]) / (12 * h); };
    const Vec3<double> sd_fd = d(s), sdd_fd = d(sd);
    worst = std::max(worst, (sd_fd - mo0.sd).norm() / (1e-3 + mo0.sd.norm()));
    worst = std::max(worst, (sdd_fd - mo0.sdd).norm() / (1e-3 + mo0.sdd.norm()));
    // Distal plate: omega from dR/dt R^T, centre velocity and accelerations.
    const Mat3<double> Rd = (mo[0].pose.R - 8 * mo[1].pose.R + 8 * mo[2].pose.R - mo[3].pose.R) / (12 * h);
    const Mat3<double> W = Rd * mo0.pose.R.transpose();
    const Vec3<double> w_fd(W(2, 1), W(0, 2), W(1, 0));
    Vec3<double> c[4], w[4], cv[4];
    for (int j = 0; j < 4; ++j) { c[j] = mo[j].pose.centre; w[j] = mo[j].omega; cv[j] = mo[j].centre_vel; }
    const double sc = 1e-3 + mo0.omega.norm();
    worst_plate = std::max(worst_plate, (w_fd - mo0.omega).norm() / sc);
    worst_plate = std::max(worst_plate, (d(w) - mo0.omegad).norm() / (1e-3 + mo0.omegad.norm()));
    worst_plate = std::max(worst_plate, (d(c) - mo0.centre_vel).norm() / (1e-5 + mo0.centre_vel.norm()));
    worst_plate = std::max(worst_plate, (d(cv) - mo0.centre_acc).norm() / (1e-5 + mo0.centre_acc.norm()));
    EXPECT_NEAR(mo0.omega.dot(mo0.pose.normal), 0.0, 1e-12);  // no spin about the midplane normal
    // Inverse acceleration is the exact inverse.
    Vec3<double> back;
    joint_acceleration(mo0.pose, m.params().l, mo0.sd, mo0.sdd, st.thetad, back);
    EXPECT_LT((back - st.thetadd).norm(), 1e-10 * (1 + st.thetadd.norm()));
  }
  EXPECT_LT(worst, 1e-7);
  EXPECT_LT(worst_plate, 1e-7);
  std::printf("accelerations vs finite differences: s %.2e, plate %.2e relative\n", worst, worst_plate);
}

TEST(CarpalKinematics, ToolSpaceRatesRoundTrip) {
  const CarpalModel<double> m;
  CarpalSampler sampler(m, 17);
  for (int k = 0; k < 200; ++k) {
    const Vec3<double> x = sampler.tool(), xd = sampler.vector(1.0), xdd = sampler.vector(10.0);
    if (x(1) < 0.05) continue;
    // s rates by the formulas vs finite differences of N(alpha, beta).
    Vec3<double> sd, sdd;
    normal_rates_from_tool(x, xd, xdd, sd, sdd);
    const auto s_of = [&](double t) -> Vec3<double> {
      const Vec3<double> xt = x + xd * t + xdd * (t * t / 2);
      const Vec3<double> N = normal_from_pointing(xt(0), xt(1));
      return Vec3<double>(N.x(), N.y(), xt(2));
    };
    const double h = 1e-5;
    const Vec3<double> sd_fd = (s_of(-2 * h) - 8 * s_of(-h) + 8 * s_of(h) - s_of(2 * h)) / (12 * h);
    const Vec3<double> sdd_fd = (-s_of(2 * h) + 16 * s_of(h) - 30 * s_of(0) + 16 * s_of(-h) - s_of(-2 * h)) / (12 * h * h);
    EXPECT_LT((sd - sd_fd).norm(), 1e-9 * (1 + sd.norm()));
    EXPECT_LT((sdd - sdd_fd).norm(), 1e-4 * (1 + sdd.norm()));
    CarpalPose<double> P;
    ASSERT_EQ(inverse_kinematics(m, x, P), Status::Ok);
    Vec3<double> xd2, xdd2;
    ASSERT_EQ(tool_rates_from_normal(P, sd, sdd, xd2, xdd2), Status::Ok);
    EXPECT_LT((xd2 - xd).norm(), 1e-10 * (1 + xd.norm()));
    EXPECT_LT((xdd2 - xdd).norm(), 1e-9 * (1 + xdd.norm()));
    // Tool-space and joint-space motions describe the same thing.
    CarpalMotion<double> a, b;
    ASSERT_EQ(motion_from_tool(m, x, xd, xdd, a), Status::Ok);
    ASSERT_EQ(motion_from_joints(m, a.pose.theta, a.thetad, a.thetadd, b), Status::Ok);
    EXPECT_LT((a.sd - b.sd).norm(), 1e-12 * (1 + a.sd.norm()));
    EXPECT_LT((a.sdd - b.sdd).norm(), 1e-10 * (1 + a.sdd.norm()));
  }
  CarpalPose<double> vertical;
  ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0.3, 0.0, 0.04), vertical), Status::Ok);
  Vec3<double> xd, xdd;
  EXPECT_EQ(tool_rates_from_normal(vertical, Vec3<double>(0.1, 0, 0), Vec3<double>::Zero(), xd, xdd), Status::Singular);
  EXPECT_EQ(xd, Vec3<double>::Zero());
}

TEST(CarpalKinematics, FailuresAreReportedWithZeroedOutputs) {
  const CarpalModel<double> m;
  CarpalPose<double> P;
  Vec3<double> th(1, 2, 3);
  EXPECT_EQ(inverse_kinematics(m, Vec3<double>(0, 0, 0.08), th), Status::Unreachable);  // plunge beyond the legs
  EXPECT_EQ(th, Vec3<double>::Zero());
  EXPECT_EQ(inverse_kinematics_normal(m, Vec3<double>(1, 0, -0.1), 0.03, P), Status::Unreachable);  // tool flipped
  EXPECT_EQ(inverse_kinematics(m, Vec3<double>(0, NAN, 0.03), P), Status::NonFiniteInput);
  EXPECT_EQ(P.theta, Vec3<double>::Zero());
  EXPECT_EQ(forward_kinematics(m, Vec3<double>(INFINITY, 2, 2), P), Status::NonFiniteInput);
  // Every node on the base normal (b - l cos th = 0): no midplane.
  const double th0 = std::acos(0.03 / 0.07);
  EXPECT_EQ(forward_kinematics(m, Vec3<double>(th0, th0, th0), P), Status::Singular);
  EXPECT_EQ(P.theta, Vec3<double>::Zero());
  Mat3<double> J = Mat3<double>::Ones();
  EXPECT_EQ(jacobian(m, Vec3<double>(th0, th0, th0), J), Status::Singular);
  EXPECT_EQ(J, Mat3<double>::Zero());
}

TEST(CarpalKinematics, SingularityMeasureVanishesAtTheWorkspaceBoundary) {
  const CarpalModel<double> m;
  // Pushing the plunge out, the serial measure goes to zero where the inverse solution
  // ceases (a base leg reaches across the midplane: D = -lever = 0).
  double lo = 0.01, hi = 0.2;
  for (int it = 0; it < 60; ++it) {
    const double mid = (lo + hi) / 2;
    CarpalPose<double> P;
    (ok(inverse_kinematics(m, Vec3<double>(0.4, 0.6, mid), P)) ? lo : hi) = mid;
  }
  CarpalPose<double> edge, home;
  ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0.4, 0.6, lo), edge), Status::Ok);
  EXPECT_EQ(factorize(m, edge), Status::Singular);
  EXPECT_LT(edge.serial_measure, 1e-5);
  EXPECT_LT(singularity_measure(edge), 1e-5);
  // Tipping the midplane towards the base normal, the parallel measure vanishes (N_3 -> 0).
  CarpalPose<double> tipped;
  ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0.4, 3.14, 0.03), tipped), Status::Ok);
  Tolerances<double> tol;
  tol.min_parallel = 1e-2;
  EXPECT_EQ(factorize(m, tipped, tol), Status::Singular);
  EXPECT_LT(tipped.parallel_measure, 1e-2);
  double previous = 1.0;
  for (double beta = 1.0; beta < 3.14; beta += 0.1) {
    CarpalPose<double> P;
    ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0.4, beta, 0.03), P), Status::Ok);
    (void)factorize(m, P);
    EXPECT_LT(P.parallel_measure, previous * 1.05) << "beta " << beta;
    previous = P.parallel_measure;
  }
  ASSERT_EQ(inverse_kinematics(m, Vec3<double>(0.4, 0.0, 0.05), home), Status::Ok);
  EXPECT_EQ(factorize(m, home), Status::Ok);
  EXPECT_GT(singularity_measure(home), 0.1);
  EXPECT_LE(singularity_measure(home), 1.0);
}

TEST(CarpalKinematics, FloatAgreesWithDouble) {
  const CarpalModel<double> m;
  const CarpalModel<float> mf = m.cast<float>();
  CarpalSampler sampler(m, 19);
  for (int k = 0; k < 100; ++k) {
    const Vec3<double> x = sampler.tool();
    CarpalPose<double> P;
    CarpalPose<float> Pf, Ff;
    ASSERT_EQ(inverse_kinematics(m, x, P), Status::Ok);
    ASSERT_EQ(inverse_kinematics(mf, Vec3<float>(x.cast<float>()), Pf), Status::Ok);
    EXPECT_LT((Pf.theta.cast<double>() - P.theta).norm(), 2e-4);
    ASSERT_EQ(forward_kinematics(mf, Pf.theta, Ff), Status::Ok);
    EXPECT_LT((Ff.normal - Pf.normal).norm(), 2e-5f);
    EXPECT_LT(std::abs(Ff.plunge - Pf.plunge), 2e-6f);
  }
}
