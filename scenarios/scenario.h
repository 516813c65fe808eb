// The scenario: what `pedimpact run SCENARIO.yaml` simulates, as typed, validated plain data.
//
// Keys (SI unless the key carries its unit; defaults in brackets):
//   name: text                                   [file stem]
//   body:
//     model: am50                                [am50]   (data/bodies/<model>/)
//     posture: <file in data/bodies/<model>/postures/ without .yaml>   [tb024_midstance]
//     struck_side: right | left                  [right]  the side facing the vehicle
//     soft_muscles: true | false                 [true on bullet, false on ode]
//     muscle_mesh: { elements_per_length, cross_section_cells }  (soft muscles only; defaults in
//                                                  data/bodies/am50/muscles/muscles.yaml mesh)
//     hip_fixed: true | false                    [false]  pelvis fixed to the world (gait rigs)
//     posture_hold: true | false                 [false]  PD hold of the initial posture (stand-in for tone)
//   muscles:
//     representation: passive | 1d | hybrid      [passive]
//   vehicle:                                     (absent: no vehicle)
//     type: <file in data/vehicles/ without .yaml>
//     speed_kmh: > 0
//     first_contact_time_s: >= 0                 [0.005]  the vehicle starts this far from first contact
//     lateral_offset_m: number                   [0]      pedestrian centre relative to the vehicle centreline
//     braking: { start_s: >= 0, deceleration_mps2: >= 0 }  (optional)
//   simulation:
//     backend: bullet | ode                      [bullet]
//     dt_s: > 0                                  [1e-4]
//     duration_s: > 0                            [0.3]
//     substeps: 1..64                            [2]  internal engine steps per dt (the AM50 bone springs need 2
//                                                      at dt = 1e-4 s; loads of our own code are held over them)
//     solver_iterations: 1..1000                 [50]  Bullet SI / ODE QuickStep iterations per sub-step (ODE's
//                                                      default world_step stepper is direct and ignores it)
//   ground:
//     friction: >= 0                             [0.3]  (TB024 boundary conditions, tb024-and-pedestrian-data.md §2.3)
//   output:
//     sample_rate_hz: > 0                        [10000]  time histories; head acceleration at >= 10 kHz
//     vtk: true | false                          [false]  vtk/ series of bones and soft volumes (.vtu + .pvd)
//     vtk_sample_rate_hz: > 0                    [200]    frames per second of simulated time in vtk/
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "engine/api/world.h"

namespace ped::scenarios {

enum class MuscleRepresentation { passive, one_d, hybrid };

/// Mesh resolution overrides; absent values take the muscle library's defaults (muscles.yaml mesh).
struct MuscleMesh {
  std::optional<int> elements_per_length;  ///< tetrahedral cells along a muscle's length [-]
  std::optional<int> cross_section_cells;  ///< cells across the cross-section (each direction) [-]
};

struct BodySpec {
  std::string model = "am50";
  std::string posture = "tb024_midstance";
  bool struck_right = true;  ///< struck side: true = right side faces the vehicle
  bool soft_muscles = true;  ///< soft leg-muscle volumes (bullet only; parse_scenario: default true on bullet)
  MuscleMesh muscle_mesh;
  bool hip_fixed = false;
  bool posture_hold = false;
};

struct BrakingSpec {
  double start_s = 0.0;            ///< time the deceleration starts [s]
  double deceleration_mps2 = 0.0;  ///< a [m/s^2] >= 0
};

struct VehicleSpec {
  std::string type;                   ///< data/vehicles/<type>.yaml
  double speed_mps = 0.0;             ///< v0 [m/s] (from speed_kmh)
  double first_contact_time_s = 0.005;
  double lateral_offset_m = 0.0;
  std::optional<BrakingSpec> braking;
};

struct SimulationSpec {
  engine::Backend backend = engine::Backend::bullet;
  double dt_s = 1.0e-4;
  double duration_s = 0.3;
  int substeps = 2;  ///< engine sub-steps per dt [-]
  int solver_iterations = 50;  ///< constraint-solver iterations per sub-step [-] (engine::WorldSettings)
};

struct OutputSpec {
  double sample_rate_hz = 10000.0;
  bool vtk = false;
  double vtk_sample_rate_hz = 200.0;  ///< [Hz]
};

struct Scenario {
  std::string name;
  std::string source;        ///< the file it came from
  std::string resolved_yaml; ///< the file with --set overrides applied (written into summary.json)
  BodySpec body;
  MuscleRepresentation muscles = MuscleRepresentation::passive;
  std::optional<VehicleSpec> vehicle;
  SimulationSpec simulation;
  double ground_friction = 0.3;
  OutputSpec output;
};

/// Loads and validates a scenario file with `--set` overrides. Every problem is reported together
/// (ped::InputError with file:line:column and key paths). `data_dir` is where bodies/ and vehicles/ are.
Scenario load_scenario(const std::string& path, const std::vector<std::string>& overrides = {},
                       const std::string& data_dir = PED_DATA_DIR);
/// The same from YAML text (`name` stands for the file in messages).
Scenario parse_scenario(const std::string& text, const std::string& name, const std::vector<std::string>& overrides = {},
                        const std::string& data_dir = PED_DATA_DIR);

std::string to_string(MuscleRepresentation m);

}  // namespace ped::scenarios
