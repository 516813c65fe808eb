#include "scenarios/recorder.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <stdexcept>

namespace ped::scenarios {

double max_abs(const std::vector<double>& v) {
  double m = 0.0;
  for (double x : v)
    if (std::isfinite(x)) m = std::max(m, std::abs(x));
  return m;
}

const std::vector<bodies::Pose>& SampleFrame::poses() {
  if (!poses_) poses_ = bodies::segment_poses(*sim_->world, sim_->body);
  return *poses_;
}

const bodies::JointState& SampleFrame::joints() {
  if (!joints_) joints_ = bodies::joint_state(*sim_->world, sim_->body);
  return *joints_;
}

engine::Pose SampleFrame::vehicle_frame() const {
  return sim_->vehicle ? sim_->vehicle->vehicle->frame_now(*sim_->world) : engine::Pose{};
}

void Recorders::open(const std::string& dir) {
  files_.clear();
  fileless_.clear();
  for (const auto& r : list_) {
    const std::string f = r->file();
    if (f.empty()) {
      fileless_.push_back(r.get());
      continue;
    }
    auto it = std::find_if(files_.begin(), files_.end(), [&](const File& x) { return x.name == f; });
    if (it == files_.end()) {
      files_.push_back(File{f, {}, {}, {"t_s"}, std::nullopt});
      it = files_.end() - 1;
    }
    auto cols = r->columns();
    it->recorders.push_back(r.get());
    it->counts.push_back(cols.size());
    for (auto& c : cols) it->columns.push_back(std::move(c));
  }
  if (dir.empty()) return;
  for (auto& f : files_) f.writer.emplace((std::filesystem::path(dir) / f.name).string(), f.columns);
}

void Recorders::on_step(const Sim& sim) {
  for (const auto& r : list_) r->on_step(sim);
}

namespace {
void check_count(const Recorder& r, std::size_t wrote, std::size_t declared) {
  if (wrote != declared)
    throw std::logic_error(fmt::format("recorder '{}' wrote {} values at an output sample but declares {} columns{}",
                                       r.name(), wrote, declared, r.file().empty() ? "" : " in " + r.file()));
}
}  // namespace

void Recorders::on_sample(const Sim& sim, double t_s) {
  t_.push_back(t_s);
  SampleFrame frame(sim, t_s);
  for (auto& f : files_) {
    row_.assign(1, t_s);
    for (std::size_t i = 0; i < f.recorders.size(); ++i) {
      const std::size_t before = row_.size();
      f.recorders[i]->on_sample(sim, frame, row_);
      check_count(*f.recorders[i], row_.size() - before, f.counts[i]);
    }
    if (f.writer) f.writer->row(row_);
  }
  for (Recorder* r : fileless_) {
    row_.clear();
    r->on_sample(sim, frame, row_);
    check_count(*r, row_.size(), 0);
  }
}

void Recorders::finish(const Sim& sim, RunResult& result) {
  for (auto& f : files_)
    if (f.writer) f.writer->close();
  result.traces.t_s = t_;
  for (const auto& r : list_) r->finish(sim, result);
}

}  // namespace ped::scenarios
