// The head: COG acceleration every step, HIC and the HIC15 spike warning (recorders.h).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "engine/core/units.h"
#include "injury/head_risk.h"
#include "scenarios/recorders.h"

namespace ped::scenarios {

using engine::Vec3;

namespace {

class Head final : public Recorder {
 public:
  explicit Head(const Sim& sim) : v_prev_(sim.world->linear_velocity(sim.head)) {}
  std::string name() const override { return "head"; }
  std::string file() const override { return "timeseries.csv"; }
  std::vector<std::string> columns() const override {
    return {"head_acc_x_mps2", "head_acc_y_mps2", "head_acc_z_mps2", "head_acc_res_g"};
  }
  /// a = (v(t) - v(t - dt)) / dt of the head's COM; the head touched the vehicle over the step if the contact
  /// computed before it has a point on the head.
  void on_step(const Sim& sim) override {
    const double dt = sim.settings.dt;
    const Vec3 v = sim.world->linear_velocity(sim.head);
    const Vec3 a = (v - v_prev_) / dt;
    v_prev_ = v;
    bool touches = false;
    if (sim.vehicle)
      for (const auto& c : sim.vehicle->vehicle->contact().contacts()) touches |= c.body == sim.head;
    t_.push_back(sim.world->time());
    contact_.push_back(touches ? 1 : 0);
    ax_.push_back(a.x());
    ay_.push_back(a.y());
    az_.push_back(a.z());
  }
  void on_sample(const Sim&, SampleFrame&, std::vector<double>& row) override {
    const Vec3 a = t_.empty() ? Vec3::Zero() : Vec3(ax_.back(), ay_.back(), az_.back());
    for (int k = 0; k < 3; ++k) row.push_back(a[k]);
    row.push_back(a.norm() / units::g0);
  }
  void finish(const Sim& sim, RunResult& r) override;

 private:
  injury::HeadAssessment assess(const Sim& sim) const;
  double contact_share(const injury::HicResult& hic) const;
  std::string neck_at_limit(const Sim& sim, const RunResult& r, const injury::HeadAssessment& h) const;

