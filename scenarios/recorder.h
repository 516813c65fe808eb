// Recorders: the outputs of a run, each a small object that declares its columns once, sees every step
// (on_step) and every output sample (on_sample), and puts what it measured into the RunResult (finish).
// Recorders::open() groups the declared columns by file ("t_s" first, then each recorder's columns in the order
// the recorders were added) and on_sample() checks that every recorder wrote exactly what it declared.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "bodies/assemble.h"
#include "bodies/kinematics.h"
#include "engine/core/csv.h"
#include "scenarios/result.h"
#include "scenarios/sim.h"

namespace ped::scenarios {

/// Largest |x| over the finite values of a trace (0 for none).
double max_abs(const std::vector<double>& v);

/// The body's state at one output sample, computed on first use and shared by the recorders.
class SampleFrame {
 public:
  SampleFrame(const Sim& sim, double t_s) : sim_(&sim), t_(t_s) {}
  double t() const { return t_; }
  /// Segment poses (body-model convention).
  const std::vector<bodies::Pose>& poses();
  /// Joint coordinates and rates.
  const bodies::JointState& joints();
  /// The vehicle frame V in W at t (identity without a vehicle).
  engine::Pose vehicle_frame() const;

 private:
  const Sim* sim_;
  double t_;
  std::optional<std::vector<bodies::Pose>> poses_;
  std::optional<bodies::JointState> joints_;
};

class Recorder {
 public:
  virtual ~Recorder() = default;
  virtual std::string name() const = 0;
  /// The run-directory file its columns go to ("" for none) and the columns, without "t_s".
  virtual std::string file() const { return {}; }
  virtual std::vector<std::string> columns() const { return {}; }
  /// After every step (and its health checks).
  virtual void on_step(const Sim&) {}
  /// At every output sample (t = 0 included): appends exactly columns().size() values to `row`.
  virtual void on_sample(const Sim&, SampleFrame&, std::vector<double>& row) { (void)row; }
  /// At the end of the run, normal or not: the recorder's part of the result.
  virtual void finish(const Sim&, RunResult&) {}
};

class Recorders {
 public:
  void add(std::unique_ptr<Recorder> r) { list_.push_back(std::move(r)); }
  /// Opens one CSV writer per declared file in `dir` (none when `dir` is empty: the values are still recorded).
  void open(const std::string& dir);
  void on_step(const Sim& sim);
  /// Throws std::logic_error naming the recorder when it wrote a number of values other than it declared.
  void on_sample(const Sim& sim, double t_s);
  /// Closes the files, puts the sample times into result.traces.t_s and lets every recorder fill its part of
  /// `result` (in the order they were added: a recorder may read what an earlier one put there).
  void finish(const Sim& sim, RunResult& result);
  const std::vector<std::unique_ptr<Recorder>>& list() const { return list_; }

 private:
  struct File {
    std::string name;
    std::vector<Recorder*> recorders;
    std::vector<std::size_t> counts;  ///< declared columns per recorder
    std::vector<std::string> columns;
    std::optional<csv::Writer> writer;
  };
  std::vector<std::unique_ptr<Recorder>> list_;
  std::vector<File> files_;
  std::vector<Recorder*> fileless_;
  std::vector<double> row_;
  std::vector<double> t_;  ///< the sample times [s]
};

}  // namespace ped::scenarios
