#include "muscles/ehtm.h"

#include "engine/core/error.h"
#include "muscles/roots.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace ped::muscles {

namespace {

std::string who(const EhtmParameters& p) { return fmt::format("muscle '{}'", p.name); }

void positive(const EhtmParameters& p, const char* field, double v, const char* unit) {
  require(std::isfinite(v) && v > 0.0, who(p), field, unit[0] ? fmt::format("> 0 {}", unit) : "> 0", v, unit);
}
void non_negative(const EhtmParameters& p, const char* field, double v, const char* unit) {
  require(std::isfinite(v) && v >= 0.0, who(p), field, unit[0] ? fmt::format(">= 0 {}", unit) : ">= 0", v,
          unit);
}

}  // namespace

void validate(const EhtmParameters& p, EhtmVariant variant) {
  positive(p, "f_max", p.f_max, "N");
  positive(p, "l_ce_opt", p.l_ce_opt, "m");
  positive(p, "dw_des", p.dw_des, "");
  positive(p, "nu_ce_des", p.nu_ce_des, "");
  positive(p, "dw_asc", p.dw_asc, "");
  positive(p, "nu_ce_asc", p.nu_ce_asc, "");
  positive(p, "a_rel0", p.a_rel0, "");
  positive(p, "b_rel0", p.b_rel0, "1/s");
  positive(p, "s_eccentric", p.s_eccentric, "");
  // F_eccentric = 1 makes B_rel,e = 0 (a force step at v = 0); below 1 the eccentric force would fall.
  require(std::isfinite(p.f_eccentric) && p.f_eccentric > 1.0, who(p), "f_eccentric", "> 1", p.f_eccentric);
  positive(p, "l_pee0", p.l_pee0, "");
  // K_PEE divides by (ΔW_des + 1 - L_PEE,0): the PEE must be slack below the reference length 1 + ΔW_des.
  require(p.l_pee0 < 1.0 + p.dw_des, who(p), "l_pee0", fmt::format("< 1 + dw_des = {:g}", 1.0 + p.dw_des),
          p.l_pee0);
  positive(p, "nu_pee", p.nu_pee, "");
  non_negative(p, "f_pee", p.f_pee, "");
  non_negative(p, "pcsa", p.pcsa, "m^2");
  if (variant == EhtmVariant::full) {
    positive(p, "l_see0", p.l_see0, "m");
    positive(p, "du_see_nll", p.du_see_nll, "");
    positive(p, "du_see_l", p.du_see_l, "");
    positive(p, "df_see0", p.df_see0, "N");
    non_negative(p, "d_se", p.d_se, "");
    require(std::isfinite(p.r_se) && p.r_se >= 0.0 && p.r_se <= 1.0, who(p), "r_se", "in [0, 1]", p.r_se);
  } else {
    // EhtmModified has no tendon; l_see0 is the length of a rigid series part in the rigs.
    non_negative(p, "l_see0", p.l_see0, "m");
  }
}

EhtmConstants derive_constants(const EhtmParameters& p) {
  EhtmConstants k;
  k.l_pee0 = p.l_pee0 * p.l_ce_opt;
  k.k_pee = p.f_pee * p.f_max / std::pow(p.l_ce_opt * (p.dw_des + 1.0 - p.l_pee0), p.nu_pee);
  if (p.l_see0 > 0.0 && p.du_see_nll > 0.0 && p.du_see_l > 0.0) {
    k.l_see_nll = (1.0 + p.du_see_nll) * p.l_see0;
    k.nu_see = p.du_see_nll / p.du_see_l;
    k.k_see_nl = p.df_see0 / std::pow(p.du_see_nll * p.l_see0, k.nu_see);
    k.k_see_l = p.df_see0 / (p.du_see_l * p.l_see0);
  }
  k.d_se_max = p.d_se * p.f_max * p.a_rel0 / (p.l_ce_opt * p.b_rel0);
  return k;
}

Ehtm::Ehtm(EhtmParameters p, EhtmVariant variant) : p_(std::move(p)) {
  validate(p_, variant);
  k_ = derive_constants(p_);
  pow_des_ = Power(p_.nu_ce_des);
  pow_asc_ = Power(p_.nu_ce_asc);
  pow_pee_ = Power(p_.nu_pee);
  pow_see_ = Power(k_.nu_see);
  pow_see_m1_ = Power(k_.nu_see - 1.0);
}

double Ehtm::f_isom(double l_ce) const {
  const double x = l_ce / p_.l_ce_opt;
  if (l_ce >= p_.l_ce_opt) return std::exp(-pow_des_(std::fabs((x - 1.0) / p_.dw_des)));
  return std::exp(-pow_asc_(std::fabs((x - 1.0) / p_.dw_asc)));
}

double Ehtm::f_pee(double l_ce) const {
  if (l_ce < k_.l_pee0) return 0.0;
  return k_.k_pee * pow_pee_(l_ce - k_.l_pee0);
}

