// Unit tests of bodies/passive: the law terms, and every joint's law in the model equals the law written in
// data/bodies/am50/joints.yaml (coefficients re-read here with yaml-cpp and evaluated independently).
#include "bodies/passive.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "bodies/load.h"
#include "engine/core/units.h"

namespace ped::bodies {
namespace {

using units::deg;
using units::mm;

TEST(PassiveTest, DoubleExponentialIsAndersonPandy) {
  PassiveLaw law;
  law.has_double_exponential = true;
  law.double_exponential = {-6.09, 33.94, 11.03, -11.33, -2.4, 0.13, -1.0};  // knee, positive flexion
  // tau(q) = sign * (k1 e^{k2 (sign q - th2)} + k3 e^{k4 (sign q - th1)}); values of anatomy-am50.md §1.7a for
  // the gait2392 knee angle q_ap = -q: tau_ap(0) = -0.07 N·m, tau_ap(0.13) = -6.1 N·m.
  EXPECT_NEAR(-passive_elastic(law, 0.0), -0.07, 0.005);
  EXPECT_NEAR(-passive_elastic(law, -0.13), -6.09 + 11.03 * std::exp(-11.33 * 2.53), 1e-9);
  EXPECT_NEAR(-passive_elastic(law, 2.4), -6.09 * std::exp(33.94 * (-2.53)) + 11.03, 1e-9);
}

TEST(PassiveTest, PowerSpringAndDamping) {
  PassiveLaw law;
  law.has_power = true;
  law.power = {0.1, 100.0, 134.0, 16.0 * deg, 2.0};
  law.damping = 2.0;
  const double q = 0.1 + 8.0 * deg;
  EXPECT_NEAR(passive_load(law, q, 0.5), -100.0 * 8.0 * deg - 134.0 * 0.25 - 1.0, 1e-9);
  EXPECT_NEAR(passive_load(law, 0.1 - 8.0 * deg, 0.0), 100.0 * 8.0 * deg + 134.0 * 0.25, 1e-9);  // odd
}

TEST(PassiveTest, StopsAreC1AndOneSided) {
  PassiveLaw law;
  law.has_stops = true;
  law.stops = {-0.5, 0.4, 30.0, 20.0, 0.1};
  EXPECT_EQ(passive_elastic(law, 0.0), 0.0);
  EXPECT_EQ(passive_elastic(law, 0.4), 0.0);
  // Quadratic onset, then linear with slope k; continuous value and slope at the transition.
  EXPECT_NEAR(passive_elastic(law, 0.45), -20.0 * 0.05 * 0.05 / 0.2, 1e-12);
  EXPECT_NEAR(passive_elastic(law, 0.6), -20.0 * (0.2 - 0.05), 1e-12);
  const double e = 1e-7;
  EXPECT_NEAR(passive_elastic(law, 0.5 - e), passive_elastic(law, 0.5 + e), 1e-5);
  EXPECT_NEAR(passive_stiffness(law, 0.5 - e), passive_stiffness(law, 0.5 + e), 1e-4);
  EXPECT_NEAR(passive_elastic(law, -0.7), 30.0 * (0.2 - 0.05), 1e-12);
}

TEST(PassiveTest, StiffnessIsTheDerivative) {
  PassiveLaw law;
  law.has_double_exponential = true;
  law.double_exponential = {-2.44, 5.05, 1.51, -21.88, -0.6981, 1.81, 1.0};
  law.has_power = true;
  law.power = {0.0, 10.0, 30.0, 7.5 * deg, 5.0};
  law.has_stops = true;
  law.stops = {-0.3, 0.3, 5.0, 7.0, 0.05};
  for (double q : {-0.6, -0.31, -0.1, 0.0, 0.2, 0.33, 0.8}) {
    const double h = 1e-6;
    const double num = (passive_elastic(law, q + h) - passive_elastic(law, q - h)) / (2 * h);
    EXPECT_NEAR(passive_stiffness(law, q), num, 1e-4 * (1 + std::abs(num))) << "q = " << q;
  }
}

/// Onsets -0.3 / 0.25 rad, ranges of motion -0.9 / 0.7 rad, moments there 60 / 100 N·m, n = 3, c_stop 3 N·m·s/rad.
ProgressiveStops neck_like() { return {-0.3, 0.25, -0.9, 0.7, 60.0, 100.0, 3.0, 3.0}; }

TEST(PassiveTest, ProgressiveStopsStiffenUpToTheRangeOfMotion) {
  PassiveLaw law;
  law.has_progressive_stops = true;
  law.progressive_stops = neck_like();
  EXPECT_EQ(passive_elastic(law, 0.0), 0.0);
  EXPECT_EQ(passive_elastic(law, 0.25), 0.0);
  EXPECT_EQ(passive_damping(law, 0.1), 0.0);
  // x = (q - 0.25) / 0.45: tau = -100 x^3 up to the range, then linear with the slope 3 * 100 / 0.45 there.
  EXPECT_NEAR(passive_elastic(law, 0.25 + 0.5 * 0.45), -100.0 * 0.125, 1e-12);
  EXPECT_NEAR(passive_elastic(law, 0.7), -100.0, 1e-12);
  EXPECT_NEAR(passive_elastic(law, 0.8), -100.0 - 300.0 / 0.45 * 0.1, 1e-9);
  EXPECT_NEAR(passive_elastic(law, -0.9), 60.0, 1e-12);  // the lower side with its own moment
  // Stiffening: |d tau / d q| grows monotonically from the onset to the range of motion, then stays.
  double k_prev = 0.0;
  for (double q = 0.26; q <= 0.7; q += 0.01) {
    const double k = -passive_stiffness(law, q);
    EXPECT_GT(k, k_prev) << "q = " << q;
    k_prev = k;
  }
  EXPECT_NEAR(-passive_stiffness(law, 0.9), 300.0 / 0.45, 1e-9);
  // Damping engaged with the stop: half at x = 0.5, full beyond the range.
  EXPECT_NEAR(passive_damping(law, 0.25 + 0.5 * 0.45), 1.5, 1e-12);
  EXPECT_NEAR(passive_damping(law, 1.0), 3.0, 1e-12);
  EXPECT_NEAR(passive_load(law, 1.0, 2.0), passive_elastic(law, 1.0) - 6.0, 1e-12);
}

TEST(PassiveTest, ProgressiveStopsAreContinuous) {
  PassiveLaw law;
  law.has_progressive_stops = true;
  law.progressive_stops = neck_like();
  const double e = 1e-7;
  for (double q : {-0.9, -0.3, 0.25, 0.7}) {  // onsets (C1) and ranges of motion (C1: value and slope)
    EXPECT_NEAR(passive_elastic(law, q - e), passive_elastic(law, q + e), 1e-3) << "q = " << q;  // slope * 2e-7 rad
    EXPECT_NEAR(passive_stiffness(law, q - e), passive_stiffness(law, q + e), 1e-3) << "q = " << q;
    EXPECT_NEAR(passive_damping(law, q - e), passive_damping(law, q + e), 1e-5) << "q = " << q;
  }
  for (double q : {-1.2, -0.95, -0.6, -0.31, 0.3, 0.5, 0.71, 1.1}) {  // the analytic slope is the derivative
    const double h = 1e-6;
    const double num = (passive_elastic(law, q + h) - passive_elastic(law, q - h)) / (2 * h);
    EXPECT_NEAR(passive_stiffness(law, q), num, 1e-4 * (1 + std::abs(num))) << "q = " << q;
  }
}

TEST(PassiveTest, ProgressiveStopsStoreAndAbsorbEnergy) {
  PassiveLaw law;
  law.has_progressive_stops = true;
  law.progressive_stops = neck_like();
  // Elastic energy from the onset to the range of motion: integral of M x^n over the span = M span / (n + 1).
  const int N = 200000;
  double stored = 0.0;
  for (int i = 0; i < N; ++i) {
    const double q = 0.25 + (i + 0.5) * 0.45 / N;
    stored -= passive_elastic(law, q) * 0.45 / N;
  }
  EXPECT_NEAR(stored, 100.0 * 0.45 / 4.0, 1e-6);
  // One cycle q = A sin(w t) through both stops: the elastic part gives back what it took (net work 0), the
  // damping absorbs  integral c_stop min(x, 1) qdot^2 dt > 0.
  const double A = 1.0, w = 20.0, T = 2.0 * M_PI / w;
  double w_elastic = 0.0, w_total = 0.0, absorbed = 0.0;
  for (int i = 0; i < N; ++i) {
    const double t = (i + 0.5) * T / N, q = A * std::sin(w * t), qd = A * w * std::cos(w * t), dt = T / N;
    w_elastic += passive_elastic(law, q) * qd * dt;
    w_total += passive_load(law, q, qd) * qd * dt;
    absorbed += passive_damping(law, q) * qd * qd * dt;
  }
  EXPECT_NEAR(w_elastic, 0.0, 1e-6);
  EXPECT_GT(absorbed, 1.0);  // [J]
  EXPECT_NEAR(w_total, -absorbed, 1e-6 * absorbed);
}

// Independent evaluation of a law as written in the YAML file.
double yaml_law(const YAML::Node& law, bool translation, double q, double qd) {
  const double u = translation ? mm : deg;
  const std::string qs = translation ? "mm" : "deg";
  double tau = 0.0;
  if (law["double_exponential"]) {
    const auto e = law["double_exponential"];
    const double s = e["sign"] ? e["sign"].as<double>() : 1.0;
    const double qa = s * q;
    tau += s * (e["k1_Nm"].as<double>() * std::exp(e["k2_per_rad"].as<double>() * (qa - e["theta2_rad"].as<double>())) +
                e["k3_Nm"].as<double>() * std::exp(e["k4_per_rad"].as<double>() * (qa - e["theta1_rad"].as<double>())));
  }
  if (law["power"]) {
    const auto p = law["power"];
    const double k = p[translation ? "k_lin_N_per_m" : "k_lin_Nm_per_rad"] ? p[translation ? "k_lin_N_per_m" : "k_lin_Nm_per_rad"].as<double>() : 0;
    const double mr = p[translation ? "m_ref_N" : "m_ref_Nm"] ? p[translation ? "m_ref_N" : "m_ref_Nm"].as<double>() : 0;
    tau -= k * q;
    if (mr > 0) {
      const double qr = p["q_ref_" + qs].as<double>() * u, n = p["exponent"].as<double>();
      tau -= (q > 0 ? 1 : -1) * mr * std::pow(std::abs(q) / qr, n);
    }
  }
  if (law["stops"]) {
    const auto s = law["stops"];
    const double lo = s["lo_" + qs].as<double>() * u, hi = s["hi_" + qs].as<double>() * u;
    const std::string ku = translation ? "N_per_mm" : "Nm_per_deg";
    const double klo = s["k_lo_" + ku].as<double>() / u, khi = s["k_hi_" + ku].as<double>() / u;
    const double w = s["transition_" + qs] ? s["transition_" + qs].as<double>() * u : 0.0;
    auto side = [&](double d, double k) { return d < w ? k * d * d / (2 * w) : k * (d - w / 2); };
    if (q > hi) tau -= side(q - hi, khi);
    if (q < lo) tau += side(lo - q, klo);
  }
  const char* dk = translation ? "damping_Ns_per_m" : "damping_Nms_per_rad";
  if (law["progressive_stops"]) {
    const auto s = law["progressive_stops"];
    const auto on = s["onset_" + qs], rom = s["rom_" + qs], m = s[translation ? "m_rom_N" : "m_rom_Nm"];
    const double n = s["exponent"].as<double>(), c = s[dk] ? s[dk].as<double>() : 0.0;
    auto side = [&](double d, double span, double M) {  // d > 0 beyond the onset: (elastic magnitude, engagement)
      const double x = d / span;
      return std::pair<double, double>{x <= 1 ? M * std::pow(x, n) : M * (1 + n * (x - 1)), std::min(x, 1.0)};
    };
    const double lo_on = on[0].as<double>() * u, hi_on = on[1].as<double>() * u;
    const double lo_rom = rom[0].as<double>() * u, hi_rom = rom[1].as<double>() * u;
    if (q > hi_on) {
      const auto [mag, x] = side(q - hi_on, hi_rom - hi_on, m[1].as<double>());
      tau -= mag + c * x * qd;
    }
    if (q < lo_on) {
      const auto [mag, x] = side(lo_on - q, lo_on - lo_rom, m[0].as<double>());
      tau += mag - c * x * qd;
    }
  }
  if (law[dk]) tau -= law[dk].as<double>() * qd;
  return tau;
}

TEST(PassiveTest, EveryJointLawEqualsTheDataFile) {
  const BodyModel m = load_body_model(am50_directory());
  const YAML::Node doc = YAML::LoadFile(am50_directory() + "/joints.yaml");
  int checked = 0;
  for (const auto& jn : doc["joints"]) {
    const std::string base = jn.first.as<std::string>();
    const bool sided = static_cast<bool>(jn.second["sides"]);
    for (const std::string& side : sided ? std::vector<std::string>{"_r", "_l"} : std::vector<std::string>{""}) {
      for (const auto& c : jn.second["coordinates"]) {
        const std::string name = base + side + "_" + c["name"].as<std::string>();
        const bool tr = static_cast<bool>(c["translation_axis"]);
        const auto range = c[tr ? "range_mm" : "range_deg"];
        const double lo = range[0].as<double>() * (tr ? mm : deg), hi = range[1].as<double>() * (tr ? mm : deg);
        const auto [ji, ci] = m.coordinate(name);
        ASSERT_GE(ji, 0) << name;
        const PassiveLaw& law = m.joints[static_cast<std::size_t>(ji)].coords[static_cast<std::size_t>(ci)].law;
        for (double f : {0.02, 0.1, 0.3, 0.5, 0.8, 0.9, 0.98}) {
          const double q = lo + f * (hi - lo), qd = 0.7 * (f - 0.4);
          const double want = yaml_law(c["law"], tr, q, qd);
          EXPECT_NEAR(passive_load(law, q, qd), want, 1e-9 * (1 + std::abs(want))) << name << " at " << q;
        }
        ++checked;
      }
    }
  }
  EXPECT_EQ(checked, static_cast<int>(m.coordinate_names().size()));
}

}  // namespace
}  // namespace ped::bodies
