#include "washer_model.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>
#include <numbers>

namespace washer {
namespace {

using Eigen::Matrix3d;
using Eigen::MatrixXd;
using Eigen::Vector3d;

// splitmix64 (Steele, Lea & Flood 2014): a documented generator, so the mode shapes are the
// same on every machine and standard library.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  // Uniform in [-1, 1).
  double uniform() {
    std::uint64_t z = (state_ += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    z ^= z >> 31;
    return 2.0 * static_cast<double>(z >> 11) * 0x1.0p-53 - 1.0;
  }

 private:
  std::uint64_t state_;
};

Matrix3d cross_matrix(const Vector3d& r) {
  Matrix3d m;
  m << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  return m;
}

// Layout of the generalized coordinates Q = [tub (6); cabinet (6); flexible modes (n_f)].
constexpr Eigen::Index kTub = 0, kCabinet = 6, kFlexible = 12;

struct Geometry {
  Vector3d tub_centre{0.0, 0.0, 0.0};
  Vector3d cabinet_centre{0.0, 0.0, -0.05};
  // Springs: [left, right] attachment on the cabinet top and on the tub top.
  Vector3d spring_cabinet[2] = {{-0.22, 0.0, 0.42}, {0.22, 0.0, 0.42}};
  Vector3d spring_tub[2] = {{-0.18, 0.0, 0.20}, {0.18, 0.0, 0.20}};
  // Damper struts: tub bottom to cabinet floor.
  Vector3d strut_tub[2] = {{-0.12, 0.05, -0.20}, {0.12, 0.05, -0.20}};
  Vector3d strut_cabinet[2] = {{-0.20, 0.05, -0.40}, {0.20, 0.05, -0.40}};
  // Door bellows: a bushing (isotropic stiffness between coincident points, so that a rigid
  // rotation of the whole machine does not strain it) at the tub's mouth.
  Vector3d bellows{0.0, -0.28, 0.05};
  Vector3d feet[4] = {
      {-0.27, -0.27, -0.42}, {0.27, -0.27, -0.42}, {-0.27, 0.27, -0.42}, {0.27, 0.27, -0.42}};
};

// Displacement of a point of the tub: u = t + θ × r = [I, −[r]×] q_t.
MatrixXd tub_point(const Geometry& g, const Vector3d& point, Eigen::Index n) {
  MatrixXd G = MatrixXd::Zero(3, n);
  G.block<3, 3>(0, kTub) = Matrix3d::Identity();
  G.block<3, 3>(0, kTub + 3) = -cross_matrix(point - g.tub_centre);
  return G;
}

// Displacement of a cabinet attachment point: rigid motion plus the flexible modes' shapes Φ_p.
MatrixXd cabinet_point(const Geometry& g, const Vector3d& point, const MatrixXd& phi,
                       Eigen::Index n) {
  MatrixXd G = MatrixXd::Zero(3, n);
  G.block<3, 3>(0, kCabinet) = Matrix3d::Identity();
  G.block<3, 3>(0, kCabinet + 3) = -cross_matrix(point - g.cabinet_centre);
  G.block(0, kFlexible, 3, phi.cols()) = phi;
  return G;
}

// Rotational stiffness of a preload force F acting at body point r (see the springs below).
Matrix3d load_stiffness(const Vector3d& force, const Vector3d& r) {
  return force.dot(r) * Matrix3d::Identity() -
         0.5 * (force * r.transpose() + r * force.transpose());
}

}  // namespace

StateSpaceModel build_washer_model(const Parameters& p, Variant variant) {
  const Geometry g;
  const Eigen::Index nf = p.flexible_modes;
  const Eigen::Index n = kFlexible + nf;

  // Mode shapes at the four cabinet attachment points (2 spring tops, 2 strut feet), 12 x n_f;
  // higher modes move the attachment points less, as panel modes do.
  SplitMix64 random(p.seed);
  MatrixXd phi(12, nf);
  for (Eigen::Index j = 0; j < nf; ++j) {
    const double size = p.mode_shape_scale / std::sqrt(1.0 + static_cast<double>(j) / 8.0);
    for (Eigen::Index i = 0; i < 12; ++i)
      phi(i, j) = size * random.uniform();
  }
  auto phi_at = [&](int point) { return MatrixXd(phi.middleRows(3 * point, 3)); };

  MatrixXd M = MatrixXd::Zero(n, n), K = MatrixXd::Zero(n, n), C = MatrixXd::Zero(n, n);
  M.block<3, 3>(kTub, kTub) = p.tub_mass * Matrix3d::Identity();
  M.block<3, 3>(kTub + 3, kTub + 3) = p.tub_inertia.asDiagonal();
  M.block<3, 3>(kCabinet, kCabinet) = p.cabinet_mass * Matrix3d::Identity();
  M.block<3, 3>(kCabinet + 3, kCabinet + 3) = p.cabinet_inertia.asDiagonal();
  for (Eigen::Index j = 0; j < nf; ++j) {
    const double ratio = nf > 1 ? static_cast<double>(j) / static_cast<double>(nf - 1) : 0.0;
    const double w = 2.0 * std::numbers::pi * p.first_flexible_hz *
                     std::pow(p.last_flexible_hz / p.first_flexible_hz, ratio);
    M(kFlexible + j, kFlexible + j) = 1.0;  // mass-normalized modes
    K(kFlexible + j, kFlexible + j) = w * w;
    C(kFlexible + j, kFlexible + j) = 2.0 * p.flexible_damping * w;
  }

  // Springs, preloaded: in equilibrium their vertical components carry the tub's weight.
  double vertical_sum = 0.0;
  Vector3d axes[2];
  double lengths[2];
  for (int s = 0; s < 2; ++s) {
    const Vector3d d = g.spring_cabinet[s] - g.spring_tub[s];
    lengths[s] = d.norm();
    axes[s] = d / lengths[s];
    vertical_sum += axes[s].z();
  }
  // Free-floating: a free-free model (as for a modal-test or drop-test configuration), so there
  // is no weight to carry and no preload; otherwise the whole machine would not be in
  // equilibrium and its rigid-body modes would not be exactly at zero.
  const double tension = variant == Variant::kFeet ? p.tub_mass * p.gravity / vertical_sum : 0.0;
  for (int s = 0; s < 2; ++s) {
    const MatrixXd D =
        cabinet_point(g, g.spring_cabinet[s], phi_at(s), n) - tub_point(g, g.spring_tub[s], n);
    const Matrix3d axial = axes[s] * axes[s].transpose();
    const Matrix3d element =
        p.spring_stiffness * axial + tension / lengths[s] * (Matrix3d::Identity() - axial);
    K += D.transpose() * element * D;
    C += D.transpose() * (p.spring_damping * axial) * D;
    // The preload also acts on each body's rotation: a force F held at a body point r (from the
    // centre of mass) has the second-order potential −F·(θ×(θ×r))/2, i.e. the rotational
    // stiffness (F·r) I − (F rᵀ + r Fᵀ)/2. Without it the tub would have no pendulum stiffness
    // about the line through its two spring points.
    const Vector3d force_on_tub = tension * axes[s];
    K.block<3, 3>(kTub + 3, kTub + 3) +=
        load_stiffness(force_on_tub, g.spring_tub[s] - g.tub_centre);
    K.block<3, 3>(kCabinet + 3, kCabinet + 3) +=
        load_stiffness(-force_on_tub, g.spring_cabinet[s] - g.cabinet_centre);
  }

  // Door bellows: the rubber gasket joining the tub's mouth to the cabinet's front panel.
  {
    const MatrixXd D =
        cabinet_point(g, g.bellows, MatrixXd::Zero(3, nf), n) - tub_point(g, g.bellows, n);
    K += D.transpose() * (p.bellows_stiffness * Matrix3d::Identity()) * D;
    C += D.transpose() * (p.bellows_damping * Matrix3d::Identity()) * D;
  }

  if (variant == Variant::kFeet) {
    const Vector3d stiffness{p.foot_lateral_stiffness, p.foot_lateral_stiffness,
                             p.foot_vertical_stiffness};
    for (const Vector3d& foot : g.feet) {
      // Feet are at the cabinet's rigid base: the flexible modes do not move them.
      const MatrixXd D = cabinet_point(g, foot, MatrixXd::Zero(3, nf), n);
      K += D.transpose() * stiffness.asDiagonal() * D;
      C += D.transpose() * (p.foot_damping * Matrix3d::Identity()) * D;
    }
  }

  // Struts: inputs are their tensions T (pulling the ends together), outputs their elongations.
  MatrixXd S = MatrixXd::Zero(n, 2), elongation = MatrixXd::Zero(2, n);
  for (int s = 0; s < 2; ++s) {
    const MatrixXd D =
        cabinet_point(g, g.strut_cabinet[s], phi_at(2 + s), n) - tub_point(g, g.strut_tub[s], n);
    const Vector3d e = (g.strut_cabinet[s] - g.strut_tub[s]).normalized();
    elongation.row(s) = e.transpose() * D;
    S.col(s) = -D.transpose() * e;
  }

  const MatrixXd Minv = M.inverse();  // block diagonal with diagonal blocks: exact to round-off
  StateSpaceModel model;
  model.A = MatrixXd::Zero(2 * n, 2 * n);
  model.A.topRightCorner(n, n) = MatrixXd::Identity(n, n);
  model.A.bottomLeftCorner(n, n) = -Minv * K;
  model.A.bottomRightCorner(n, n) = -Minv * C;
  model.B = MatrixXd::Zero(2 * n, 2);
  model.B.bottomRows(n) = Minv * S;
  model.C = MatrixXd::Zero(4, 2 * n);
  model.C.topLeftCorner(2, n) = elongation;
  model.C.bottomRightCorner(2, n) = elongation;
  model.D = MatrixXd::Zero(4, 2);
  model.input_names = {"strut_left_tension", "strut_right_tension"};
  model.output_names = {"strut_left_elongation", "strut_right_elongation", "strut_left_rate",
                        "strut_right_rate"};
  return model;
}

}  // namespace washer
