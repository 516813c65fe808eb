// Extended Hill-type Muscle model (EHTM) of Haeufle, Günther, Bayer & Schmitt 2014 (J Biomech 47(6):
// 1531-1536, doi 10.1016/j.jbiomech.2014.02.009) as implemented for LS-DYNA by Kleinbach et al. 2017
// (BioMed Eng OnLine 16:109, doi 10.1186/s12938-017-0399-7).
//
// Four elements: the contractile element (CE) and the parallel elastic element (PEE) in parallel, in
// series with the serial elastic element (SEE) and the serial damping element (SDE), which are in
// parallel with each other:  F_MTC = F_CE + F_PEE = F_SEE + F_SDE,  l_MTC = l_CE + l_SEE.
// The single internal degree of freedom l_CE is advanced by integrating dl_CE/dt, which is found from the
// force equilibrium as the root of an explicit quadratic (Haeufle 2014 ESM, mtc_model_matlab.m).
// Velocities are positive when an element lengthens. SI units throughout.
//
// This file holds the parameters (validated once, on construction) and the pure force functions; the
// state lives in muscles/muscle.h and the time integration in muscles/integrator.h.
#pragma once

#include "muscles/power.h"

#include <string>

namespace ped::muscles {

/// Parameters of one EHTM muscle-tendon complex. The field names are the keys of the YAML parameter
/// sets (data/muscles/sets/*.yaml) and of `muscle.params` in a rig file.
/// Sources: Haeufle et al. 2014 ESM (muscle_param_mus01.m, Rev. 1.23); Günther et al. 2007 (J Biomech
/// 40:3541) for the activation/length-dependent Hill parameters; van Soest & Bobbert 1993 (J Biomech 26:1)
/// for the eccentric branch; Mörl et al. 2012 for the SEE/SDE/PEE constants.
struct EhtmParameters {
  std::string name = "muscle";  ///< muscle name, used in messages
  // --- contractile element (CE)
  double f_max = 0.0;      ///< F_max [N]: maximum isometric force of the CE
  double l_ce_opt = 0.0;   ///< l_CE,opt [m]: optimal CE length
  double dw_des = 0.0;     ///< ΔW_des [-]: width of the descending limb of F_isom (x = 1 + ΔW_des gives e^-1)
  double nu_ce_des = 0.0;  ///< ν_CE,des [-]: exponent of the descending limb
  double dw_asc = 0.0;     ///< ΔW_asc [-]: width of the ascending limb (x = 1 - ΔW_asc gives e^-1)
  double nu_ce_asc = 0.0;  ///< ν_CE,asc [-]: exponent of the ascending limb
  double a_rel0 = 0.0;     ///< A_rel,0 [-]: Hill constant a/F_max at q = 1, l_CE = l_CE,opt (Günther 2007)
  double b_rel0 = 0.0;     ///< B_rel,0 [1/s]: Hill constant b/l_CE,opt at q = 1 (Günther 2007)
  double s_eccentric = 0.0;  ///< S_eccentric [-]: eccentric/concentric slope ratio of F_CE at v = 0
  double f_eccentric = 0.0;  ///< F_eccentric [-]: eccentric force limit for v -> +inf, in units of q·F_isom·F_max
  // --- parallel elastic element (PEE)
  double l_pee0 = 0.0;   ///< L_PEE,0 [-]: PEE slack length relative to l_CE,opt (l_PEE,0 = L_PEE,0·l_CE,opt)
  double nu_pee = 0.0;   ///< ν_PEE [-]: exponent of the PEE force law
  double f_pee = 0.0;    ///< F_PEE [-]: PEE force at l_CE = (1 + ΔW_des)·l_CE,opt, in units of F_max
  // --- serial elastic element (SEE) and serial damping element (SDE)
  double l_see0 = 0.0;      ///< l_SEE,0 [m]: SEE (tendon) slack length
  double du_see_nll = 0.0;  ///< ΔU_SEE,nll [-]: relative SEE stretch at the end of the nonlinear toe
  double du_see_l = 0.0;    ///< ΔU_SEE,l [-]: relative stretch of the linear part per ΔF_SEE,0 of force
  double df_see0 = 0.0;     ///< ΔF_SEE,0 [N]: SEE force at the toe/linear transition
  double d_se = 0.0;        ///< D_SE [-]: dimensionless SDE damping (0 switches the SDE off)
  double r_se = 0.0;        ///< R_SE [-]: force-independent fraction of the SDE damping, in [0, 1]
  // --- geometry (not used by the force law; needed by hybrid 3D/1D use: σ_active = F/PCSA)
  double pcsa = 0.0;  ///< PCSA [m^2]: physiological cross-sectional area; 0 = not given
};

/// Which elements a parameter set must describe.
enum class EhtmVariant {
  full,        ///< CE + PEE + SEE + SDE (Ehtm)
  fibre_only,  ///< CE + PEE (EhtmModified): SEE/SDE fields only need to be non-negative
};

/// Checks every field; throws InputError "muscle '<name>': <field> must be <constraint>, got <v> <unit>".
void validate(const EhtmParameters& p, EhtmVariant variant = EhtmVariant::full);

/// Constants derived once from the parameters (Haeufle 2014 ESM; ehtm-spec §1.4-1.6).
struct EhtmConstants {
  double l_pee0 = 0.0;     ///< l_PEE,0 = L_PEE,0·l_CE,opt [m]
  double k_pee = 0.0;      ///< K_PEE = F_PEE·F_max / (l_CE,opt·(ΔW_des + 1 - L_PEE,0))^ν_PEE [N/m^ν_PEE]
  double l_see_nll = 0.0;  ///< l_SEE,nll = (1 + ΔU_SEE,nll)·l_SEE,0 [m]
  double nu_see = 0.0;     ///< ν_SEE = ΔU_SEE,nll/ΔU_SEE,l [-]
  double k_see_nl = 0.0;   ///< K_SEE,nl = ΔF_SEE,0/(ΔU_SEE,nll·l_SEE,0)^ν_SEE [N/m^ν_SEE]
  double k_see_l = 0.0;    ///< K_SEE,l = ΔF_SEE,0/(ΔU_SEE,l·l_SEE,0) [N/m]
  double d_se_max = 0.0;   ///< d_SE,max = D_SE·F_max·A_rel,0/(l_CE,opt·B_rel,0) [N·s/m]
};
EhtmConstants derive_constants(const EhtmParameters& p);

/// Concentric Hill parameters at a state (Günther et al. 2007; ehtm-spec §1.3).
struct HillParameters {
  double a_rel = 0.0;  ///< A_rel [-]
  double b_rel = 0.0;  ///< B_rel [1/s]
};

/// How the CE velocity was obtained (counters for diagnostics; none of these is an error by itself).
enum class EhtmBranch {
  concentric,          ///< l̇_CE <= 0 from the concentric quadratic ("-sqrt" root)
  eccentric,           ///< l̇_CE > 0 from the eccentric re-solve ("+sqrt" root)
  no_real_root,        ///< negative discriminant: l̇_CE set to 0 (as the reference code)
  branch_conflict,     ///< concentric root > 0 but eccentric root < 0: l̇_CE set to 0 (reference only flags it)
  collapsed,           ///< l_CE < 0.01·l_CE,opt and still shortening: l̇_CE clipped to 0 (Kleinbach 2017 guard)
};

/// Everything the model computes at one state.
struct EhtmForces {
  double v_ce = 0.0;    ///< l̇_CE [m/s]
  double f_ce = 0.0;    ///< F_CE [N] (negative beyond v_max: the hyperbola is not clipped)
  double f_pee = 0.0;   ///< F_PEE [N]
  double f_see = 0.0;   ///< F_SEE [N]
  double f_sde = 0.0;   ///< F_SDE [N]
  double f_mtc = 0.0;   ///< F_MTC = F_SEE + F_SDE [N]
  double f_isom = 0.0;  ///< F_isom [-]
  EhtmBranch branch = EhtmBranch::concentric;
};

/// The EHTM force laws for one muscle. Immutable after construction; cheap to copy.
class Ehtm {
 public:
  /// Validates `p` (throws InputError with the muscle's name on a bad field).
  explicit Ehtm(EhtmParameters p, EhtmVariant variant = EhtmVariant::full);

