// The body's kinematics: landmarks, joint coordinates, whole-body COM and kinematic snapshots (recorders.h).
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <map>

#include "bodies/measure.h"
#include "engine/core/units.h"
#include "scenarios/recorders.h"

namespace ped::scenarios {

using engine::Vec3;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// Landmarks whose x-z traces (vehicle frame; y-z without a vehicle) the report draws.
constexpr const char* kTracedLandmarks[] = {"HC", "C7", "T12", "AC_R", "AC_L", "KR", "KL", "AR", "AL"};

class Landmarks final : public Recorder {
 public:
  explicit Landmarks(const Sim& sim) : vehicle_(sim.vehicle.has_value()) {
    for (const auto& l : sim.body.model.landmarks) names_.push_back(l.name);
  }
  std::string name() const override { return "landmarks"; }
  std::string file() const override { return "trajectories.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (const auto& l : names_)
      for (const char* ax : {"x", "y", "z"}) c.push_back(fmt::format("{}_{}_m", l, ax));
    if (vehicle_)
      for (const auto& l : names_)
        for (const char* ax : {"x", "y", "z"}) c.push_back(fmt::format("{}_veh_{}_m", l, ax));
    return c;
  }
  void on_sample(const Sim& sim, SampleFrame& f, std::vector<double>& row) override {
    const auto& poses = f.poses();
    const engine::Pose X_VW = vehicle_ ? f.vehicle_frame().inverse() : engine::Pose{};
    std::map<std::string, Vec3> lm;
    for (const auto& l : names_) lm[l] = bodies::landmark_position(sim.body.model, poses, l);
    for (const auto& l : names_)
      for (int k = 0; k < 3; ++k) row.push_back(lm[l][k]);
    if (vehicle_)
      for (const auto& l : names_) {
        const Vec3 p = X_VW.transform(lm[l]);
        for (int k = 0; k < 3; ++k) row.push_back(p[k]);
      }
    for (const char* l : kTracedLandmarks) {
      if (!lm.count(l)) continue;
      const Vec3 p = vehicle_ ? X_VW.transform(lm[l]) : lm[l];
      traces_[std::string(l) + "_x"].push_back(vehicle_ ? p.x() : p.y());
      traces_[std::string(l) + "_z"].push_back(p.z());
    }
  }
  void finish(const Sim&, RunResult& r) override {
    for (auto& [k, v] : traces_) r.traces.series[k] = std::move(v);
  }

 private:
  bool vehicle_;
  std::vector<std::string> names_;
  std::map<std::string, std::vector<double>> traces_;
};

class Joints final : public Recorder {
 public:
  explicit Joints(const Sim& sim) : names_(sim.body.model.coordinate_names()), traces_(names_.size()) {
    const auto& m = sim.body.model;
    for (const auto& c : names_) {
      const auto jc = m.coordinate(c);
      index_.push_back(jc);
      translation_.push_back(m.joints[static_cast<std::size_t>(jc.first)].coords[static_cast<std::size_t>(jc.second)].translation);
    }
  }
  std::string name() const override { return "joints"; }
  std::string file() const override { return "joints.csv"; }
  std::vector<std::string> columns() const override {
    std::vector<std::string> c;
    for (std::size_t i = 0; i < names_.size(); ++i) c.push_back(names_[i] + (translation_[i] ? "_m" : "_deg"));
    for (char sd : {'r', 'l'}) {
      c.push_back(fmt::format("knee_{}_included_deg", sd));
      c.push_back(fmt::format("hip_{}_included_deg", sd));
    }
    return c;
  }
  void on_sample(const Sim& sim, SampleFrame& f, std::vector<double>& row) override {
    const auto& js = f.joints();
    for (std::size_t ci = 0; ci < names_.size(); ++ci) {
      const auto [j, k] = index_[ci];
      const double q = js.q[static_cast<std::size_t>(j)][static_cast<std::size_t>(k)];
      row.push_back(translation_[ci] ? q : units::to_deg(q));
      traces_[ci].push_back(row.back());
    }
    const auto& poses = f.poses();
    for (char sd : {'r', 'l'}) {
      row.push_back(units::to_deg(bodies::included_knee_angle(sim.body.model, poses, sd)));
      row.push_back(units::to_deg(bodies::included_hip_angle(sim.body.model, poses, sd)));
    }
  }
  /// The struck knee: largest |varus| [deg] (bending) and largest anterior-posterior or medial-lateral shear
  /// translation [m].
  void finish(const Sim& sim, RunResult& r) override {
    const std::string knee = fmt::format("knee_{}_", sim.side);
    const auto coord_max = [&](const std::string& suffix) -> double {
      for (std::size_t i = 0; i < names_.size(); ++i)
        if (names_[i] == knee + suffix) return max_abs(traces_[i]);
      return kNaN;
    };
    const auto finite = [](double v) { return std::isfinite(v) ? std::optional<double>(v) : std::nullopt; };
    r.bones.knee_bending_max_deg = finite(coord_max("varus"));
    const double sap = coord_max("shear_ap"), sml = coord_max("shear_ml");
    r.bones.knee_shear_max_m = finite(std::isfinite(sap) && std::isfinite(sml) ? std::max(sap, sml) : kNaN);
    for (std::size_t i = 0; i < names_.size(); ++i) r.traces.series[names_[i]] = std::move(traces_[i]);
  }