double Ehtm::f_see(double l_see) const {
  if (l_see <= p_.l_see0) return 0.0;
  if (l_see < k_.l_see_nll) return k_.k_see_nl * pow_see_(l_see - p_.l_see0);
  return p_.df_see0 + k_.k_see_l * (l_see - k_.l_see_nll);
}

double Ehtm::k_see(double l_see) const {
  if (l_see <= p_.l_see0) return 0.0;
  if (l_see < k_.l_see_nll) return k_.k_see_nl * k_.nu_see * pow_see_m1_(l_see - p_.l_see0);
  return k_.k_see_l;
}

double Ehtm::pee_energy(double l_ce) const {
  if (l_ce <= k_.l_pee0) return 0.0;
  const double d = l_ce - k_.l_pee0;
  return k_.k_pee * pow_pee_(d) * d / (p_.nu_pee + 1.0);
}

double Ehtm::see_energy(double l_see) const {
  if (l_see <= p_.l_see0) return 0.0;
  if (l_see < k_.l_see_nll) {
    const double d = l_see - p_.l_see0;
    return k_.k_see_nl * pow_see_(d) * d / (k_.nu_see + 1.0);
  }
  // Linear part, integrated from a = max(l_SEE,nll, l_SEE,0). For a full EHTM a = l_SEE,nll > l_SEE,0 and the toe
  // energy there is K_SEE,nl·(ΔU_SEE,nll·l_SEE,0)^(ν_SEE + 1)/(ν_SEE + 1) (= ΔF_SEE,0·ΔU_SEE,nll·l_SEE,0/(ν_SEE + 1)),
  // written as the toe branch so that E_SEE is continuous to rounding. Without SEE constants (fibre-only sets:
  // l_SEE,nll = K_SEE,l = 0) f_see is the constant ΔF_SEE,0 above l_SEE,0, and so is the integrand here.
  const double d_nll = k_.l_see_nll - p_.l_see0;
  const double e_nll = d_nll > 0.0 ? k_.k_see_nl * pow_see_(d_nll) * d_nll / (k_.nu_see + 1.0) : 0.0;
  const double a = d_nll > 0.0 ? k_.l_see_nll : p_.l_see0;
  const double s = l_see - a;
  return e_nll + (p_.df_see0 + k_.k_see_l * (a - k_.l_see_nll)) * s + 0.5 * k_.k_see_l * s * s;
}

namespace {
inline HillParameters hill_concentric(const EhtmParameters& p, double l_ce, double q, double fisom) {
  const double l_arel = (l_ce < p.l_ce_opt) ? 1.0 : fisom;
  return {p.a_rel0 * l_arel * (1.0 + 3.0 * q) / 4.0, p.b_rel0 * (3.0 + 4.0 * q) / 7.0};
}
inline HillParameters hill_ecc(const EhtmParameters& p, double q, double fisom, const HillParameters& c) {
  const double qf = q * fisom;
  return {-p.f_eccentric * qf, qf * (1.0 - p.f_eccentric) / (qf + c.a_rel) * c.b_rel / p.s_eccentric};
}
}  // namespace

HillParameters Ehtm::hill(double l_ce, double q) const { return hill_concentric(p_, l_ce, q, f_isom(l_ce)); }

HillParameters Ehtm::hill_eccentric(double l_ce, double q) const {
  const double fi = f_isom(l_ce);
  return hill_ecc(p_, q, fi, hill_concentric(p_, l_ce, q, fi));
}

double Ehtm::f_ce_with(double l_ce, double v_ce, double q, const HillParameters& h) const {
  const double fi = f_isom(l_ce);
  return p_.f_max * ((q * fi + h.a_rel) / (1.0 - v_ce / (h.b_rel * p_.l_ce_opt)) - h.a_rel);
}

double Ehtm::f_ce(double l_ce, double v_ce, double q) const {
  return f_ce_with(l_ce, v_ce, q, v_ce <= 0.0 ? hill(l_ce, q) : hill_eccentric(l_ce, q));
}

double Ehtm::f_sde(double f_ce, double f_pee, double v_mtc, double v_ce) const {
  return k_.d_se_max * ((1.0 - p_.r_se) * (f_ce + f_pee) / p_.f_max + p_.r_se) * (v_mtc - v_ce);
}

double Ehtm::v_max(double l_ce, double q) const {
  const HillParameters h = hill(l_ce, q);
  return -h.b_rel * p_.l_ce_opt * q * f_isom(l_ce) / h.a_rel;
}