  const EhtmParameters& parameters() const { return p_; }
  const EhtmConstants& constants() const { return k_; }

  /// F_isom(l_CE) [-]: exponential force-length relation with separate limbs; descending for
  /// l_CE >= l_CE,opt (as the reference code).
  double f_isom(double l_ce) const;
  /// F_PEE(l_CE) [N].
  double f_pee(double l_ce) const;
  /// F_SEE(l_SEE) [N]: 0 when slack (l_SEE <= l_SEE,0, including l_SEE < 0), nonlinear toe, then linear.
  double f_see(double l_see) const;
  /// dF_SEE/dl_SEE [N/m].
  double k_see(double l_see) const;
  /// Elastic energy of the PEE at l_CE [J]: ∫ F_PEE dl from its slack length (0 when slack).
  /// Closed form of the Haeufle et al. 2014 force law: E_PEE = K_PEE·(l_CE - l_PEE,0)^(ν_PEE + 1)/(ν_PEE + 1).
  double pee_energy(double l_ce) const;
  /// Elastic energy of the SEE at l_SEE [J]: ∫ F_SEE dl from l_SEE,0 (0 when slack), nonlinear toe then linear part.
  /// Closed form of the Haeufle et al. 2014 force law: toe E_SEE = K_SEE,nl·(l_SEE - l_SEE,0)^(ν_SEE + 1)/(ν_SEE + 1);
  /// above l_SEE,nll E_SEE = E_SEE(l_SEE,nll) + ΔF_SEE,0·s + K_SEE,l·s²/2 with s = l_SEE - l_SEE,nll.
  double see_energy(double l_see) const;
  /// Concentric A_rel, B_rel at l_CE and activation q.
  HillParameters hill(double l_ce, double q) const;
  /// Eccentric replacements A_rel,e, B_rel,e (van Soest & Bobbert 1993 form as in Haeufle 2014).
  HillParameters hill_eccentric(double l_ce, double q) const;
  /// F_CE(l_CE, l̇_CE, q) [N]: concentric hyperbola for l̇_CE <= 0, eccentric one above.
  double f_ce(double l_ce, double v_ce, double q) const;
  /// F_SDE [N] for a given CE force (F_CE + F_PEE enters the force-dependent damping).
  double f_sde(double f_ce, double f_pee, double v_mtc, double v_ce) const;
  /// Maximum shortening velocity v_max(l_CE, q) = -B_rel·l_CE,opt·q·F_isom/A_rel [m/s] (negative).
  double v_max(double l_ce, double q) const;

