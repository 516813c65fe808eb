// The 1D muscles' recorder (muscles.csv and the muscles part of the result) and the gait swing's.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "bodies/measure.h"
#include "engine/core/units.h"
#include "scenarios/recorders.h"

namespace ped::scenarios {

namespace {

/// muscles.csv: per muscle stim, activation, l_MTC, v_MTC, l_CE, F_MTC, F_CE, F_PEE, F_SEE at every output sample; the
/// hybrid fibres add each muscle's shortest and longest strand (their own MTC lengths, bodies/active_muscles.h).
class MuscleRecorder final : public Recorder {
 public:
  explicit MuscleRecorder(const Sim& sim) : hybrid_(sim.muscles->representation() == "hybrid") {
    facts_.representation = sim.muscles->representation();
    if (hybrid_) facts_.fibre_model = sim.scenario.muscles.fibre_model == HybridFibreModel::ehtm_modified ? "ehtm_modified" : "ehtm";
    for (std::size_t i = 0; i < sim.muscles->size(); ++i) {
      MuscleFacts::Muscle m;
      m.name = sim.muscles->muscle_name(i);
      m.active = sim.muscles->active(i);
      facts_.muscles.push_back(m);
    }
  }
  std::string name() const override { return "muscles"; }
  std::string file() const override { return "muscles.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (const auto& m : facts_.muscles) {
      for (const char* q : {"stim", "activation", "l_MTC_m", "v_MTC_mps", "l_CE_m", "F_MTC_N", "F_CE_N", "F_PEE_N", "F_SEE_N"})
        c.push_back(fmt::format("{}_{}", m.name, q));
      if (hybrid_)
        for (const char* q : {"strand_l_min_m", "strand_l_max_m"}) c.push_back(fmt::format("{}_{}", m.name, q));
    }
    return c;
  }
  void on_sample(const Sim& sim, SampleFrame&, std::vector<double>& row) override {
    const auto samples = sim.muscles->sample(*sim.world);
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const muscles::MuscleOutput& o = samples[i].out;
      row.insert(row.end(), {o.stim, o.q, o.l_mtc, o.v_mtc, o.l_ce, samples[i].tension, o.f_ce, o.f_pee, o.f_see});
      MuscleFacts::Muscle& m = facts_.muscles[i];
      if (hybrid_) {
        row.insert(row.end(), {samples[i].strand_l_min, samples[i].strand_l_max});
        m.strands = samples[i].strands;
        m.strand_length_spread_max_m =
            std::max(m.strand_length_spread_max_m, samples[i].strand_l_max - samples[i].strand_l_min);
      }
      m.f_mtc_max_N = std::max(m.f_mtc_max_N, samples[i].tension);
      m.activation_max = std::max(m.activation_max, o.q);
      m.stim_max = std::max(m.stim_max, o.stim);
    }
  }
  void finish(const Sim& sim, RunResult& r) override {
    facts_.ce_work_J = sim.muscles->ce_work();
    facts_.activation_dynamics = muscles::to_string(sim.scenario.muscles.dynamics);
    facts_.controller = muscles::to_string(sim.scenario.muscles.controller.kind);
    const bodies::MuscleStableStep stable = sim.muscles->stable_step();
    facts_.stable_step_s = stable.h;
    facts_.stable_step_at = stable.at;
    facts_.substeps = static_cast<int>(std::llround(sim.scenario.simulation.dt_s / sim.settings.dt));
    r.muscles = facts_;
  }

 private:
  bool hybrid_ = false;
  MuscleFacts facts_;
};

/// The swing leg (the struck side) of a gait rig: the first time its included knee angle reaches 177 deg (the
/// paper's end of swing, Figure 10), checked every step and linearly interpolated between steps (the knee may stay
/// above 177 deg for only a few ms, shorter than an output interval), the largest included knee and hip angles, and
/// the swing's first peak: the step of the largest knee angle before the knee first falls kPeakDrop below it (the
/// paper's impact time, "the time required to reach the highest hip and knee angles"). Traces at the output samples:
/// "swing_knee_included", "swing_hip_included" [deg].
class SwingRecorder final : public Recorder {
 public:
  explicit SwingRecorder(const Sim& sim) { observe(sim); }
  std::string name() const override { return "swing"; }
  void on_step(const Sim& sim) override { observe(sim); }
  void on_sample(const Sim&, SampleFrame&, std::vector<double>&) override {
    knee_trace_.push_back(knee_prev_);
    hip_trace_.push_back(hip_prev_);
  }
  void finish(const Sim&, RunResult& r) override {
    r.swing = facts_;
    r.traces.series["swing_knee_included"] = std::move(knee_trace_);
    r.traces.series["swing_hip_included"] = std::move(hip_trace_);
  }

 private:
  void observe(const Sim& sim) {
    const double t = sim.world->time();
    const auto poses = bodies::segment_poses(*sim.world, sim.body);
    const double knee = units::to_deg(bodies::included_knee_angle(sim.body.model, poses, sim.side));
    const double hip = units::to_deg(bodies::included_hip_angle(sim.body.model, poses, sim.side));
    if (!facts_.time_to_177_s && knee >= kTarget)
      facts_.time_to_177_s = t_prev_ < 0.0 || knee_prev_ >= kTarget
                                 ? t
                                 : t_prev_ + (t - t_prev_) * (kTarget - knee_prev_) / (knee - knee_prev_);
    facts_.knee_included_max_deg = std::max(facts_.knee_included_max_deg, knee);
    facts_.hip_included_max_deg = std::max(facts_.hip_included_max_deg, hip);
    if (!peak_passed_) {
      if (t_prev_ < 0.0 || knee > facts_.knee_at_peak_deg) {
        facts_.peak_time_s = t;
        facts_.knee_at_peak_deg = knee;
        facts_.hip_at_peak_deg = hip;
      } else if (knee < facts_.knee_at_peak_deg - kPeakDrop) {
        peak_passed_ = true;
      }
      facts_.peak_reached = peak_passed_;
    }
    t_prev_ = t;
    knee_prev_ = knee;
    hip_prev_ = hip;
  }

  static constexpr double kTarget = 177.0;  ///< [deg] the paper's knee and hip angles at its impact times
  static constexpr double kPeakDrop = 2.0;  ///< [deg] fall below the running maximum that ends the first peak
  SwingFacts facts_;
  double t_prev_ = -1.0, knee_prev_ = 0.0, hip_prev_ = 0.0;
  bool peak_passed_ = false;
  std::vector<double> knee_trace_, hip_trace_;
};

}  // namespace

std::unique_ptr<Recorder> muscle_recorder(const Sim& sim) { return std::make_unique<MuscleRecorder>(sim); }
std::unique_ptr<Recorder> swing_recorder(const Sim& sim) { return std::make_unique<SwingRecorder>(sim); }

}  // namespace ped::scenarios
