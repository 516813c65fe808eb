// `pedimpact muscle RIG.yaml [-o DIR] [--set key.path=value]...`: single-muscle rigs (isometric, isotonic,
// quick release, ramp, force-length sweep) for the EHTM, modified EHTM, *MAT_S15 and *MAT_156 models, and the
// single-volume hybrid rigs (rig: soft_stress_strain, soft_force_length: one soft muscle volume between two rigid
// bodies). The rig formats are documented in docs/muscle-rigs.md; the work is done by ped::muscles::run_rig() and
// ped::bodies::soft::rig::run_soft_rig().
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "apps/command.h"
#include "apps/signals.h"
#include "bodies/soft/rig/rig_file.h"
#include "engine/core/error.h"
#include "muscles/rig.h"

namespace ped::app {

namespace {
struct MuscleArgs {
  std::string rig_file;
  std::string out_dir;
  std::vector<std::string> overrides;
};

/// A single-volume rig: runs it and prints one line per strain rate or the force-length summary.
int run_soft(const MuscleArgs& args) {
  namespace sr = bodies::soft::rig;
  sr::SoftRigSpec spec = sr::load_soft_rig(args.rig_file, args.overrides);
  spec.run.keep_going = [] { return !interrupted(); };  // its runs take minutes: Ctrl-C ends them, files kept
  catch_signals();
  const std::string dir = args.out_dir.empty() ? sr::default_soft_output_dir(spec) : args.out_dir;
  const sr::SoftRigResult r = sr::run_soft_rig(spec, dir);
  std::printf("muscle rig %s (%s, %s, specimen %s, %d nodes, dt %.3g s) -> %s\n", spec.name.c_str(), sr::to_string(spec.kind),
              sr::to_string(spec.run.kind), spec.specimen.name.c_str(), r.nodes, r.dt, dir.c_str());
  for (const sr::StressStrainRun& run : r.runs)
    std::printf("  %g 1/s: %s; stress %.4g kPa at start, %.4g kPa at strain %g; NRMSE %.3g; J_min %.3g; layer strains "
                "%.3g..%.3g\n",
                run.rate, run.status.c_str(), 1e-3 * run.stress_start, 1e-3 * run.stress_end, spec.strain, run.nrmse,
                run.j_min, run.layer_strain_min, run.layer_strain_max);
  if (spec.kind == sr::SoftRigKind::force_length)
    std::printf("  %zu lengths: F_active near l_opt %.4g N, |f_norm - F_isom| max %.3g, rms %.3g; at rest %.4g N vs EHTM alone "
                "%.4g N\n",
                r.points.size(), r.f_opt_active, r.deviation_max, r.deviation_rms, r.force_rest, r.force_rest_ehtm);
  std::fflush(stdout);
  if (r.status != "normal termination") {
    std::fprintf(stderr, "error termination: %s\n", r.error.c_str());
    return 1;
  }
  return 0;
}
}  // namespace

void add_muscle_command(CLI::App& app, Registry& reg) {
  auto args = std::make_shared<MuscleArgs>();
  CLI::App* sub = app.add_subcommand(
      "muscle",
      "Single-muscle rig: isometric | isotonic | quick_release | ramp | force_length for the ehtm, "
      "ehtm_modified, mat_s15 and mat_156 models; writes muscle.csv (or force_length.csv) and summary.json; "
      "single-volume hybrid rig: soft_stress_strain | soft_force_length (stress_strain.csv or force_length.csv) "
      "(docs/muscle-rigs.md)");
  sub->add_option("rig", args->rig_file, "rig file (YAML), e.g. data/muscles/rigs/piglet_isometric.yaml")
      ->required();
  sub->add_option("-o,--output", args->out_dir, "run directory (default results/muscle-<rig file stem>)");
  sub->add_option("--set", args->overrides,
                  "override a key of the rig file, key.path=value (repeatable), e.g. --set load_mass=0.4 or "
                  "--set 'muscle.params={base: piglet, f_max: 35}'")
      ->allow_extra_args(false);  // one value per --set, so `--set a=1 RIG.yaml` keeps RIG.yaml positional

  reg.add(sub, [args]() -> int {
    if (bodies::soft::rig::is_soft_rig_file(args->rig_file, args->overrides)) return run_soft(*args);
    const muscles::RigSpec spec = muscles::load_rig(args->rig_file, args->overrides);
    const std::string dir = args->out_dir.empty() ? muscles::default_output_dir(spec) : args->out_dir;
    const muscles::RigResult r = muscles::run_rig(spec, dir);
    if (spec.kind == muscles::RigKind::force_length) {
      std::printf("muscle rig %s (force_length, %s): %zu points, q peak %.4g -> %s\n", spec.name.c_str(),
                  muscles::to_string(spec.muscle.kind), r.force_length.size(), r.q_peak, dir.c_str());
    } else {
      std::printf("muscle rig %s (%s, %s, %s): F_MTC peak %.6g N, v_CE min %.6g m/s, v_MTC min %.6g m/s, "
                  "q peak %.6g -> %s\n",
                  spec.name.c_str(), muscles::to_string(spec.kind), muscles::to_string(spec.muscle.kind),
                  muscles::to_string(spec.integrator.kind), r.f_mtc_peak, r.v_ce_min, r.v_mtc_min, r.q_peak,
                  dir.c_str());
    }
    if (r.status != "normal termination") {
      std::fprintf(stderr, "error termination: %s\n", r.error.c_str());
      std::fflush(stdout);
      return 1;
    }
    std::fflush(stdout);
    return 0;
  });
}

}  // namespace ped::app
