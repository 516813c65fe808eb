// One output directory per run: summary.json, CSV time histories and run.log, written crash-safe.
//
// On open, summary.json is written at once with status "error termination" and the reason
// "incomplete: the process ended before the run finished", so a run that is killed or crashes still
// leaves a truthful summary. finish_normal() replaces it with status "normal termination";
// finish_error() keeps "error termination" with the given reason. summary.json is always replaced
// atomically (write to a temporary file, then rename), so it is never half-written.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <functional>
#include <memory>
#include <string>

namespace spdlog {
class logger;
}

namespace ped::output {

inline constexpr const char* kNormal = "normal termination";
inline constexpr const char* kError = "error termination";

/// The pedimpact version of this build (as in summary.json pedimpact_version).
const char* version();

/// Writes `j` (pretty-printed) to `path` through a temporary file and a rename.
void write_json_atomic(const std::string& path, const nlohmann::json& j);

class RunDirectory {
 public:
  /// Creates `dir` (and parents) and starts run.log and the provisional summary.json.
  /// `command` names the job ("injury", "muscle", "run") and is recorded in the summary.
  RunDirectory(const std::string& dir, const std::string& command);
  RunDirectory(const RunDirectory&) = delete;
  RunDirectory& operator=(const RunDirectory&) = delete;
  /// A directory destroyed without finish_*() (an exception escaped) records "error termination".
  ~RunDirectory();

  const std::string& dir() const { return dir_; }
  std::string path(const std::string& file) const;  ///< dir/file
  spdlog::logger& log();                            ///< this run's logger (run.log; not global)

  /// The summary under construction; fields set here are written by finish_*() and checkpoint().
  nlohmann::json& summary() { return summary_; }
  /// Rewrites summary.json now (still marked as incomplete error termination) with the fields so far.
  void checkpoint();

  void finish_normal();
  void finish_error(const std::string& reason);
  bool finished() const { return finished_; }
  double wall_time_s() const;

 private:
  void write_summary(const std::string& status, const std::string& reason);
  std::string dir_;
  nlohmann::json summary_;
  std::shared_ptr<spdlog::logger> log_;
  std::chrono::steady_clock::time_point start_;
  bool finished_ = false;
};

/// The life of one run directory, the same for every command that writes one (run, compare, muscle, injury):
/// opens `dir` (its provisional summary says "error termination" / incomplete), lets `body` fill it, then
/// finishes it: normal termination when `body` returns "", error termination with the reason it returns, or with
/// the message of a NumericalError it throws. Bad input found on the way (InputError) and internal errors are
/// written as the reason ("bad input: ...", "internal error: ...") and rethrown for the command to report.
/// Returns the reason ("" for normal termination).
std::string run_in_directory(const std::string& dir, const std::string& command,
                             const std::function<std::string(RunDirectory&)>& body);

/// A progress line on stderr (simulated time, wall time, ETA), shown only when stderr is a terminal.
class Progress {
 public:
  Progress(double t_end_s, std::string label);
  ~Progress();
  void update(double t_s);  ///< cheap: redraws at most 10 times a second
  void done();

 private:
  double t_end_;
  std::string label_;
  bool enabled_;
  std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace ped::output
