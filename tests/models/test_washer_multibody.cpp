// Physical invariants of the generated multi-DOF washer (models/washer_multibody), independent of
// how the generator assembles it.
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <numbers>

#include "washer_model.hpp"

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A rigid motion of the whole machine (translation t, small rotation θ about the origin) in the
// generator's coordinates [tub (t, θ); cabinet (t, θ); flexible modes; velocities].
VectorXd rigid_motion(const Eigen::Vector3d& t, const Eigen::Vector3d& theta, Eigen::Index n) {
  const Eigen::Vector3d tub_centre{0.0, 0.0, 0.0}, cabinet_centre{0.0, 0.0, -0.05};
  VectorXd x = VectorXd::Zero(2 * n);
  x.segment<3>(0) = t + theta.cross(tub_centre);
  x.segment<3>(3) = theta;
  x.segment<3>(6) = t + theta.cross(cabinet_centre);
  x.segment<3>(9) = theta;
  return x;
}

}  // namespace

TEST_CASE("free-floating washer: every rigid motion of the whole machine is an equilibrium") {
  washer::Parameters p;
  p.flexible_modes = 10;
  const auto model = washer::build_washer_model(p, washer::Variant::kFreeFloating);
  const Eigen::Index n = model.A.rows() / 2;
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::Vector3d unit = Eigen::Vector3d::Zero();
    unit(axis) = 1.0;
    // A x = 0: no force arises from a rigid translation or rotation, and the struts do not
    // stretch (C x = 0).
    const VectorXd translation = rigid_motion(unit, Eigen::Vector3d::Zero(), n);
    const VectorXd rotation = rigid_motion(Eigen::Vector3d::Zero(), unit, n);
    CHECK((model.A * translation).norm() <= 1e-9 * model.A.norm());
    CHECK((model.A * rotation).norm() <= 1e-9 * model.A.norm());
    CHECK((model.C * translation).norm() <= 1e-12);
    CHECK((model.C * rotation).norm() <= 1e-12);
  }
}

TEST_CASE("washer on its feet: stable, and the strut compliance is symmetric and negative") {
  washer::Parameters p;
  p.flexible_modes = 16;
  const auto model = washer::build_washer_model(p, washer::Variant::kFeet);
  const Eigen::EigenSolver<MatrixXd> eig(model.A, false);
  CHECK(eig.eigenvalues().real().maxCoeff() < 0.0);
  // Static gain from strut tensions to strut elongations: collocated, so Maxwell–Betti
  // reciprocity makes it symmetric, and tension shortens a strut, so it is negative definite.
  const MatrixXd gain = -model.C.topRows(2) * model.A.partialPivLu().solve(model.B);
  CHECK((gain - gain.transpose()).norm() <= 1e-9 * gain.norm());
  const Eigen::SelfAdjointEigenSolver<MatrixXd> compliance(0.5 * (gain + gain.transpose()));
  CHECK(compliance.eigenvalues().maxCoeff() < 0.0);
  // The rates are the time derivatives of the elongations: C_rate = C_elong shifted by n.
  const Eigen::Index n = model.A.rows() / 2;
  CHECK(model.C.block(2, n, 2, n) == model.C.block(0, 0, 2, n));
}

TEST_CASE("washer on its feet: the tub's lowest modes lie in the suspension band") {
  const auto model = washer::build_washer_model({}, washer::Variant::kFeet);
  const Eigen::EigenSolver<MatrixXd> eig(model.A, false);
  double lowest_hz = 1e9;
  for (const auto& lambda : eig.eigenvalues())
    lowest_hz = std::min(lowest_hz, std::abs(lambda) / (2 * std::numbers::pi));
  // A front-loader's tub hangs at about 1–5 Hz so that the spin speed (up to ~20 Hz) is far above.
  CHECK(lowest_hz > 0.5);
  CHECK(lowest_hz < 5.0);
  CHECK(model.A.rows() >= 100);
  CHECK(model.A.rows() <= 300);
}
