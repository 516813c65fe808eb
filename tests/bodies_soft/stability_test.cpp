// Validation of the stable-time-step estimate (bodies/soft/stability.h).
//  * A single cube-corner (Kuhn) tetrahedron against the analytic CFL limit h / c_p with
//    c_p = sqrt(E (1 - nu) / ((1 + nu) (1 - 2 nu) rho)) and h = a / sqrt(2) (tolerance 1e-12 relative).
//  * Against the exact linear stability limit of the element: for explicit central differences /
//    symplectic Euler, dt_max = 2 / omega_max with omega_max^2 the largest eigenvalue of M^-1 K of the linear
//    tetrahedron (lumped mass rho V / 4 per node), assembled independently here (12x12). The step used must be
//    conservative (dt_stable <= dt_max) for regular, cube-corner, flat and needle-shaped tetrahedra; the element
//    eigenvalue bounds the assembled mesh's (Irons & Treharne 1971), so this carries over to whole meshes. The
//    plain CFL estimate is shown to exceed dt_max by up to 2x (analytic breathing mode of the regular
//    tetrahedron, tolerance 1e-9 relative).
// The sub-step arithmetic, the tendon capping and the input errors are unit tests: stability_substeps_test.cpp.
#include "bodies/soft/stability.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "tests/bodies_soft/test_models.h"

using Vec3 = Eigen::Vector3d;
using namespace ped::bodies::soft;
using soft_test::one_tet;

namespace {

/// 2 / omega_max of a linear elastic tetrahedron with lumped mass.
double exact_element_limit(const TetMesh& m, const TissueMaterial& mat) {
  const auto& X = m.nodes;
  Eigen::Matrix3d Dm;
  Dm << X[1] - X[0], X[2] - X[0], X[3] - X[0];
  const double V = Dm.determinant() / 6.0;
  const Eigen::Matrix3d G = Dm.inverse();  // rows: gradients of N1..N3
  Eigen::Matrix<double, 4, 3> grad;
  grad.row(1) = G.row(0);
  grad.row(2) = G.row(1);
  grad.row(3) = G.row(2);
  grad.row(0) = -(G.row(0) + G.row(1) + G.row(2));
  Eigen::Matrix<double, 6, 12> B = Eigen::Matrix<double, 6, 12>::Zero();
  for (int i = 0; i < 4; ++i) {
    const double gx = grad(i, 0), gy = grad(i, 1), gz = grad(i, 2);
    B(0, 3 * i) = gx;
    B(1, 3 * i + 1) = gy;
    B(2, 3 * i + 2) = gz;
    B(3, 3 * i) = gy;
    B(3, 3 * i + 1) = gx;
    B(4, 3 * i + 1) = gz;
    B(4, 3 * i + 2) = gy;
    B(5, 3 * i) = gz;
    B(5, 3 * i + 2) = gx;
  }
  const LameParameters l = mat.lame();
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.topLeftCorner<3, 3>().setConstant(l.lambda);
  for (int i = 0; i < 3; ++i) D(i, i) += 2 * l.mu;
  for (int i = 3; i < 6; ++i) D(i, i) = l.mu;
  const Eigen::Matrix<double, 12, 12> K = V * B.transpose() * D * B;
  const double m_node = mat.rho * V / 4.0;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 12, 12>> es(K / m_node);
  return 2.0 / std::sqrt(es.eigenvalues().maxCoeff());
}

const TissueMaterial kMuscle{"belly", 22350.0, 0.49, 1060.0};

}  // namespace