  Vec3 v_prev_;
  std::vector<double> t_, ax_, ay_, az_;  ///< every step [s, m/s^2]
  std::vector<char> contact_;             ///< every step: the head touched the vehicle
};

/// CFC 1000 when the head is sampled at >= 10 kHz (the filter's minimum rate ratio), unfiltered otherwise.
injury::HeadAssessment Head::assess(const Sim& sim) const {
  injury::HeadInput in;
  in.t_s = t_;
  in.acc_mps2 = {ax_, ay_, az_};
  injury::HeadOptions opt;
  const double fs_hz = 1.0 / sim.settings.dt;
  opt.cfc_hz = fs_hz >= opt.filter.min_rate_ratio * 1000.0 * (1.0 - 1e-9) ? 1000.0 : 0.0;
  const auto curves = injury::load_head_risk_curves(sim.data_dir + "/injury/head_risk.yaml");
  return injury::assess_head(in, opt, curves.front());
}

/// Share of the HIC15 window with the head touching the vehicle: 0 means the peak is not the head impact but a
/// load through the neck (a joint reaching its hard limit gives a one-step spike).
double Head::contact_share(const injury::HicResult& hic) const {
  std::size_t in = 0, touch = 0;
  for (std::size_t i = 0; i < t_.size(); ++i)
    if (t_[i] >= hic.t1_s && t_[i] <= hic.t2_s) ++in, touch += contact_[i];
  return in > 0 ? static_cast<double>(touch) / static_cast<double>(in) : 0.0;
}

/// The neck coordinates at a hard limit (within 0.25 deg) at the output sample of the HIC15 peak (a limit reached
/// within one step is an impulse that the head acceleration shows as a spike). Reads the joint traces.
std::string Head::neck_at_limit(const Sim& sim, const RunResult& r, const injury::HeadAssessment& h) const {
  const auto& m = sim.body.model;
  const double t_pk = h.peak_g.t_s >= h.hic15.t1_s && h.peak_g.t_s <= h.hic15.t2_s ? h.peak_g.t_s
                                                                                    : 0.5 * (h.hic15.t1_s + h.hic15.t2_s);
  const auto& ts = r.traces.t_s;
  const auto it = std::lower_bound(ts.begin(), ts.end(), t_pk);
  if (it == ts.end()) return {};
  const auto si = static_cast<std::size_t>(it - ts.begin());
  std::string out;
  for (const auto& name : m.coordinate_names()) {
    const auto [j, k] = m.coordinate(name);
    const auto& jt = m.joints[static_cast<std::size_t>(j)];
    const auto& co = jt.coords[static_cast<std::size_t>(k)];
    const auto tr = r.traces.series.find(name);
    if (co.translation || jt.name.rfind("neck", 0) != 0 || tr == r.traces.series.end() || si >= tr->second.size()) continue;
    const double q = tr->second[si] * units::deg, tol = 0.25 * units::deg;
    if (q >= co.hi - tol || q <= co.lo + tol)
      out += fmt::format("{}{} ({:.1f} deg)", out.empty() ? "" : ", ", name, units::to_deg(q));
  }
  return out;
}

/// The joints with steps at an engine hard limit inside the HIC15 window, "name (n)" each, "" for none.
std::string joints_at_limit_in(const JointLimitFacts& f, const injury::HicResult& hic) {
  std::string out;
  for (const auto& [joint, times] : f.times_s) {
    const auto n = std::count_if(times.begin(), times.end(), [&](double t) { return t >= hic.t1_s && t <= hic.t2_s; });
    if (n > 0) out += fmt::format("{}{} ({})", out.empty() ? "" : ", ", joint, n);
  }
  return out;
}

void Head::finish(const Sim& sim, RunResult& r) {
  if (t_.size() < 16) return;
  HeadFacts hf;
  hf.assessment = assess(sim);
  if (hf.assessment.cfc_hz == 0.0)
    r.warnings.push_back(fmt::format("head acceleration sampled at {:g} Hz < 10 kHz: CFC 1000 needs 10 kHz, HIC is "
                                     "computed unfiltered",
                                     1.0 / sim.settings.dt));
  const auto& h = hf.assessment;
  if (sim.vehicle) {
    const double share = contact_share(h.hic15);
    hf.contact_share = share;
    const std::string at_limit = neck_at_limit(sim, r, h);
    const double window = h.hic15.t2_s - h.hic15.t1_s;
    const bool never = std::find(contact_.begin(), contact_.end(), 1) == contact_.end();
    if (h.hic15.value > 0.0 && never) {
      hf.warning = fmt::format(
          "the head did not touch the vehicle in this run (it ends at {:.1f} ms): HIC15 = {:.1f} over {:.2f}-{:.2f} ms "
          "is not a head-impact value",
          1e3 * t_.back(), h.hic15.value, 1e3 * h.hic15.t1_s, 1e3 * h.hic15.t2_s);
      hf.warning_kind = "no_head_contact";
      r.warnings.push_back(hf.warning);
    } else if (h.hic15.value > 0.0 && (share == 0.0 || window < 1.0e-3)) {
      hf.warning = fmt::format(
          "the HIC15 window ({:.2f}-{:.2f} ms, {:.2f} ms long, head on the vehicle in {:.0f} % of it) is an impulsive "
          "spike of the head acceleration ({:.0f} g), not a head-impact pulse{}",
          1e3 * h.hic15.t1_s, 1e3 * h.hic15.t2_s, 1e3 * window, 100.0 * share, h.peak_g.value,
          at_limit.empty() ? "" : "; at its peak the neck is at a hard joint limit: " + at_limit);
      hf.warning_kind = "spike";
      r.warnings.push_back(hf.warning);
    } else if (h.hic15.value > 0.0) {
      const std::string in_window = joints_at_limit_in(r.joint_limits, h.hic15);
      if (!in_window.empty()) {
        hf.warning = fmt::format(
            "inside the HIC15 window ({:.2f}-{:.2f} ms) a joint is at an engine hard limit (steps in the window: {}): "
            "the limit's constraint impulse is in the head acceleration",
            1e3 * h.hic15.t1_s, 1e3 * h.hic15.t2_s, in_window);
        hf.warning_kind = "joint_limit";
        r.warnings.push_back(hf.warning);
      }
    }
  }
  hf.t_s = t_;
  r.head = std::move(hf);
}

}  // namespace

std::unique_ptr<Recorder> head_recorder(const Sim& sim) { return std::make_unique<Head>(sim); }

}  // namespace ped::scenarios
