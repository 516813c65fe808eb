// The test specimen of the single-volume hybrid-muscle rigs (`pedimpact muscle`, rigs soft_stress_strain and
// soft_force_length; docs/muscle-rigs.md "Single-volume hybrid rigs"): one straight muscle volume (tendon, transition
// zone, belly; bodies/soft/muscle_volume.h) between two rigid bodies, the seed paper's Figure 4 set-up.
//
// Geometry. The volume is swept along a straight line of length L = l_CE,opt cos(alpha) + l_SEE,0 (the Hill rule of
// muscle_volume.h with scale 1, so the belly is l_CE,opt long and holds PCSA l_CE,opt) from a two-body OpenSim model
// written for it (a weld "hip" and a pin "knee", like tests/bodies_soft/test_models.h), with the muscle's F_max,
// l_CE,opt and l_SEE,0 of its EHTM parameter set and the zone shares, section shape and materials of the specimen
// file (data/muscles/specimens/<name>.yaml). Its first section (origin) is anchored to a fixed body, its last
// (insertion) to a kinematic body driven along the axis.
//
// World. Bullet's deformable world, gravity off (a horizontal test; 3 g of tissue under gravity would add 0.03 N).
// Every tetrahedron has its zone's material (soft_body.h, the carriers capped for the specimen's soft_body.dt_s);
// the sub-steps are the most of: dt / soft_body.dt_s (the carriers' cap), the engine's CFL pre-check and the belly's
// element-eigenvalue bound (stability.h; the CFL estimate is optimistic at nu = 0.499). The free nodes get a
// mass-proportional damper -alpha m_i v_i (SpecimenSettings::node_damping, a stand-in for the tissue's viscosity;
// per-tetrahedron zone materials must be undamped in the engine).
//
// Force elements. The tendon strands (tendon_strands.h) with the SEE law of the specimen's own EHTM set, unless the
// fibres are whole-strand EHTMs (whose SEE is in the fibre); the hybrid fibres (hybrid_fibres.h) unless the model is
// passive: ehtm runs the whole strand (l_ref = L), ehtm_modified and mat_s15 run the belly (l_ref = the full EHTM's
// CE length in static equilibrium at L and resting activity, l_CE,opt for the built belly), with no series part.
//
// Measured quantities (SpecimenSample): the axial force at each end body (the soft body's anchor load,
// World::soft_anchor_load, plus the loads whole-strand fibres put on that body directly), the fibres' and the
// tendon strands' tensions, the belly's length (the area-weighted mean of the strands' belly polylines, what the
// fibres see), the length of every belly layer (same mean per layer), the mid-belly section's current area and the
// smallest volume ratio J.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bodies/muscle_drive.h"
#include "bodies/soft/body_muscles.h"
#include "bodies/soft/hybrid_fibres.h"
#include "bodies/soft/material.h"
#include "bodies/soft/muscle_volume.h"
#include "bodies/soft/tendon_strands.h"
#include "engine/api/world.h"
#include "muscles/muscle.h"
#include "muscles/parameter_sets.h"