TEST(StableStep, CubeTetrahedronMatchesTheAnalyticCfl) {
  const double a = 0.01;
  const TetMesh m = one_tet(Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, a, 0), Vec3(a, a, a));
  const double E = kMuscle.E, nu = kMuscle.nu, rho = kMuscle.rho;
  const double cp = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  const StableStep s = stable_step(m, kMuscle, 0.9);
  EXPECT_NEAR(s.h_min, a / std::sqrt(2.0), 1e-15);
  EXPECT_EQ(s.tet, 0);
  EXPECT_NEAR(s.wave_speed, cp, 1e-12 * cp);
  EXPECT_NEAR(s.dt_cfl, a / std::sqrt(2.0) / cp, 1e-12 * s.dt_cfl);  // 7.07 mm / 19.0 m/s = 3.72e-4 s
  // The element limit (independent 12x12 assembly here) is the smaller one and sets the step.
  EXPECT_NEAR(s.dt_element, exact_element_limit(m, kMuscle), 1e-9 * s.dt_element);
  EXPECT_NEAR(s.dt_crit, s.dt_element, 0.0);
  EXPECT_NEAR(s.dt_stable, 0.9 * s.dt_crit, 1e-18);
  EXPECT_EQ(s.substeps(1e-4), 1);
  EXPECT_EQ(s.substeps(1e-3), static_cast<int>(std::ceil(1e-3 / s.dt_stable)));
}

TEST(StableStep, RegularTetrahedronBreathingModeAnalytic) {
  // Regular tetrahedron, edge L: the breathing mode (uniform dilatation) has omega^2 = 24 K / (rho L^2), the
  // highest mode for a nearly incompressible solid, so dt = 2 / omega = L sqrt(rho / (6 K)); the CFL estimate
  // sqrt(2/3) L / c_p exceeds it by sqrt(2/3) sqrt(6 K / (lambda + 2 mu)) = 1.97 at nu = 0.49.
  const double s8 = std::sqrt(8.0), L = 0.02;
  const double a = L / s8;
  const TetMesh m = one_tet(Vec3(1, 1, 1) * a, Vec3(-1, 1, -1) * a, Vec3(1, -1, -1) * a, Vec3(-1, -1, 1) * a);
  const LameParameters l = kMuscle.lame();
  const double K = l.lambda + 2.0 * l.mu / 3.0;
  const StableStep s = stable_step(m, kMuscle, 1.0);
  EXPECT_NEAR(s.dt_element, L * std::sqrt(kMuscle.rho / (6 * K)), 1e-9 * s.dt_element);
  EXPECT_NEAR(s.dt_cfl / s.dt_element, std::sqrt(2.0 / 3.0) * std::sqrt(6 * K / (l.lambda + 2 * l.mu)), 1e-9);
  EXPECT_NEAR(s.dt_cfl / s.dt_element, 1.97, 0.01);
}

TEST(StableStep, StepIsConservativeAgainstTheElementEigenvalue) {
  struct Shape {
    const char* name;
    TetMesh m;
  };
  const double a = 0.01;
  const Shape shapes[] = {
      {"regular", one_tet(Vec3(1, 1, 1) * a, Vec3(-1, 1, -1) * a, Vec3(1, -1, -1) * a, Vec3(-1, -1, 1) * a)},
      {"cube corner", one_tet(Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(a, a, 0), Vec3(a, a, a))},
      {"flat", one_tet(Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(0, a, 0), Vec3(0.3 * a, 0.3 * a, 0.05 * a))},
      {"needle", one_tet(Vec3(0, 0, 0), Vec3(0.1 * a, 0, 0), Vec3(0, 0.1 * a, 0), Vec3(0.02 * a, 0.02 * a, 2 * a))},
  };
  for (const TissueMaterial& mat : {kMuscle, TissueMaterial{"tendon", 1.2e9, 0.45, 1220.0},
                                    TissueMaterial{"compressible", 1e5, 0.0, 1000.0}}) {
    for (const auto& sh : shapes) {
      const double exact = exact_element_limit(sh.m, mat);
      const StableStep s = stable_step(sh.m, mat, 0.9);
      EXPECT_NEAR(s.dt_element, exact, 1e-9 * exact) << sh.name << " " << mat.name;
      EXPECT_LE(s.dt_stable, exact) << sh.name << " " << mat.name;
      // The plain CFL estimate is optimistic for tetrahedra, by at most a factor 2 on these shapes.
      EXPECT_GE(s.dt_cfl, exact) << sh.name << " " << mat.name;
      EXPECT_LE(s.dt_cfl, 2.0 * exact) << sh.name << " " << mat.name;
    }
  }
}
