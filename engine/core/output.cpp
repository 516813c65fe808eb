#include "engine/core/output.h"

#include <spdlog/sinks/basic_file_sink.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "engine/core/error.h"

#ifndef PED_VERSION
#define PED_VERSION "unknown"
#endif

namespace ped::output {

namespace fs = std::filesystem;

const char* version() { return PED_VERSION; }

void write_json_atomic(const std::string& path, const nlohmann::json& j) {
  const std::string tmp = path + ".part";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(fmt::format("{}: cannot create the file", tmp));
    out << j.dump(2) << "\n";
    if (!out.flush()) throw InputError(fmt::format("{}: write failed (disk full?)", tmp));
  }
  fs::rename(tmp, path);
}

namespace {

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

constexpr const char* kIncomplete = "incomplete: the process ended before the run finished (killed or crashed)";

}  // namespace

RunDirectory::RunDirectory(const std::string& dir, const std::string& command)
    : dir_(dir), start_(std::chrono::steady_clock::now()) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec || !fs::is_directory(dir_))
    throw InputError(fmt::format("output directory '{}': cannot create it ({})", dir_, ec ? ec.message() : "not a directory"));
  auto sink = std::make_shared<spdlog::sinks::basic_file_sink_mt>(path("run.log"), /*truncate=*/true);
  log_ = std::make_shared<spdlog::logger>("run", sink);  // not registered: no global logger state
  log_->set_pattern("[%Y-%m-%d %H:%M:%S.%e] [%l] %v");
  log_->set_level(spdlog::level::debug);
  log_->flush_on(spdlog::level::info);
  summary_["command"] = command;
  summary_["pedimpact_version"] = PED_VERSION;
  summary_["started_utc"] = utc_now();
  log_->info("pedimpact {} {}: output directory {}", PED_VERSION, command, dir_);
  write_summary(kError, kIncomplete);
}

RunDirectory::~RunDirectory() {
  if (finished_) return;
  try {
    finish_error("aborted: an error ended the run before it finished (see run.log and the command's message)");
  } catch (...) {
    // A destructor must not throw; the provisional summary already says "error termination".
  }
}

std::string RunDirectory::path(const std::string& file) const { return (fs::path(dir_) / file).string(); }

spdlog::logger& RunDirectory::log() { return *log_; }

double RunDirectory::wall_time_s() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void RunDirectory::write_summary(const std::string& status, const std::string& reason) {
  nlohmann::json j = summary_;
  j["status"] = status;
  if (!reason.empty())
    j["reason"] = reason;
  else
    j.erase("reason");
  j["wall_time_s"] = wall_time_s();
  write_json_atomic(path("summary.json"), j);
}

void RunDirectory::checkpoint() { write_summary(kError, kIncomplete); }

void RunDirectory::finish_normal() {
  summary_["wall_time_s"] = wall_time_s();
  write_summary(kNormal, "");
  log_->info("normal termination after {:.3f} s wall time", wall_time_s());
  log_->flush();
  finished_ = true;
}

void RunDirectory::finish_error(const std::string& reason) {
  summary_["wall_time_s"] = wall_time_s();
  write_summary(kError, reason);
  log_->error("error termination: {}", reason);
  log_->flush();
  finished_ = true;
}

std::string run_in_directory(const std::string& dir, const std::string& command,
                             const std::function<std::string(RunDirectory&)>& body) {
  RunDirectory out(dir, command);
  std::string reason;
  try {
    reason = body(out);
  } catch (const NumericalError& e) {
    reason = e.what();
  } catch (const InputError& e) {
    out.finish_error(std::string("bad input: ") + e.what());
    throw;
  } catch (const std::exception& e) {
    out.finish_error(std::string("internal error: ") + e.what());
    throw;
  }
  if (reason.empty())
    out.finish_normal();
  else
    out.finish_error(reason);
  return reason;
}

// ---- progress ------------------------------------------------------------------------------------------

Progress::Progress(double t_end_s, std::string label)
    : t_end_(t_end_s),
      label_(std::move(label)),
      enabled_(isatty(STDERR_FILENO) == 1),
      start_(std::chrono::steady_clock::now()),
      last_(start_) {}

Progress::~Progress() { done(); }

void Progress::update(double t_s) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - last_ < std::chrono::milliseconds(100)) return;
  last_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double frac = t_end_ > 0 ? std::min(1.0, t_s / t_end_) : 1.0;
  const double eta = frac > 1e-9 ? wall * (1.0 - frac) / frac : 0.0;
  std::fprintf(stderr, "\r%s: t = %.4f / %.4f s  (%3.0f %%)  wall %.1f s  ETA %.1f s   ", label_.c_str(), t_s, t_end_,
               100.0 * frac, wall, eta);
  std::fflush(stderr);
}

void Progress::done() {
  if (!enabled_) return;
  std::fprintf(stderr, "\r%*s\r", 90, "");
  std::fflush(stderr);
  enabled_ = false;
}

}  // namespace ped::output