namespace ped::bodies::soft::rig {

/// A specimen file (data/muscles/specimens/<name>.yaml), loaded and validated.
struct SpecimenSpec {
  std::string name;                 ///< file stem, e.g. "rabbit_tibialis_anterior"
  std::string file;                 ///< path read
  std::string muscle_set;           ///< the EHTM parameter set (data/muscles/sets) of the muscle
  /// The muscle's full EHTM (set muscle_set): F_max [N], l_CE,opt [m], l_SEE,0 [m] and PCSA [m^2] size the volume; its
  /// SEE law is the tendon strands'; it is the 1D reference of the rest-length check.
  muscles::EhtmParameters ehtm;
  double pennation = 0.0;           ///< alpha [rad] at l_CE,opt (the belly is l_CE,opt cos alpha long)
  MuscleSpec shape;                 ///< zone shares, belly length factor, section aspect (muscle_volume.h)
  ShapeSettings section;            ///< specific tension = F_max / PCSA [Pa], tendon stress [Pa], tendon floors
  TissueMaterials materials;        ///< belly, transition, tendon; dt [s]: the carriers' cap (soft_body.dt_s)
  MeshSettings mesh;                ///< elements_per_length, cross_section_cells
};

/// What runs in the belly.
enum class FibreKind { passive, ehtm, ehtm_modified, mat_s15 };
const char* to_string(FibreKind k);

/// How one specimen run is set up.
/// World steps between two questions to SpecimenSettings::keep_going (a few ms of wall time at 12/3).
inline constexpr long kKeepGoingEvery = 200;

struct SpecimenSettings {
  FibreKind kind = FibreKind::ehtm_modified;
  /// The fibre model's parameters (ModelSpec of muscles/parameter_sets.h): ehtm and ehtm_modified use the
  /// specimen's set; mat_s15 its own *MAT_S15 set. The series part (l_see0 / l_tendon) is set to 0 for the belly fibres.
  muscles::ModelSpec fibre;
  muscles::ActivationParameters activation;  ///< dynamics and constants (the rigs use Hatze)
  MuscleDrive drive;                         ///< activation level q(t) [-] the open loop feeds
  muscles::IntegratorSettings integrator;    ///< CVODE by default
  double dt = 1.0e-5;                        ///< world step [s]
  double node_damping = 30.0;                ///< alpha [1/s]: -alpha m_i v_i on every free node
  /// Asked every kKeepGoingEvery steps; false ends the run with NumericalError "interrupted" (a signal, the CLI's
  /// Ctrl-C): the rigs' runs take minutes. Empty: never asked.
  std::function<bool()> keep_going;
};

/// One instant of a run (after a world step).
struct SpecimenSample {
  double t = 0.0;                ///< [s]
  double force_fixed = 0.0;      ///< axial tension on the fixed (origin) body [N], > 0 pulling it towards the insertion
  double force_moving = 0.0;     ///< axial tension on the moving (insertion) body [N]
  double fibre_force = 0.0;      ///< Σ strand tensions of the hybrid fibres at the last apply() [N]
  double tendon_force = 0.0;     ///< Σ tendon-strand tensions [N]
  double end_position = 0.0;     ///< the moving body's position along the axis from its start [m]
  double belly_length = 0.0;     ///< Σ_s w_s (belly polyline length of strand s) [m]
  std::vector<double> layer_length;  ///< per belly layer, Σ_s w_s (its segment length) [m]
  double mid_area = 0.0;         ///< current area of the mid-belly section [m^2]
  double j_min = 1.0;            ///< smallest tetrahedron volume ratio V / V0 [-]
  double q = 0.0;                ///< the fibres' activity [-] (0 without fibres)
  double l_ce = 0.0;             ///< the fibres' CE / fibre length [m] (0 without fibres)
  double v_ce = 0.0;             ///< its rate [m/s]
};

/// The whole state of a specimen run between steps: the world (bodies, soft nodes, time) and the force elements' own
/// states (the fibres' muscle, the tendon strands'), to continue a settled specimen in several runs.
struct SpecimenState {
  engine::WorldState world;
  engine::ElementState fibres{"muscles"}, tendons{"tendons"};
};

/// The straight volume of a specimen (see the file comment). Throws InputError for an unbuildable specimen.
MuscleVolume build_specimen_volume(const SpecimenSpec& spec);

/// One specimen in its own world with its force elements. Not copyable.
class SpecimenRun {
 public:
  /// Builds the world (see the file comment). Throws InputError for bad settings, NumericalError if a force element
  /// is unstable at settings.dt (its message names the muscle and the step it needs).
  SpecimenRun(const SpecimenSpec& spec, const SpecimenSettings& settings);
  ~SpecimenRun();
  SpecimenRun(const SpecimenRun&) = delete;
  SpecimenRun& operator=(const SpecimenRun&) = delete;

  /// One world step with the moving body at axial speed `speed` [m/s] (> 0 lengthening). Throws NumericalError
  /// for an inverted element or a non-finite node (naming the time) and passes on the force elements' ones.
  void step(double speed);
  SpecimenSample sample() const;
  /// The state after the last step (SpecimenState).
  SpecimenState save_state() const;
  /// Continues from a state saved by a run of the same specimen and settings (call before the first step). Throws
  /// InputError for a state of another specimen (the force elements' checks).
  void restore_state(const SpecimenState& state);

  double time() const;
  const MuscleVolume& volume() const;
  double rest_length() const;           ///< L: the volume's centre-line length as built [m]
  double belly_rest_length() const;     ///< Σ_s w_s (belly polyline length) as built [m]
  double mid_area_rest() const;         ///< A0: the mid-belly section's area as built [m^2]
  int mid_section() const;              ///< its section index
  int substeps() const;                 ///< engine sub-steps per world step
  double dt() const;                    ///< world step [s]
  double fibre_reference_length() const;  ///< the fibres' l_ref [m] (0 without fibres)
  /// The fibres' largest stable world step (HybridFibres::stable_step) [s]; infinity without fibres.
  double fibre_stable_step() const;
  std::string fibre_stable_at() const;
  const engine::World& world() const;
  engine::SoftBodyId soft_id() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The largest world step [s] at which the fibres of `settings` are stable on this specimen (their design check,
/// HybridFibres::stable_step, evaluated on a probe world at a small step); infinity for the passive model.
double fibre_stable_step(const SpecimenSpec& spec, const SpecimenSettings& settings);

}  // namespace ped::bodies::soft::rig
