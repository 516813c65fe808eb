#include "scenarios/reproduce/reproduce.h"

#include <fmt/format.h>

#include <chrono>
#include <exception>
#include <condition_variable>
#include <filesystem>
#include <mutex>
#include <queue>
#include <thread>

#include "bodies/soft/rig/rig_file.h"
#include "engine/core/error.h"
#include "engine/core/output.h"
#include "scenarios/reproduce/measure.h"

namespace ped::reproduce {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

/// A few workers over a priority queue of tasks; a task may submit more (the stages that follow it). run() returns
/// when the queue is empty and no task is running.
class TaskPool {
 public:
  using Task = std::function<void(TaskPool&)>;
  void submit(int priority, Task t) {
    std::lock_guard<std::mutex> lock(m_);
    q_.push({priority, serial_++, std::move(t)});
    cv_.notify_one();
  }
  void run(int workers) {
    std::vector<std::thread> pool;
    for (int k = 1; k < workers; ++k) pool.emplace_back([this] { work(); });
    work();
    for (auto& t : pool) t.join();
    if (error_) std::rethrow_exception(error_);
  }

 private:
  struct Item {
    int priority;
    long serial;
    Task task;
    bool operator<(const Item& o) const { return priority != o.priority ? priority < o.priority : serial > o.serial; }
  };
  void work() {
    for (;;) {
      Task t;
      {
        std::unique_lock<std::mutex> lock(m_);
        cv_.wait(lock, [this] { return !q_.empty() || busy_ == 0; });
        if (q_.empty()) {
          cv_.notify_all();
          return;
        }
        t = q_.top().task;
        q_.pop();
        ++busy_;
      }
      try {
        t(*this);
      } catch (...) {  // a task's own failures are recorded by it; anything else ends the pool's run()
        std::lock_guard<std::mutex> lock(m_);
        if (!error_) error_ = std::current_exception();
      }
      std::lock_guard<std::mutex> lock(m_);
      --busy_;
      cv_.notify_all();
    }
  }
  std::mutex m_;
  std::condition_variable cv_;
  std::priority_queue<Item> q_;
  long serial_ = 0;
  int busy_ = 0;
  std::exception_ptr error_;
};

constexpr int kBodyPriority = 2, kImpactPriority = 3, kRigPriority = 1;
constexpr double kQuickSwing_s = 0.15;  ///< --quick: the swing to 150 ms (its first peak is at 65-85 ms)

std::string scenario_path(const ReproduceOptions& opt, const char* name) {
  return (fs::path(opt.scenario_dir) / name).string();
}

std::string rig_path(const ReproduceOptions& opt, const char* name) {
  return (fs::path(opt.data_dir) / "muscles" / "rigs" / name).string();
}

/// The impacts that start from a model's swing: its own, and the passive one from the hybrid swing's state.
std::vector<std::string> impacts_from(const std::string& model) {
  return model == "hybrid" ? std::vector<std::string>{"hybrid", "passive"} : std::vector<std::string>{model};
}

/// The shared state of one reproduction, guarded by `m`.
struct Stages {
  const ReproduceOptions& opt;
  PaperRuns runs;
  std::mutex m;

  void record(RunRecord rec) {
    std::lock_guard<std::mutex> lock(m);
    if (opt.on_run)
      opt.on_run(fmt::format("{:<28} {}{}{} ({:.0f} s)", rec.name, rec.status, rec.reason.empty() ? "" : ": ",
                             rec.reason, rec.wall_time_s));
    runs.records.push_back(std::move(rec));
  }
  std::string dir(const std::string& name) const {
    return opt.out_dir.empty() ? std::string() : (fs::path(opt.out_dir) / name).string();
  }

  bool interrupted() const { return opt.keep_going && !opt.keep_going(); }