 private:
  std::vector<std::string> names_;
  std::vector<std::pair<int, int>> index_;  ///< (joint, coordinate), resolved once
  std::vector<bool> translation_;
  std::vector<std::vector<double>> traces_;  ///< per coordinate, as written [deg | m]
};

/// The struck side's patella (BoneFacts::patella_displacement_max_m, patellar_ligament_strain_max), every step.
class Patella final : public Recorder {
 public:
  explicit Patella(const Sim& sim) {
    const auto& m = sim.body.model;
    patella_ = m.segment_index(fmt::format("patella_{}", sim.side));
    for (const auto& j : m.joints)
      if (j.child == patella_) femur_ = j.parent;
    const std::string lig = fmt::format("patellar_ligament_{}", sim.side);
    for (std::size_t i = 0; i < m.links.size(); ++i)
      if (m.links[i].name == lig) link_ = static_cast<int>(i);
    if (patella_ >= 0 && femur_ >= 0) start_ = in_femur(sim, bodies::segment_poses(*sim.world, sim.body));
  }
  std::string name() const override { return "patella"; }
  void on_step(const Sim& sim) override {
    if (patella_ < 0 || femur_ < 0) return;
    const auto poses = bodies::segment_poses(*sim.world, sim.body);
    displacement_ = std::max(displacement_, (in_femur(sim, poses) - start_).norm());
    if (link_ < 0) return;
    const auto& l = sim.body.model.links[static_cast<std::size_t>(link_)];
    const double len = (poses[static_cast<std::size_t>(l.a)].apply(l.on_a) - poses[static_cast<std::size_t>(l.b)].apply(l.on_b)).norm();
    strain_ = std::max(strain_, (len - l.rest_length) / l.rest_length);
  }
  void finish(const Sim&, RunResult& r) override {
    if (patella_ < 0 || femur_ < 0) return;
    r.bones.patella_displacement_max_m = displacement_;
    if (link_ >= 0) r.bones.patellar_ligament_strain_max = strain_;
  }

 private:
  /// The patella's centre of mass in the femur's frame [m].
  Vec3 in_femur(const Sim& sim, const std::vector<bodies::Pose>& poses) const {
    const auto& seg = sim.body.model.segments[static_cast<std::size_t>(patella_)];
    const Vec3 p = poses[static_cast<std::size_t>(patella_)].apply(seg.com);
    return poses[static_cast<std::size_t>(femur_)].inverse().apply(p);
  }
  int patella_ = -1, femur_ = -1, link_ = -1;
  Vec3 start_ = Vec3::Zero();
  double displacement_ = 0.0, strain_ = -1.0;
};

class JointLimits final : public Recorder {
 public:
  static constexpr double kTolRad = 0.25 * units::deg, kTolM = 0.25e-3;
  explicit JointLimits(const Sim& sim) : steps_(sim.body.model.joints.size(), 0), times_(steps_.size()) {}
  std::string name() const override { return "joint_limits"; }
  void on_step(const Sim& sim) override {
    const auto& m = sim.body.model;
    const bodies::JointState js = bodies::joint_state(*sim.world, sim.body);
    for (std::size_t j = 0; j < m.joints.size(); ++j) {
      bool at = false;
      for (std::size_t k = 0; k < m.joints[j].coords.size(); ++k) {
        const auto& c = m.joints[j].coords[k];
        if (c.translation && sim.body.translations_locked) continue;
        const double q = js.q[j][k], tol = c.translation ? kTolM : kTolRad;
        at |= q >= c.hi - tol || q <= c.lo + tol;
      }
      if (!at) continue;
      ++steps_[j];
      times_[j].push_back(sim.world->time());
    }
  }
  void finish(const Sim& sim, RunResult& r) override {
    auto& f = r.joint_limits;
    f.tolerance_rad = kTolRad;
    f.tolerance_m = kTolM;
    for (std::size_t j = 0; j < steps_.size(); ++j) {
      const std::string& name = sim.body.model.joints[j].name;
      f.steps[name] = steps_[j];
      if (steps_[j] > 0) f.times_s[name] = std::move(times_[j]);
    }
  }

