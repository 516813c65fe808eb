// Passive joint laws of the body model: generalised force on one joint coordinate from its value and
// rate (backend-independent; the assembly applies the result through the engine interface).
//
// A law is the sum of the terms that are present (all optional):
//   double exponential (Anderson & Pandy 1999, coefficients as in the KU Leuven PassiveMomentsData.m,
//   anatomy-am50.md §1.7a), written for the gait2392 sign convention q_ap = sign * q:
//       tau_ap = k1 exp(k2 (q_ap - theta2)) + k3 exp(k4 (q_ap - theta1)),    tau = sign * tau_ap
//   power (linear + odd power, the form of the KU Leuven knee/translation stops, anatomy-am50.md §1.7a):
//       tau = -k_lin (q - q0) - m_ref sgn(q - q0) |(q - q0) / q_ref|^n
//   stops (one-sided limit springs in the manner of OpenSim CoordinateLimitForce, anatomy-am50.md §1.7c;
//   C1: quadratic over the transition width w, then linear with slope k):
//       d = q - hi > 0:  tau = -k d^2 / (2 w)  (d < w),  -k (d - w/2)  (d >= w);  mirror image below lo
//   progressive stops (compliant stops that stiffen up to the impact range of motion and absorb energy; the
//   neck, data/bodies/am50/joints.yaml): beyond the onset on, with x = (q - on) / (rom - on) > 0 on the upper
//   side (mirror image below the lower onset),
//       elastic  tau = -M_rom x^n  (x <= 1),  -M_rom (1 + n (x - 1))  (x > 1: linear with the slope at the range)
//       damping  tau = -c_stop min(x, 1) qdot  (engaged in proportion to x up to the range, full beyond it)
//   with n > 1, so that moment, stiffness and damping are continuous at the onset (C1 elastic part);
//   M_rom is the moment at the range of motion rom, c_stop the damping of the engaged stop;
//   damping:  tau = -d qdot
// Units: rotations q [rad], tau [N·m], k [N·m/rad], d [N·m·s/rad]; translations q [m], tau = force [N],
// k [N/m], d [N·s/m]. All parameters in SI; files carry degrees/mm in the key names.
#pragma once

namespace ped::bodies {

/// Anderson & Pandy (1999) double-exponential passive moment (anatomy-am50.md §1.7a).
struct DoubleExponential {
  double k1 = 0.0;      ///< [N·m]
  double k2 = 0.0;      ///< [1/rad]
  double k3 = 0.0;      ///< [N·m]
  double k4 = 0.0;      ///< [1/rad]
  double theta1 = 0.0;  ///< [rad], lower-limit reference angle (gait2392 sign)
  double theta2 = 0.0;  ///< [rad], upper-limit reference angle (gait2392 sign)
  double sign = 1.0;    ///< q_gait2392 = sign * q (e.g. -1 for a positive-flexion knee)
};

/// Linear plus odd-power spring about q0.
struct PowerSpring {
  double q0 = 0.0;        ///< neutral value [rad | m]
  double k_lin = 0.0;     ///< linear stiffness [N·m/rad | N/m], >= 0
  double m_ref = 0.0;     ///< reference load at |q - q0| = q_ref [N·m | N], >= 0
  double q_ref = 1.0;     ///< reference deflection [rad | m], > 0
  double exponent = 1.0;  ///< power n, >= 1
};

/// One-sided limit springs beyond [lo, hi].
struct LimitStops {
  double lo = 0.0;          ///< [rad | m]
  double hi = 0.0;          ///< [rad | m], > lo
  double k_lo = 0.0;        ///< slope beyond lo [N·m/rad | N/m]
  double k_hi = 0.0;        ///< slope beyond hi [N·m/rad | N/m]
  double transition = 0.0;  ///< quadratic onset width w [rad | m], >= 0
};

/// Compliant stops beyond [lo_onset, hi_onset] that stiffen as a power up to the range of motion [lo_rom, hi_rom]
/// (moment m_lo / m_hi there), linear beyond it, with a damping engaged with the stop.
struct ProgressiveStops {
  double lo_onset = 0.0, hi_onset = 0.0;  ///< [rad | m], lo_onset < hi_onset
  double lo_rom = 0.0, hi_rom = 0.0;      ///< [rad | m], lo_rom < lo_onset, hi_rom > hi_onset
  double m_lo = 0.0, m_hi = 0.0;          ///< load magnitude at the range of motion [N·m | N], >= 0
  double exponent = 2.0;                  ///< n, > 1
  double damping = 0.0;                   ///< c_stop of the fully engaged stop [N·m·s/rad | N·s/m], >= 0
};

/// A passive law on one joint coordinate (terms present when their flag is set).
struct PassiveLaw {
  bool has_double_exponential = false;
  DoubleExponential double_exponential;
  bool has_power = false;
  PowerSpring power;
  bool has_stops = false;
  LimitStops stops;
  bool has_progressive_stops = false;
  ProgressiveStops progressive_stops;
  double damping = 0.0;  ///< d [N·m·s/rad | N·s/m], >= 0
};

/// Elastic part of the law at q (no damping).
double passive_elastic(const PassiveLaw& law, double q);
/// Full law: elastic part at q plus damping -d qdot.
double passive_load(const PassiveLaw& law, double q, double qdot);
/// d(elastic)/dq at q (analytic), used for stability estimates of explicit application.
double passive_stiffness(const PassiveLaw& law, double q);
/// Damping coefficient at q: d plus the engaged part of the progressive stops' c_stop [N·m·s/rad | N·s/m].
double passive_damping(const PassiveLaw& law, double q);

}  // namespace ped::bodies