namespace {
// Roots of C2·u² + C1·u + C0 = 0 (ehtm-spec §1.7), evaluated without cancellation. `plus` selects the
// "+sqrt" root (eccentric), otherwise the "-sqrt" root (concentric). Returns false without a real root.
inline bool quadratic_root(double c2, double c1, double c0, bool plus, double& u) {
  if (c2 == 0.0) {  // linear (no damping): u = -C0/C1 on both branches
    if (c1 == 0.0) return false;
    u = -c0 / c1;
    return true;
  }
  const double disc = c1 * c1 - 4.0 * c2 * c0;
  if (disc < 0.0) return false;
  const double s = std::sqrt(disc);
  if (!plus) {
    u = (c1 < 0.0) ? 2.0 * c0 / (-c1 + s) : (-c1 - s) / (2.0 * c2);
  } else {
    u = (c1 > 0.0) ? 2.0 * c0 / (-c1 - s) : (-c1 + s) / (2.0 * c2);
  }
  return std::isfinite(u);
}
}  // namespace

EhtmForces Ehtm::evaluate(double l_ce, double l_mtc, double v_mtc, double q) const {
  EhtmForces r;
  const EhtmParameters& p = p_;
  const double fisom = f_isom(l_ce);
  r.f_isom = fisom;
  r.f_pee = f_pee(l_ce);
  r.f_see = f_see(l_mtc - l_ce);
  const double qf = q * fisom;
  const double pr = r.f_pee / p.f_max;
  const double d = k_.d_se_max;
  const double L = p.l_ce_opt;

  auto coefficients = [&](const HillParameters& h, double& c2, double& c1, double& c0) {
    const double d0 = L * h.b_rel * d * (p.r_se + (1.0 - p.r_se) * (qf + pr));
    c2 = d * (p.r_se - (h.a_rel - pr) * (1.0 - p.r_se));
    c1 = -c2 * v_mtc - d0 - r.f_see + r.f_pee - p.f_max * h.a_rel;
    c0 = d0 * v_mtc + L * h.b_rel * (r.f_see - r.f_pee - p.f_max * qf);
  };

  HillParameters h = hill_concentric(p, l_ce, q, fisom);
  double c2, c1, c0, u = 0.0;
  coefficients(h, c2, c1, c0);
  if (!quadratic_root(c2, c1, c0, false, u)) {
    u = 0.0;
    r.branch = EhtmBranch::no_real_root;
  } else if (u > 0.0) {
    h = hill_ecc(p, q, fisom, h);
    coefficients(h, c2, c1, c0);
    if (!quadratic_root(c2, c1, c0, true, u)) {
      u = 0.0;
      r.branch = EhtmBranch::no_real_root;
    } else if (u < 0.0) {
      u = 0.0;
      r.branch = EhtmBranch::branch_conflict;
    } else {
      r.branch = EhtmBranch::eccentric;
    }
  }
  if (l_ce < 0.01 * L && u < 0.0) {  // Kleinbach 2017 guard against a collapsing CE
    u = 0.0;
    r.branch = EhtmBranch::collapsed;
  }
  r.v_ce = u;
  // F_CE on the branch of the final velocity (u = 0 gives q·F_isom·F_max on either).
  if (u > 0.0 && r.branch == EhtmBranch::eccentric) {
    r.f_ce = p.f_max * ((qf + h.a_rel) / (1.0 - u / (h.b_rel * L)) - h.a_rel);
  } else if (u <= 0.0) {
    const HillParameters hc = hill_concentric(p, l_ce, q, fisom);
    r.f_ce = p.f_max * ((qf + hc.a_rel) / (1.0 - u / (hc.b_rel * L)) - hc.a_rel);
  }
  r.f_sde = f_sde(r.f_ce, r.f_pee, v_mtc, u);
  r.f_mtc = r.f_see + r.f_sde;
  return r;
}

double Ehtm::equilibrium_l_ce(double l_mtc, double q) const {
  require(std::isfinite(l_mtc) && l_mtc > 0.0, who(p_), "l_MTC for the initial equilibrium", "> 0 m", l_mtc,
          "m");
  require(std::isfinite(q) && q >= 0.0, who(p_), "activation q for the initial equilibrium", ">= 0", q);
  auto g = [&](double l_ce) {
    return f_see(l_mtc - l_ce) - q * p_.f_max * f_isom(l_ce) - f_pee(l_ce);
  };
  const double g0 = g(0.0);
  check(g0 > 0.0,
          "muscle '{}': no static equilibrium at l_MTC = {:g} m: the tendon (slack length l_SEE,0 = {:g} m) "
          "cannot balance the CE at any l_CE in [0, l_MTC]",
          p_.name, l_mtc, p_.l_see0);
  double hi = l_mtc;
  if (g(hi) >= 0.0) {
    // Only possible with q·F_isom = F_PEE = 0 at l_MTC (fully passive, slack PEE): any l_CE with a slack
    // tendon is an equilibrium; take the one where the tendon is just taut.
    return l_mtc - p_.l_see0;
  }
  const RootResult root = brent(g, 0.0, hi, 1e-13 * p_.l_ce_opt);
  return root.x;
}

}  // namespace ped::muscles