 private:
  std::vector<std::int64_t> steps_;
  std::vector<std::vector<double>> times_;
};

class CentreOfMass final : public Recorder {
 public:
  std::string name() const override { return "com"; }
  std::string file() const override { return "timeseries.csv"; }
  std::vector<std::string> columns() const override { return {"com_x_m", "com_y_m", "com_z_m"}; }
  void on_sample(const Sim& sim, SampleFrame&, std::vector<double>& row) override {
    const Vec3 com = whole_body_com(sim);
    for (int k = 0; k < 3; ++k) row.push_back(com[k]);
  }
};

class Snapshots final : public Recorder {
 public:
  Snapshots(const Sim& sim, std::vector<double> times)
      : times_(std::move(times)), half_period_(0.5 * static_cast<double>(sim.sample_every()) * sim.settings.dt) {}
  std::string name() const override { return "snapshots"; }
  void on_sample(const Sim& sim, SampleFrame& f, std::vector<double>&) override {
    for (double st : times_)
      if (std::abs(f.t() - st) < half_period_ && (shots_.empty() || shots_.back().t_s != f.t()))
        shots_.push_back(lines(sim, f));
  }
  void finish(const Sim&, RunResult& r) override { r.traces.snapshots = std::move(shots_); }

 private:
  /// One line per segment axis, in the x-z plane of the vehicle frame (y-z without a vehicle).
  static Snapshot lines(const Sim& sim, SampleFrame& f) {
    const bool car = sim.vehicle.has_value();
    const engine::Pose X_VW = f.vehicle_frame().inverse();
    const auto& poses = f.poses();
    Snapshot s{f.t(), {}, {}};
    for (std::size_t g = 0; g < sim.body.model.segments.size(); ++g) {
      const auto& seg = sim.body.model.segments[g];
      if ((seg.axis_to - seg.axis_from).norm() < 1e-6) continue;
      Vec3 a = poses[g].apply(seg.axis_from), b = poses[g].apply(seg.axis_to);
      if (car) {
        a = X_VW.transform(a);
        b = X_VW.transform(b);
      }
      for (const Vec3& p : {a, b}) {
        s.x_m.push_back(car ? p.x() : p.y());
        s.z_m.push_back(p.z());
      }
      s.x_m.push_back(kNaN);  // a NaN point breaks the line between segments
      s.z_m.push_back(kNaN);
    }
    return s;
  }
  std::vector<double> times_;
  double half_period_;  ///< half the output period [s]
  std::vector<Snapshot> shots_;
};

}  // namespace

engine::Vec3 whole_body_com(const Sim& sim) {
  const double m_rigid = sim.body.model.total_mass();
  Vec3 mx = m_rigid * bodies::body_com(*sim.world, sim.body);
  double mt = m_rigid;
  for (auto id : sim.soft.ids) {
    const auto x = sim.world->node_positions(id);
    const auto& nm = sim.world->soft_body_desc(id).node_mass;
    for (std::size_t i = 0; i < x.size(); ++i) {
      mx += nm[i] * x[i];
      mt += nm[i];
    }
  }
  return mx / mt;
}

std::unique_ptr<Recorder> landmark_recorder(const Sim& sim) { return std::make_unique<Landmarks>(sim); }
std::unique_ptr<Recorder> joint_recorder(const Sim& sim) { return std::make_unique<Joints>(sim); }
std::unique_ptr<Recorder> joint_limit_recorder(const Sim& sim) { return std::make_unique<JointLimits>(sim); }
std::unique_ptr<Recorder> com_recorder(const Sim&) { return std::make_unique<CentreOfMass>(); }
std::unique_ptr<Recorder> patella_recorder(const Sim& sim) { return std::make_unique<Patella>(sim); }
std::unique_ptr<Recorder> snapshot_recorder(const Sim& sim, std::vector<double> times_s) {
  return std::make_unique<Snapshots>(sim, std::move(times_s));
}

}  // namespace ped::scenarios
