#include "bodies/passive.h"

#include <cmath>

namespace ped::bodies {

namespace {

double stops_load(const LimitStops& s, double q) {
  auto one_side = [&](double d, double k) {  // d > 0: penetration beyond the limit
    const double w = s.transition;
    if (d <= 0.0) return 0.0;
    if (w > 0.0 && d < w) return k * d * d / (2.0 * w);
    return k * (d - 0.5 * w);
  };
  if (q > s.hi) return -one_side(q - s.hi, s.k_hi);
  if (q < s.lo) return one_side(s.lo - q, s.k_lo);
  return 0.0;
}

double stops_slope(const LimitStops& s, double q) {
  auto one_side = [&](double d, double k) {
    const double w = s.transition;
    if (d <= 0.0) return 0.0;
    if (w > 0.0 && d < w) return k * d / w;
    return k;
  };
  if (q > s.hi) return -one_side(q - s.hi, s.k_hi);
  if (q < s.lo) return -one_side(s.lo - q, s.k_lo);
  return 0.0;
}

/// Engagement x >= 0 of the progressive stop that q is beyond (0 inside the onsets); `side` +1 upper, -1 lower.
double progressive_x(const ProgressiveStops& s, double q, int& side) {
  side = 0;
  if (q > s.hi_onset) return side = 1, (q - s.hi_onset) / (s.hi_rom - s.hi_onset);
  if (q < s.lo_onset) return side = -1, (s.lo_onset - q) / (s.lo_onset - s.lo_rom);
  return 0.0;
}

double progressive_load(const ProgressiveStops& s, double q) {
  int side = 0;
  const double x = progressive_x(s, q, side);
  if (side == 0) return 0.0;
  const double m = side > 0 ? s.m_hi : s.m_lo, n = s.exponent;
  const double mag = x <= 1.0 ? m * std::pow(x, n) : m * (1.0 + n * (x - 1.0));
  return -side * mag;
}

double progressive_slope(const ProgressiveStops& s, double q) {
  int side = 0;
  const double x = progressive_x(s, q, side);
  if (side == 0) return 0.0;
  const double m = side > 0 ? s.m_hi : s.m_lo, n = s.exponent;
  const double span = side > 0 ? s.hi_rom - s.hi_onset : s.lo_onset - s.lo_rom;
  return -m * n * std::pow(std::min(x, 1.0), n - 1.0) / span;  // d tau / d q (d x / d q = side / span)
}

}  // namespace

double passive_elastic(const PassiveLaw& law, double q) {
  double tau = 0.0;
  if (law.has_double_exponential) {
    const DoubleExponential& e = law.double_exponential;
    const double qa = e.sign * q;
    tau += e.sign * (e.k1 * std::exp(e.k2 * (qa - e.theta2)) + e.k3 * std::exp(e.k4 * (qa - e.theta1)));
  }
  if (law.has_power) {
    const PowerSpring& p = law.power;
    const double d = q - p.q0;
    tau -= p.k_lin * d;
    if (p.m_ref > 0.0 && d != 0.0) tau -= std::copysign(p.m_ref * std::pow(std::abs(d) / p.q_ref, p.exponent), d);
  }
  if (law.has_stops) tau += stops_load(law.stops, q);
  if (law.has_progressive_stops) tau += progressive_load(law.progressive_stops, q);
  return tau;
}

double passive_damping(const PassiveLaw& law, double q) {
  double d = law.damping;
  if (law.has_progressive_stops) {
    int side = 0;
    d += law.progressive_stops.damping * std::min(progressive_x(law.progressive_stops, q, side), 1.0);
  }
  return d;
}

double passive_load(const PassiveLaw& law, double q, double qdot) {
  return passive_elastic(law, q) - passive_damping(law, q) * qdot;
}

double passive_stiffness(const PassiveLaw& law, double q) {
  double k = 0.0;  // d tau / d q (negative for a restoring spring)
  if (law.has_double_exponential) {
    const DoubleExponential& e = law.double_exponential;
    const double qa = e.sign * q;
    // d/dq [sign * f(sign q)] = sign^2 f'(qa) = f'(qa)
    k += e.k1 * e.k2 * std::exp(e.k2 * (qa - e.theta2)) + e.k3 * e.k4 * std::exp(e.k4 * (qa - e.theta1));
  }
  if (law.has_power) {
    const PowerSpring& p = law.power;
    const double d = std::abs(q - p.q0);
    k -= p.k_lin;
    if (p.m_ref > 0.0) {
      if (p.exponent == 1.0)
        k -= p.m_ref / p.q_ref;
      else if (d > 0.0)
        k -= p.m_ref * p.exponent * std::pow(d / p.q_ref, p.exponent - 1.0) / p.q_ref;
    }
  }
  if (law.has_stops) k += stops_slope(law.stops, q);
  if (law.has_progressive_stops) k += progressive_slope(law.progressive_stops, q);
  return k;
}

}  // namespace ped::bodies
