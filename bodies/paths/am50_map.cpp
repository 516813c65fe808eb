#include "bodies/paths/am50_map.h"

#include <cmath>

#include "engine/core/config.h"
#include "engine/core/error.h"

namespace ped::bodies::paths {

double Am50Reference::length(std::string_view name) const {
  auto it = lengths.find(std::string(name));
  check(it != lengths.end(), "AM50 reference: no length '{}'", name);
  return it->second;
}

bool Am50Map::has(std::string_view osim_body) const {
  for (const auto& b : bodies)
    if (b.osim_body == osim_body) return true;
  return false;
}

const BodyMap& Am50Map::body(std::string_view osim_body) const {
  for (const auto& b : bodies)
    if (b.osim_body == osim_body) return b;
  throw InputError(fmt::format("osim_map: OpenSim body '{}' has no AM50 frame (add it to osim_map.yaml bodies)",
                               osim_body));
}

Mat3 opensim_to_am50_axes() {
  Mat3 R;
  // AM50 x = OpenSim X (anterior), y = -Z (left), z = Y (up).
  R << 1, 0, 0,  //
      0, 0, -1,  //
      0, 1, 0;
  return R;
}

MapSpec read_map_spec(const config::Value& root) {
  MapSpec spec;
  spec.model_file = root["model_file"].string();
  const config::Value bodies = root["bodies"];
  for (const std::string& name : bodies.keys()) {
    const config::Value b = bodies[name];
    BodyMapSpec s;
    s.osim_body = name;
    s.frame = b["frame"].string();
    const bool has_joint = b["origin_joint"].present();
    const bool has_mid = b["origin_midpoint"].present();
    const bool has_body = b["origin_body"].present();
    if (has_joint + has_mid + has_body != 1)
      b.error("needs exactly one of origin_joint, origin_midpoint, origin_body");
    if (has_joint) {
      s.origin = BodyMapSpec::Origin::joint;
      s.origin_joints = {b["origin_joint"].string()};
    } else if (has_mid) {
      s.origin = BodyMapSpec::Origin::joint_midpoint;
      const config::Value m = b["origin_midpoint"];
      if (!m.is_sequence() || m.size() != 2) {
        m.error("expected a list of 2 joint names");
      } else {
        s.origin_joints = {m.at(0).string(), m.at(1).string()};
      }
    } else if (has_body) {
      s.origin = BodyMapSpec::Origin::body_origin;
      if (!b["origin_body"].boolean(true)) b["origin_body"].error("must be true (or use origin_joint)");
    }
    if (b["scale_same_as"].present()) {
      s.scale_same_as = b["scale_same_as"].string();
    } else {
      const config::Value sj = b["scale_joints"];
      if (!sj.is_sequence() || sj.size() != 2) {
        sj.error("expected a list of 2 joint names (or give scale_same_as)");
      } else {
        s.scale_joints = {sj.at(0).string(), sj.at(1).string()};
      }
      s.am50_length = b["am50_length"].string();
    }
    spec.bodies.push_back(std::move(s));
  }
  return spec;
}

Am50Reference read_am50_standin(const config::Value& n) {
  const double hw = n["hip_half_width_m"].number(config::positive("m"));
  const double thigh = n["thigh_length_m"].number(config::positive("m"));
  const double shank = n["shank_length_m"].number(config::positive("m"));
  const double ankle = n["ankle_height_m"].number(config::positive("m"));
  const auto pat = n["patella_offset_m"].numbers(config::any("m"), 3);
  const double heel = n["heel_behind_ankle_m"].number(config::positive("m"));
  const double foot = n["foot_length_m"].number(config::positive("m"));
  Am50Reference ref;
  ref.lengths["hip_width"] = 2.0 * hw;
  ref.lengths["thigh_length"] = thigh;
  ref.lengths["shank_length"] = shank;
  ref.lengths["foot_length"] = foot;
  const double z_knee = ankle + shank;
  const double z_hip = z_knee + thigh;
  ref.frames["pelvis"] = Pose::from(Vec3(0, 0, z_hip));
  const Vec3 patella = pat.size() == 3 ? Vec3(pat[0], pat[1], pat[2]) : Vec3::Zero();
  for (int k = 0; k < 2; ++k) {
    const std::string s = k == 0 ? "_r" : "_l";
    const double y = k == 0 ? -hw : hw;
    const Vec3 hjc(0, y, z_hip), kjc(0, y, z_knee), ajc(0, y, ankle);
    const Vec3 ttip(-heel + foot, y, 0.0);
    ref.frames["femur" + s] = Pose::from(hjc);
    ref.frames["tibia" + s] = Pose::from(kjc);
    ref.frames["patella" + s] = Pose::from(kjc + patella);
    ref.frames["foot" + s] = Pose::from(ajc);
    ref.axes["femur" + s] = {hjc, kjc};
    ref.axes["tibia" + s] = {kjc, ajc};
    ref.axes["foot" + s] = {ajc, ttip};
  }
  ref.axes["pelvis"] = {Vec3(0, -hw, z_hip), Vec3(0, hw, z_hip)};
  return ref;
}

Am50Map build_am50_map(const OsimModel& model, const MapSpec& spec, const Am50Reference& ref) {
  const auto X = body_poses(model);
  const Mat3 R_AO = opensim_to_am50_axes();
  Am50Map map;
  // First pass: everything but scale_same_as.
  for (const auto& s : spec.bodies) {
    check(model.has_body(s.osim_body), "osim_map: body '{}' is not in {}", s.osim_body, model.source);
    check(ref.frames.count(s.frame) > 0, "osim_map: body '{}': the AM50 reference has no frame '{}'", s.osim_body,
          s.frame);
    const Pose& X_GB = X.at(s.osim_body);
    Vec3 o_G = X_GB.position;
    if (s.origin == BodyMapSpec::Origin::joint) {
      o_G = joint_centre(model, X, s.origin_joints.at(0));
    } else if (s.origin == BodyMapSpec::Origin::joint_midpoint) {
      o_G = 0.5 * (joint_centre(model, X, s.origin_joints.at(0)) + joint_centre(model, X, s.origin_joints.at(1)));
    }
    BodyMap b;
    b.osim_body = s.osim_body;
    b.frame = s.frame;
    b.R = R_AO * X_GB.orientation.toRotationMatrix();
    b.origin_body = X_GB.inverse().transform(o_G);
    if (s.scale_same_as.empty()) {
      const double L_os =
          (joint_centre(model, X, s.scale_joints.at(0)) - joint_centre(model, X, s.scale_joints.at(1))).norm();
      check(L_os > 0.0, "osim_map: body '{}': joints '{}' and '{}' coincide", s.osim_body, s.scale_joints[0],
            s.scale_joints[1]);
      const double L_am = ref.length(s.am50_length);
      b.scale = L_am / L_os;
    }
    map.bodies.push_back(b);
  }
  for (std::size_t i = 0; i < spec.bodies.size(); ++i) {
    const auto& s = spec.bodies[i];
    if (s.scale_same_as.empty()) continue;
    const auto& src = spec.bodies;
    bool found = false;
    for (std::size_t k = 0; k < src.size(); ++k)
      if (src[k].osim_body == s.scale_same_as && src[k].scale_same_as.empty()) {
        map.bodies[i].scale = map.bodies[k].scale;
        found = true;
      }
    check(found, "osim_map: body '{}': scale_same_as '{}' must name a body with its own scale_joints",
          s.osim_body, s.scale_same_as);
  }
  return map;
}

}  // namespace ped::bodies::paths
