// Activation dynamics: neural stimulation STIM in [0, 1] -> muscle activity q.
//  - hatze:          Hatze 1977 as used by Kistemaker et al. 2006 and Rockenfeller et al. 2015 (Comput Math
//                    Methods Med 2015:585409): dγ/dt = m·(STIM - γ),  ρ(l_CE) = c·η·(k - 1)/(k - x)·x with
//                    x = l_CE/l_CE,opt,  q = (q0 + (ρ·γ)^ν)/(1 + (ρ·γ)^ν).  ehtm-spec §2.1.
//  - modified_hatze: the same with ν = 3 fixed, as hard-coded in the LS-DYNA EHTM umat41 (ActOpt = 2,
//                    Kleinbach et al. 2017; ehtm-spec §2.2).
//  - zajac:          first order in the excess over q0, LS-DYNA form (ActOpt = 1, Zajac 1989 Crit Rev Biomed
//                    Eng 17:359): dq/dt = [STIM - STIM·(1 - β_q)·(q - q0) - β_q·(q - q0)]/τ_q.  §2.3.
//  - direct:         q = STIM (LS-DYNA ActOpt = 0; the a(t) of *MAT_S15 / *MAT_156).
#pragma once

#include <string>

namespace ped::muscles {

enum class ActivationModel { direct, zajac, hatze, modified_hatze };

const char* to_string(ActivationModel m);

/// Parameters of one activation model; fields not used by the chosen model are ignored.
struct ActivationParameters {
  ActivationModel model = ActivationModel::direct;
  double q0 = 0.0;       ///< q0 [-]: resting activity (Zajac: q - q0 is the state excess; Hatze: q(γ = 0))
  double tau_q = 0.0;    ///< τ_q [s]: Zajac rise time constant (piglet: 0.025 s, Kleinbach 2017)
  double beta_q = 0.0;   ///< β_q [-]: Zajac ratio τ_q/τ_fall (piglet: 0.5)
  double m = 0.0;        ///< m [1/s]: Hatze Ca²⁺ rate constant (11.3 s⁻¹, Kistemaker 2006)
  double c = 0.0;        ///< c [mol/l]: Hatze constant (1.37e-4 mol/l, Kistemaker 2006 p.2908)
  double eta = 0.0;      ///< η [l/mol]: Hatze constant (5.27e4 l/mol, Kistemaker 2006 p.2908)
  double k = 0.0;        ///< k [-]: Hatze length-dependence constant (2.9, Kistemaker 2006 p.2908)
  double nu = 3.0;       ///< ν [-]: Hatze exponent (3, Kistemaker 2006 / Rockenfeller 2015; 2 in Günther 1997)
};

/// Checks the fields the model uses; throws InputError "activation (<model>): <field> must be ...".
void validate(const ActivationParameters& p);

/// Zajac dq/dt [1/s] at stimulation `stim` and activity q.
double zajac_rate(const ActivationParameters& p, double stim, double q);
/// Zajac steady state q_ss = q0 + STIM/(STIM·(1 - β_q) + β_q) (reaches 1 + q0 at STIM = 1).
double zajac_steady_state(const ActivationParameters& p, double stim);
/// Zajac effective time constant τ_q/(STIM·(1 - β_q) + β_q) [s].
double zajac_time_constant(const ActivationParameters& p, double stim);

/// Hatze dγ/dt = m·(STIM - γ) [1/s].
double hatze_gamma_rate(const ActivationParameters& p, double stim, double gamma);
/// Hatze ρ(x) = c·η·(k - 1)/(k - x)·x for x = l_CE/l_CE,opt in [0, k); x is clamped to [0, k·(1 - 1e-9)].
double hatze_rho(const ActivationParameters& p, double x);
/// Hatze q(γ, x) in [q0, 1).
double hatze_q(const ActivationParameters& p, double gamma, double x);
/// The γ that gives activity q at relative length x (inverse of hatze_q; q in [q0, 1)).
double hatze_gamma_for(const ActivationParameters& p, double q, double x);

/// The constant STIM [-] whose steady state gives the activity q [-] at the relative CE length x = l_CE/l_CE,opt:
/// direct: q; zajac: the inverse of zajac_steady_state; hatze / modified_hatze: the steady γ = STIM with
/// hatze_q(γ, x) = q (hatze_gamma_for). q at or below the resting activity gives 0; a q the dynamics cannot reach
/// (Hatze: q >= hatze_q(1, x); Zajac: q - q0 >= 1) gives 1. Used to feed activation levels (the paper's Table 2)
/// so that the steady activity equals the level.
/// Closed form, no root finder: Zajac STIM = β_q·e/(1 - e·(1 - β_q)) with e = q - q0 (ehtm-spec §2.3); Hatze
/// STIM = ((q - q0)/(1 - q))^(1/ν)/ρ(x) (ehtm-spec §2.1), ν = 3 for modified_hatze (pinned by validate(), as in
/// hatze_q). A direct q outside [0, 1] is clamped to it.
double stimulation_for_activation(const ActivationParameters& p, double q, double x);

/// Activity at rest (STIM history 0): q0, except for direct activation where q follows STIM (0).
inline double resting_q(const ActivationParameters& p) { return p.model == ActivationModel::direct ? 0.0 : p.q0; }

}  // namespace ped::muscles
