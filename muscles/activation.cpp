#include "muscles/activation.h"

#include "engine/core/error.h"

#include <cmath>

namespace ped::muscles {

const char* to_string(ActivationModel m) {
  switch (m) {
    case ActivationModel::direct: return "direct";
    case ActivationModel::zajac: return "zajac";
    case ActivationModel::hatze: return "hatze";
    case ActivationModel::modified_hatze: return "modified_hatze";
  }
  return "?";
}

void validate(const ActivationParameters& p) {
  const std::string who = fmt::format("activation ({})", to_string(p.model));
  if (p.model == ActivationModel::direct) return;
  require(std::isfinite(p.q0) && p.q0 >= 0.0 && p.q0 < 1.0, who, "q0", "in [0, 1)", p.q0);
  if (p.model == ActivationModel::zajac) {
    require(std::isfinite(p.tau_q) && p.tau_q > 0.0, who, "tau_q", "> 0 s", p.tau_q, "s");
    require(std::isfinite(p.beta_q) && p.beta_q > 0.0 && p.beta_q <= 1.0, who, "beta_q", "in (0, 1]", p.beta_q);
    return;
  }
  require(std::isfinite(p.m) && p.m > 0.0, who, "m", "> 0 1/s", p.m, "1/s");
  require(std::isfinite(p.c) && p.c > 0.0, who, "c", "> 0 mol/l", p.c, "mol/l");
  require(std::isfinite(p.eta) && p.eta > 0.0, who, "eta", "> 0 l/mol", p.eta, "l/mol");
  require(std::isfinite(p.k) && p.k > 1.0, who, "k", "> 1", p.k);
  if (p.model == ActivationModel::modified_hatze)
    require(p.nu == 3.0, who, "nu", "= 3 (fixed in the modified Hatze model; use model: hatze for another nu)",
            p.nu);
  else
    require(std::isfinite(p.nu) && p.nu > 0.0, who, "nu", "> 0", p.nu);
}

double zajac_rate(const ActivationParameters& p, double stim, double q) {
  const double e = q - p.q0;
  return (stim - stim * (1.0 - p.beta_q) * e - p.beta_q * e) / p.tau_q;
}

double zajac_steady_state(const ActivationParameters& p, double stim) {
  return p.q0 + stim / (stim * (1.0 - p.beta_q) + p.beta_q);
}

double zajac_time_constant(const ActivationParameters& p, double stim) {
  return p.tau_q / (stim * (1.0 - p.beta_q) + p.beta_q);
}

double hatze_gamma_rate(const ActivationParameters& p, double stim, double gamma) { return p.m * (stim - gamma); }

double hatze_rho(const ActivationParameters& p, double x) {
  const double xmax = p.k * (1.0 - 1e-9);
  if (x < 0.0) x = 0.0;
  if (x > xmax) x = xmax;
  return p.c * p.eta * (p.k - 1.0) / (p.k - x) * x;
}

double hatze_q(const ActivationParameters& p, double gamma, double x) {
  const double rg = hatze_rho(p, x) * (gamma > 0.0 ? gamma : 0.0);
  const double r = (p.nu == 3.0) ? rg * rg * rg : std::pow(rg, p.nu);
  return (p.q0 + r) / (1.0 + r);
}

double hatze_gamma_for(const ActivationParameters& p, double q, double x) {
  check(q >= p.q0 && q < 1.0, "activation (hatze): q must be in [q0, 1) = [{:g}, 1) to invert, got {:g}", p.q0, q);
  const double r = (q - p.q0) / (1.0 - q);  // (ρ·γ)^ν
  return std::pow(r, 1.0 / p.nu) / hatze_rho(p, x);
}

double stimulation_for_activation(const ActivationParameters& p, double q, double x) {
  switch (p.model) {
    case ActivationModel::direct: return q <= 0.0 ? 0.0 : (q >= 1.0 ? 1.0 : q);
    case ActivationModel::zajac: {
      const double e = q - p.q0;
      if (e <= 0.0) return 0.0;
      if (e >= 1.0) return 1.0;
      return p.beta_q * e / (1.0 - e * (1.0 - p.beta_q));  // e < 1, β_q > 0: the denominator is > β_q
    }
    case ActivationModel::hatze:
    case ActivationModel::modified_hatze: {
      if (q <= p.q0) return 0.0;
      if (q >= 1.0) return 1.0;
      const double rho = hatze_rho(p, x);
      if (!(rho > 0.0)) return 1.0;  // x <= 0: no Ca²⁺ sensitivity, only q0 is reachable
      const bool cube = p.nu == 3.0;
      // q >= hatze_q(1, x), with the operations of hatze_q so that q = hatze_q(1, x) itself gives exactly 1
      const double r1 = cube ? rho * rho * rho : std::pow(rho, p.nu);
      if (q >= (p.q0 + r1) / (1.0 + r1)) return 1.0;
      const double r = (q - p.q0) / (1.0 - q);  // (ρ·γ)^ν
      const double gamma = (cube ? std::cbrt(r) : std::pow(r, 1.0 / p.nu)) / rho;
      return gamma < 1.0 ? gamma : 1.0;  // rounding just below hatze_q(1, x)
    }
  }
  return 0.0;
}

}  // namespace ped::muscles