  /// Solves F_CE + F_PEE = F_SEE + F_SDE for l̇_CE at the given state and returns every force.
  /// Root selection as Haeufle 2014 / Kleinbach 2017 (concentric trial, eccentric re-solve); without
  /// damping (d_SE,max = 0) the linear equation is solved as l̇_CE = -C0/C1 on both branches (the
  /// reference Fortran has the wrong sign on the concentric branch, ehtm-spec §1.7/§3.7).
  /// The tendon length is l_MTC - l_CE without the absolute value of the 2014 Matlab code (a compressed
  /// tendon is slack, as in the LS-DYNA v2.0 code). Of the LS-DYNA safeguards only the one against a
  /// collapsing CE is kept; the l_CE > 1.99·l_CE,opt velocity split of the umat41 is not (it uses the toe
  /// stiffness in the linear region and is not needed: the quadratic stays well defined there).
  EhtmForces evaluate(double l_ce, double l_mtc, double v_mtc, double q) const;
  /// Just l̇_CE (same as evaluate(...).v_ce).
  double v_ce(double l_ce, double l_mtc, double v_mtc, double q) const { return evaluate(l_ce, l_mtc, v_mtc, q).v_ce; }

  /// Static equilibrium l_CE(0): root of F_SEE(l_MTC - l_CE) - q·F_max·F_isom(l_CE) - F_PEE(l_CE) on
  /// [0, l_MTC] by a bracketed root finder (Brent), all velocities zero. When the CE alone can hold the
  /// whole length against a slack tendon the root is the point where the tendon just becomes taut.
  double equilibrium_l_ce(double l_mtc, double q) const;

 private:
  double f_ce_with(double l_ce, double v_ce, double q, const HillParameters& h) const;
  EhtmParameters p_;
  EhtmConstants k_;
  Power pow_des_, pow_asc_, pow_pee_, pow_see_, pow_see_m1_;  // x^ν for the fixed exponents
};

}  // namespace ped::muscles
