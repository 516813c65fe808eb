// `pedimpact reproduce paper`: the seed paper's experiments run one after the other as stages, their results
// measured (measure.h), set beside the paper's (paper_items.h) and written as paper.json and paper.html
// (paper_page.h). docs/reproduce.md lists the runs, their settings and the measured report.
//
//   rigs      the single-volume rabbit TA rigs (bodies/soft/rig): stress-strain with the modified EHTM, *MAT_S15 and
//             the whole-strand EHTM (Table 1, Figures 5, 6), force-length at q = 0.3 (Figure 7)
//   swings    scenarios/gait-swing.yaml with the soft volumes, 1d and hybrid (Figure 10): each swing's first peak
//   to-peak   each swing again, to its peak, writing the checkpoint there
//   impacts   scenarios/paper-impact-from-swing.yaml from the checkpoints: 1d and hybrid from their own, passive
//             from the hybrid one's (Figures 12-14, bone strain, the patella)
//
// The runs go to DIR/<run>/ (each a run directory of its own, kept whatever happens to the others) and run `jobs`
// at a time; a stage starts a run as soon as what it needs is there (the impacts after their swings' checkpoints,
// the rigs meanwhile). --quick: the rigs on the 8/2 mesh with short settles and fewer points, the swings to 150 ms.
#pragma once

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "bodies/soft/rig/volume_rig.h"
#include "scenarios/compare.h"
#include "scenarios/reproduce/paper_items.h"

namespace ped::reproduce {

struct ReproduceOptions {
  std::string out_dir;                         ///< DIR ("" writes nothing but the runs' results in memory)
  bool quick = false;                          ///< --quick
  int jobs = 1;                                ///< runs at the same time
  std::string paper = "paper_26-0163";         ///< data/papers/<paper>.yaml
  std::string data_dir = PED_DATA_DIR;
  std::string scenario_dir = PED_SCENARIO_DIR;  ///< gait-swing.yaml, paper-impact-from-swing.yaml
  std::vector<std::string> overrides;          ///< --set for every body run (e.g. simulation.duration_s=0.2)
  /// Called after each run with a line saying what ended (from the worker's thread, one call at a time).
  std::function<void(const std::string&)> on_run;
  /// Called at the body runs' output samples; false stops them (error termination "interrupted").
  std::function<bool(double t_s)> on_sample;
  /// Asked before each run starts; false: the run is not started (recorded as "not run: interrupted").
  std::function<bool()> keep_going;
};

/// One run of the reproduction: its name (DIR/<name>), what it is, how it ended.
struct RunRecord {
  std::string name, what, dir, status, reason;
  double wall_time_s = 0.0;
};

/// Everything the stages produced (a run that failed has no result; its record says why).
struct PaperRuns {
  std::map<std::string, bodies::soft::rig::SoftRigResult> stress_strain;  ///< by fibre model
  std::optional<bodies::soft::rig::SoftRigResult> force_length;            ///< modified EHTM
  double force_length_l_opt = 0.0;  ///< its fibres' l_CE,opt [m] (the force-length's length unit)
  std::map<std::string, scenarios::CompareRun> swings;                    ///< "1d", "hybrid" (Figure 10)
  std::map<std::string, scenarios::CompareRun> to_peak;                   ///< the checkpointing runs
  std::map<std::string, std::string> checkpoints;                         ///< model -> checkpoint file
  std::map<std::string, scenarios::CompareRun> impacts;                   ///< "passive", "1d", "hybrid"
  std::vector<RunRecord> records;                                         ///< in the order they ended
};

struct Reproduction {
  Paper paper;
  bool quick = false;
  PaperRuns runs;
  nlohmann::json measured;            ///< flat: key -> number | text | null (measure.h)
  std::vector<ItemOutcome> outcomes;  ///< one per paper item
  double wall_time_s = 0.0;
  bool runs_ok() const;               ///< every run ended in normal termination
  bool checks_ok() const;             ///< every check item agrees
};

/// The rig specs of the reproduction (quick or full), by run name: "stress_strain-<model>", "force_length".
/// Throws InputError for a bad rig file.
std::map<std::string, bodies::soft::rig::SoftRigSpec> paper_rigs(const ReproduceOptions& opt);

/// The --set overrides of the swings (both models) and of the impacts, as the stages use them.
std::vector<std::string> swing_overrides(const ReproduceOptions& opt, const std::string& model);
std::vector<std::string> impact_overrides(const ReproduceOptions& opt, const std::string& model,
                                          const std::string& checkpoint);

/// Runs every stage, measures and compares. Bad input (a rig file, a scenario, an override, the paper file) throws
/// InputError before anything runs; a run that fails is recorded and the stages that need it are skipped (their
/// records say so).
Reproduction reproduce_paper(const ReproduceOptions& opt);

/// paper.json: {paper, title, mode, wall_time_s, runs: [...], items: [outcome_json...], measured, summary: {items,
/// agree, disagree, not_measured, checks_failed}}.
nlohmann::json paper_json(const Reproduction& r);

}  // namespace ped::reproduce
