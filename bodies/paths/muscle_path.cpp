#include "bodies/paths/muscle_path.h"

#include <algorithm>

#include "engine/core/error.h"

namespace ped::bodies::paths {

namespace {

std::string suffix(char side) { return side == 'r' ? "_r" : "_l"; }

/// The active points and the index one past the last kept one (the first point on end_body, if given).
std::vector<const OsimPathPoint*> kept_points(const OsimMuscle& om, const PathSpec& spec, char side,
                                              std::size_t* cut_index) {
  auto pts = om.active_points();
  *cut_index = pts.size();
  if (!spec.end_body.empty()) {
    const std::string target = spec.end_body + suffix(side);
    std::size_t first = pts.size();
    for (std::size_t i = pts.size(); i-- > 0;)
      if (pts[i]->body == target) first = i;
    check(first < pts.size(), "muscle '{}': end_body '{}' has no path point of '{}'", spec.name, target, om.name);
    check(first >= 1, "muscle '{}': end_body '{}' leaves fewer than 2 path points", spec.name, target);
    *cut_index = first + 1;
  }
  return pts;
}

FramePoint frame_point(const OsimPathPoint& p, const Am50Map& map) {
  const BodyMap& bm = map.body(p.body);
  return {p.body, bm.frame, bm.point(p.location)};
}

std::vector<FrameCylinder> frame_cylinders(const OsimMuscle& om, const OsimModel& model, const Am50Map& map) {
  std::vector<FrameCylinder> out;
  for (const auto& w : om.wraps) {
    bool is_cylinder = false;
    for (const auto& c : model.wraps) is_cylinder |= c.name == w.wrap_object;
    if (!is_cylinder) continue;  // other wrap shapes are not modelled (none in the data used)
    const OsimWrapCylinder& c = model.wrap(w.wrap_object);
    if (!c.active) continue;
    const BodyMap& bm = map.body(c.body);
    FrameCylinder f;
    f.name = c.name;
    f.osim_body = c.body;
    f.frame = bm.frame;
    f.radius = c.radius * bm.scale;
    f.quadrant = c.quadrant;
    f.X_FC.position = bm.point(c.X_BW.position);
    f.X_FC.orientation = Quat(bm.R * c.X_BW.orientation.toRotationMatrix()).normalized();
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace

const Pose& frame_pose(const FramePoses& poses, const std::string& frame, const std::string& muscle) {
  auto it = poses.find(frame);
  check(it != poses.end(), "muscle '{}': no pose given for AM50 frame '{}'", muscle, frame);
  return it->second;
}

double polyline_length(const std::vector<Vec3>& v, std::size_t from, std::size_t to) {
  double L = 0.0;
  to = std::min(to, v.size());
  for (std::size_t i = from + 1; i < to; ++i) L += (v[i] - v[i - 1]).norm();
  return L;
}

MusclePath muscle_path(const PathSpec& spec, char side, const OsimModel& model, const Am50Map& map,
                       const Am50Reference& reference, double specific_tension) {
  check(side == 'r' || side == 'l', "muscle '{}': side must be 'r' or 'l', got '{}'", spec.name, side);
  require(specific_tension > 0.0, "muscle '" + spec.name + "'", "specific tension", "> 0 Pa", specific_tension, "Pa");
  const OsimMuscle& om = model.muscle(spec.osim + suffix(side));
  MusclePath out;
  out.name = spec.name + suffix(side);
  out.osim_muscle = om.name;
  out.side = side;
  std::size_t cut = 0;
  const auto pts = kept_points(om, spec, side, &cut);
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const FramePoint fp = frame_point(*pts[i], map);
    if (i < cut) out.points.push_back(fp);
  }
  out.wraps = frame_cylinders(om, model, map);

  // Scale: the whole active path, unwrapped, in the AM50 reference pose against the OpenSim default pose.
  const auto X = body_poses(model);
  std::vector<Vec3> os, am;
  for (const auto* p : pts) {
    os.push_back(X.at(p->body).transform(p->location));
    const FramePoint fp = frame_point(*p, map);
    am.push_back(frame_pose(reference.frames, fp.frame, spec.name).transform(fp.point));
  }
  if (cut < pts.size()) out.cut_length = polyline_length(am, cut - 1);
  HillParameters& h = out.hill;
  h.length_scale = polyline_length(am) / polyline_length(os);
  h.f_max = om.max_isometric_force;
  h.l_opt = h.length_scale * om.optimal_fiber_length;
  h.l_slack = h.length_scale * om.tendon_slack_length - out.cut_length;
  h.pennation = om.pennation_angle;
  h.pcsa = om.max_isometric_force / specific_tension;
  check(h.l_slack > 0.0,
        "muscle '{}': the path cut at '{}' ({:.4f} m) is longer than the scaled tendon slack length {:.4f} m",
        out.name, spec.end_body, out.cut_length, h.length_scale * om.tendon_slack_length);
  return out;
}

std::vector<Vec3> posed_points(const MusclePath& path, const FramePoses& poses) {
  std::vector<Vec3> out;
  out.reserve(path.points.size());
  for (const auto& p : path.points) out.push_back(frame_pose(poses, p.frame, path.name).transform(p.point));
  return out;
}

std::vector<WrapCylinderPosed> posed_wraps(const MusclePath& path, const FramePoses& poses) {
  std::vector<WrapCylinderPosed> out;
  for (const auto& c : path.wraps) {
    const Pose& X = frame_pose(poses, c.frame, path.name);
    WrapCylinderPosed p;
    p.name = c.name;
    p.radius = c.radius;
    p.quadrant = c.quadrant;
    p.X_WC.position = X.transform(c.X_FC.position);
    p.X_WC.orientation = (X.orientation * c.X_FC.orientation).normalized();
    out.push_back(p);
  }
  return out;
}

}  // namespace ped::bodies::paths