  scenarios::CompareRun body_run(const std::string& name, const std::string& what, const std::string& file,
                                 const std::vector<std::string>& overrides) {
    if (interrupted()) {
      scenarios::CompareRun none;
      none.variant = {name, overrides};
      none.error = "not run: interrupted";
      record({name, what, "", output::kError, none.error, 0.0});
      return none;
    }
    const auto t0 = std::chrono::steady_clock::now();
    scenarios::CompareOptions co;
    co.out_dir = opt.out_dir;
    co.jobs = 1;
    co.run.data_dir = opt.data_dir;
    co.run.report = !opt.out_dir.empty();
    co.run.on_sample = opt.on_sample;
    scenarios::CompareRun run;
    try {
      const std::vector<scenarios::CompareVariant> v{{name, overrides}};
      run = scenarios::run_compare(scenarios::load_variants(file, v, {}, opt.data_dir), v, co).front();
    } catch (const InputError& e) {
      run.variant = {name, overrides};
      run.error = std::string("bad input: ") + e.what();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const std::string status = run.result ? run.result->status : std::string(output::kError);
    const std::string reason = run.result ? run.result->reason : run.error;
    record({name, what, run.dir, status, reason, wall});
    return run;
  }

  void rig_run(const std::string& name, const bodies::soft::rig::SoftRigSpec& spec) {
    if (interrupted()) return skipped("rigs-" + name, "single-volume rig " + spec.name, "interrupted");
    const auto t0 = std::chrono::steady_clock::now();
    bodies::soft::rig::SoftRigResult r;
    std::string status, reason;
    try {
      bodies::soft::rig::SoftRigSpec interruptible = spec;
      interruptible.run.keep_going = opt.keep_going;
      r = bodies::soft::rig::run_soft_rig(interruptible, dir("rigs-" + name));
      status = r.status;
      reason = r.error;
    } catch (const std::exception& e) {
      status = output::kError;
      reason = e.what();
    }
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    {
      std::lock_guard<std::mutex> lock(m);
      if (name == "force_length") {
        runs.force_length = r;
        runs.force_length_l_opt = spec.run.kind == bodies::soft::rig::FibreKind::mat_s15 ? spec.run.fibre.s15.lo
                                                                                         : spec.run.fibre.ehtm.l_ce_opt;
      }
      else runs.stress_strain[std::string(bodies::soft::rig::to_string(spec.run.kind))] = r;
    }
    record({"rigs-" + name, "single-volume rig " + spec.name + " (" + std::string(bodies::soft::rig::to_string(spec.run.kind)) + ")", dir("rigs-" + name),
            status, reason, wall});
  }

  void skipped(const std::string& name, const std::string& what, const std::string& why) {
    record({name, what, "", output::kError, "not run: " + why, 0.0});
  }

  void swing(TaskPool& pool, const std::string& model);
  void to_peak(TaskPool& pool, const std::string& model, double t_peak);
  void impact(const std::string& model, const std::string& checkpoint);
};

void Stages::swing(TaskPool& pool, const std::string& model) {
  scenarios::CompareRun run = body_run("swing-" + model, "gait swing, " + model + " (Figure 10)",
                                       scenario_path(opt, "gait-swing.yaml"), swing_overrides(opt, model));
  const bool ok = run.result && run.result->ok() && run.result->swing;
  const double t_peak = ok ? run.result->swing->peak_time_s : 0.0;
  {
    std::lock_guard<std::mutex> lock(m);
    runs.swings[model] = std::move(run);
  }
  if (!ok || t_peak <= 0.0) {
    skipped("to-peak-" + model, "swing to its peak", "the swing ended in error termination or had no peak");
    for (const auto& im : impacts_from(model))
      skipped("impact-" + im, "FCR 20 km/h from the swing", "no checkpoint from to-peak-" + model);
    return;
  }
  pool.submit(kBodyPriority, [this, model, t_peak](TaskPool& p) { to_peak(p, model, t_peak); });
}

void Stages::to_peak(TaskPool& pool, const std::string& model, double t_peak) {
  std::vector<std::string> set = swing_overrides(opt, model);
  set.push_back(fmt::format("simulation.duration_s={:.6f}", t_peak));
  set.push_back(fmt::format("output.checkpoint_times_s=[{:.6f}]", t_peak));
  scenarios::CompareRun run = body_run("to-peak-" + model, "gait swing to its peak, checkpoint",
                                       scenario_path(opt, "gait-swing.yaml"), set);
  std::string checkpoint;
  if (run.result && run.result->ok() && !run.result->run.checkpoints.empty() && !run.dir.empty())
    checkpoint = (fs::path(run.dir) / run.result->run.checkpoints.back().file).string();
  {
    std::lock_guard<std::mutex> lock(m);
    runs.to_peak[model] = std::move(run);
    if (!checkpoint.empty()) runs.checkpoints[model] = checkpoint;
  }
  for (const auto& im : impacts_from(model)) {
    if (checkpoint.empty())
      skipped("impact-" + im, "FCR 20 km/h from the swing", "no checkpoint from to-peak-" + model);
    else
      pool.submit(kImpactPriority, [this, im, checkpoint](TaskPool&) { impact(im, checkpoint); });
  }
}

void Stages::impact(const std::string& model, const std::string& checkpoint) {
  scenarios::CompareRun run =
      body_run("impact-" + model, "FCR 20 km/h from the swing's peak, " + model + " (Figures 12-14)",
               scenario_path(opt, "paper-impact-from-swing.yaml"), impact_overrides(opt, model, checkpoint));
  std::lock_guard<std::mutex> lock(m);
  runs.impacts[model] = std::move(run);
}

}  // namespace

bool Reproduction::runs_ok() const {
  for (const auto& r : runs.records)
    if (r.status != output::kNormal) return false;
  return !runs.records.empty();
}

bool Reproduction::checks_ok() const {
  for (const auto& o : outcomes)
    if (o.item->check && !(o.agrees && *o.agrees)) return false;
  return true;
}

std::map<std::string, bodies::soft::rig::SoftRigSpec> paper_rigs(const ReproduceOptions& opt) {
  namespace rig = bodies::soft::rig;
  // --quick: the 8/2 mesh (81 nodes against 208), a 0.1 s settle (q 0.93 instead of 0.997), and for the
  // force-length only the lengths from the rest length up, where the check applies.
  const std::vector<std::string> quick_ss{"mesh={elements_per_length: 8, cross_section_cells: 2}", "settle_s=0.1"};
  const std::vector<std::string> quick_fl{"mesh={elements_per_length: 8, cross_section_cells: 2}", "settle_s=0.08",
                                          "belly_length_rel=[1.0, 1.15, 1.3]"};
  const auto with = [&](std::vector<std::string> set, const std::vector<std::string>& more) {
    if (opt.quick) set.insert(set.end(), more.begin(), more.end());
    return set;
  };
  const std::string ss = rig_path(opt, "rabbit_ta_stress_strain.yaml"), fl = rig_path(opt, "rabbit_ta_force_length.yaml");
  std::map<std::string, rig::SoftRigSpec> out;
  out["stress_strain-ehtm_modified"] = rig::load_soft_rig(ss, with({"model=ehtm_modified"}, quick_ss));
  out["stress_strain-mat_s15"] =
      rig::load_soft_rig(ss, with({"model=mat_s15", "params=rabbit_tibialis_anterior_s15"}, quick_ss));
  out["stress_strain-ehtm"] = rig::load_soft_rig(ss, with({"model=ehtm"}, quick_ss));
  out["force_length"] = rig::load_soft_rig(fl, with({"model=ehtm_modified"}, quick_fl));
  return out;
}

std::vector<std::string> swing_overrides(const ReproduceOptions& opt, const std::string& model) {
  std::vector<std::string> set{"muscles.representation=" + model, "body.soft_muscles=true",
                               "body.muscle_mesh={elements_per_length: 8, cross_section_cells: 2}"};
  if (opt.quick) set.push_back(fmt::format("simulation.duration_s={:g}", kQuickSwing_s));
  set.insert(set.end(), opt.overrides.begin(), opt.overrides.end());
  return set;
}

std::vector<std::string> impact_overrides(const ReproduceOptions& opt, const std::string& model,
                                          const std::string& checkpoint) {
  std::vector<std::string> set{"muscles.representation=" + model, "initial_state=" + checkpoint};
  set.insert(set.end(), opt.overrides.begin(), opt.overrides.end());
  return set;
}

Reproduction reproduce_paper(const ReproduceOptions& opt) {
  const auto t0 = std::chrono::steady_clock::now();
  Reproduction out;
  out.paper = load_paper(opt.paper, opt.data_dir);
  out.quick = opt.quick;
  // Bad input before anything runs: the rig files and the swings' scenarios with their overrides (the impacts' need
  // a checkpoint, so only their keys can be checked: with the scenario's own initial_state absent).
  const auto rigs = paper_rigs(opt);
  for (const char* model : {"1d", "hybrid"})
    scenarios::load_variants(scenario_path(opt, "gait-swing.yaml"), {{std::string("swing-") + model, swing_overrides(opt, model)}},
                             {}, opt.data_dir);
  scenarios::load_variants(scenario_path(opt, "paper-impact-from-swing.yaml"), {{"impacts", opt.overrides}}, {},
                           opt.data_dir);
  if (!opt.out_dir.empty()) fs::create_directories(opt.out_dir);

  Stages st{opt, {}, {}};
  TaskPool pool;
  for (const char* model : {"hybrid", "1d"})
    pool.submit(kBodyPriority, [&st, m = std::string(model)](TaskPool& p) { st.swing(p, m); });
  for (const auto& [name, spec] : rigs)
    pool.submit(kRigPriority, [&st, n = name, s = spec](TaskPool&) { st.rig_run(n, s); });
  pool.run(std::max(1, opt.jobs));

  out.runs = std::move(st.runs);
  out.measured = measure(out.runs);
  out.outcomes = evaluate(out.paper, out.measured);
  out.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

json paper_json(const Reproduction& r) {
  json j;
  j["paper"] = r.paper.name;
  j["title"] = r.paper.title;
  j["paper_file"] = r.paper.file;
  j["mode"] = r.quick ? "quick" : "full";
  j["wall_time_s"] = r.wall_time_s;
  j["runs"] = json::array();
  for (const auto& rec : r.runs.records)
    j["runs"].push_back({{"name", rec.name}, {"what", rec.what}, {"dir", rec.dir}, {"status", rec.status},
                         {"reason", rec.reason}, {"wall_time_s", rec.wall_time_s}});
  j["checkpoints"] = r.runs.checkpoints;
  int agree = 0, disagree = 0, missing = 0, checks_failed = 0;
  j["items"] = json::array();
  for (const auto& o : r.outcomes) {
    j["items"].push_back(outcome_json(o));
    if (!o.agrees) ++missing;
    else if (*o.agrees) ++agree;
    else ++disagree;
    if (o.item->check && !(o.agrees && *o.agrees)) ++checks_failed;
  }
  j["measured"] = r.measured;
  j["summary"] = {{"items", r.outcomes.size()}, {"agree", agree},          {"disagree", disagree},
                  {"not_measured", missing},    {"checks_failed", checks_failed}, {"runs_ok", r.runs_ok()}};
  return j;
}

}  // namespace ped::reproduce
