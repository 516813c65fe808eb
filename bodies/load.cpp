#include "bodies/load.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bodies/anthropometry.h"
#include "engine/core/config.h"
#include "engine/core/error.h"
#include "engine/core/units.h"
#include "injury/bone.h"

namespace ped::bodies {

namespace {

using config::Value;
using ped::units::deg;
using ped::units::mm;

// ---- fixed vocabulary of the AM50 builder ------------------------------------------------------------

const std::vector<std::string> kRows = {"head",  "head_neck", "upper_trunk", "middle_trunk", "lower_trunk", "trunk_mids",
                                        "upper_arm", "forearm", "hand",      "thigh",        "shank",       "foot"};
const std::vector<std::string> kAnatomical = {"pelvis", "lower_torso",  "upper_torso", "neck",    "head",   "upper_arm",
                                              "forearm_hand", "thigh", "patella",     "shank", "foot"};
const std::vector<std::string> kGroups = {"trunk", "arm_r", "arm_l", "leg_r", "leg_l"};

std::set<std::string> point_names() {
  std::set<std::string> s = {"VERT", "CERV", "MIDG", "XYPH", "OMPH", "MIDH", "MIDS"};
  for (const char* p : {"SJC", "EJC", "WJC", "MET3", "HJC", "KJC", "AJC", "HEEL", "TTIP"}) {
    s.insert(std::string(p) + "_R");
    s.insert(std::string(p) + "_L");
  }
  return s;
}

// Segment and bone names the builder creates (bones resolve to pieces).
std::set<std::string> segment_and_bone_names() {
  std::set<std::string> s = {"pelvis", "lower_torso", "upper_torso", "neck", "head"};
  for (const char* side : {"_r", "_l"})
    for (const char* n : {"upper_arm", "forearm_hand", "femur", "patella", "tibia", "foot"}) s.insert(std::string(n) + side);
  return s;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string replace_all(std::string s, const std::string& from, const std::string& to) {
  for (std::size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size())) s.replace(p, from.size(), to);
  return s;
}

Vec3 read_vec3(const Value& v, const config::Range& r = config::any()) {
  const auto n = v.numbers(r, 3);
  if (n.size() != 3) {
    if (v.present()) v.error(fmt::format("expected 3 numbers, found {}", n.size()));
    return Vec3::Zero();
  }
  return {n[0], n[1], n[2]};
}

// ---- raw specs read from the files -------------------------------------------------------------------

struct PatellaSpec {
  double mass = 0.0;
  Vec3 inertia = Vec3::Zero();
  Vec3 position = Vec3::Zero();
  double radius = 0.0;
  Vec3 lig_patella = Vec3::Zero(), lig_tibia = Vec3::Zero();
  double lig_k = 0.0, lig_zeta = 0.0;
};

struct LandmarkSpec {
  std::string name, segment, kind;  // kind: com | point | between
  std::string p, q;
  double fraction = 0.0;
  Vec3 offset = Vec3::Zero();
};

struct JointSpec {
  std::string name;  // base name (hip)
  std::vector<std::string> sides;  // empty: midline
  Joint::Type type = Joint::Type::hinge;
  std::string parent, child, at;
  std::vector<Coordinate> coords;
  double kp = 0.0, kd = 0.0;
};

struct CutSpec {
  enum class Kind { fraction, height, closing } kind = Kind::fraction;
  double value = 0.0;
  std::string section;
};

struct BoneSpec {
  std::string name;  // femur
  std::string segment;  // thigh
  injury::BoneSection section;
  injury::BoneMaterial material;
  std::vector<CutSpec> cuts;
  double zeta = 0.0;
  double min_density_ratio = 0.0;
};

struct Specs {
  std::string name;
  Anthropometry a;
  PatellaSpec patella;
  std::map<std::string, double> muscle_share;
  std::map<std::string, std::string> shapes;
  std::vector<std::pair<std::string, std::string>> self_collision;
  std::vector<LandmarkSpec> landmarks;
  std::vector<JointSpec> joints;
  std::vector<BoneSpec> bones;
};

// ---- body.yaml ---------------------------------------------------------------------------------------

void read_body(config::Document& doc, Specs& s) {
  Value r = doc.root();
  s.name = r["name"].string("AM50");
  Value subj = r["subject"];
  s.a.stature = subj["stature_m"].number(config::between(0.5, 2.5, "m"), 1.75);
  s.a.mass = subj["mass_kg"].number(config::between(10.0, 250.0, "kg"), 77.0);
  Value dl = r["de_leva_1996"];
  s.a.reference_stature = dl["reference_stature_m"].number(config::positive("m"), 1.741);
  Value rows = dl["rows"];
  for (const auto& n : kRows) {
    Value v = rows[n];
    DeLevaRow row;
    v["landmarks"].string();
    row.length = v["length_mm"].number(config::positive("mm"), 100.0) * mm;
    row.mass_fraction = v["mass_fraction"].number(config::between(0.0, 1.0), 0.01);
    row.com_fraction = v["com_fraction"].number(config::between(0.0, 1.0), 0.5);
    row.r_sag = v["r_sag"].number(config::between(0.0, 1.0), 0.3);
    row.r_trans = v["r_trans"].number(config::between(0.0, 1.0), 0.3);
    row.r_long = v["r_long"].number(config::between(0.0, 1.0), 0.1);
    s.a.rows[n] = row;
  }
  if (doc.ok()) {
    auto f = [&](const char* n) { return s.a.rows[n].mass_fraction; };
    const double sum = f("head") + f("upper_trunk") + f("middle_trunk") + f("lower_trunk") +
                       2.0 * (f("upper_arm") + f("forearm") + f("hand") + f("thigh") + f("shank") + f("foot"));
    if (std::abs(sum - 1.0) > 1e-3)
      rows.error(fmt::format("mass fractions (head, three trunk rows, both limbs) must sum to 1 within 0.001, got {:.4f}", sum));
  }
  Value d = r["derivation"];
  s.a.ankle_height_fraction = d["ankle_height_stature_fraction"].number(config::between(0.0, 0.2), 0.039);
  s.a.neck_mass_fraction = d["neck_mass_fraction"].number(config::between(0.0, 0.05), 0.0126);
  s.a.neck_radius = d["neck_radius_m"].number(config::positive("m"), 0.05);
  s.a.hip_half_width = d["hip_half_width_m"].number(config::positive("m"), 0.08);
  s.a.shoulder_half_width = d["shoulder_half_width_m"].number(config::positive("m"), 0.17);
  s.a.heel_behind_ankle = d["heel_behind_ankle_m"].number(config::non_negative("m"), 0.07);
  if (doc.ok() && s.a.neck_mass_fraction >= s.a.rows["head"].mass_fraction)
    d["neck_mass_fraction"].error("must be smaller than the de Leva head mass fraction");
  Value p = d["patella"];
  s.patella.mass = p["mass_kg"].number(config::positive("kg"), 0.08);
  s.patella.inertia = read_vec3(p["inertia_kgm2"], config::positive("kg·m²"));
  s.patella.position = read_vec3(p["position_m"]);
  s.patella.radius = p["radius_m"].number(config::positive("m"), 0.02);
  Value l = d["patellar_ligament"];
  s.patella.lig_patella = read_vec3(l["patella_point_m"]);
  s.patella.lig_tibia = read_vec3(l["tibia_point_m"]);
  s.patella.lig_k = l["stiffness_N_per_m"].number(config::positive("N/m"), 1e5);
  s.patella.lig_zeta = l["damping_ratio"].number(config::non_negative(""), 1.0);

  Value ms = r["muscle_mass_share"];
  for (const auto& k : ms.keys()) {
    Value v = ms[k];
    const double share = v.number(config::between(0.0, 0.95), 0.0);
    if (!contains(kAnatomical, k)) v.error(fmt::format("unknown segment '{}'", k));
    s.muscle_share[k] = share;
  }
  Value sh = r["shapes"];
  for (const auto& k : sh.keys()) {
    Value v = sh[k];
    std::string t = k == "foot" ? v.choice({"foot", "box"}) : v.choice({"sphere", "ellipsoid", "box", "capsule"});
    if (!contains(kAnatomical, k) || k == "patella") v.error(fmt::format("unknown segment '{}' (patella: derivation.patella)", k));
    s.shapes[k] = t;
  }
  for (const auto& k : kAnatomical)
    if (k != "patella" && !s.shapes.count(k)) sh.error(fmt::format("missing shape of segment '{}'", k));
  Value sc = r["self_collision"];
  for (std::size_t i = 0; i < sc.size(); ++i) {
    Value pair = sc.at(i);
    if (!pair.is_sequence() || pair.size() != 2) {
      pair.error("expected a pair of group names [a, b]");
      pair.accept_all();
      continue;
    }
    const std::string g1 = pair.at(0).choice(kGroups), g2 = pair.at(1).choice(kGroups);
    s.self_collision.emplace_back(g1, g2);
  }
  Value lm = r["landmarks"];
  const auto points = point_names();
  const auto segs = segment_and_bone_names();
  for (const auto& k : lm.keys()) {
    Value v = lm[k];
    LandmarkSpec L;
    L.name = k;
    L.segment = v["segment"].string();
    if (!segs.count(L.segment)) v["segment"].error(fmt::format("unknown segment or bone '{}'", L.segment));
    if (v["at"].present()) {
      L.kind = v["at"].choice({"com"});
    } else if (v["point"].present()) {
      L.kind = "point";
      L.p = v["point"].string();
      if (!points.count(L.p)) v["point"].error(fmt::format("unknown anatomical point '{}'", L.p));
    } else if (v["between"].present()) {
      L.kind = "between";
      Value b = v["between"];
      if (b.size() != 2) {
        b.error("expected two anatomical points [P, Q]");
        b.accept_all();
      } else {
        L.p = b.at(0).string();
        L.q = b.at(1).string();
        if (!points.count(L.p) || !points.count(L.q)) b.error("unknown anatomical point");
      }
      L.fraction = v["fraction"].number(config::between(0.0, 1.0), 0.5);
    } else {
      v.error("needs one of 'at: com', 'point' or 'between'");
    }
    if (v["offset_m"].present()) L.offset = read_vec3(v["offset_m"]);
    s.landmarks.push_back(L);
  }
}

// ---- joints.yaml -------------------------------------------------------------------------------------

/// progressive_stops: {onset_<u>: [lo, hi], rom_<u>: [lo, hi], m_rom_Nm: [lo, hi], exponent, damping_Nms_per_rad}
/// (<u> deg or mm, N and N·s/m for translations); the onsets inside the ranges of motion, lo < hi.
void read_progressive_stops(const Value& p, bool translation, PassiveLaw& law) {
  const double ang = translation ? mm : deg;
  const std::string u = translation ? "mm" : "deg";
  law.has_progressive_stops = true;
  auto& x = law.progressive_stops;
  const auto pair = [&](const std::string& key, double scale, double& lo, double& hi) {
    Value a = p[key];
    if (a.size() != 2) a.error(fmt::format("expected [lo, hi], found {} values", a.size()));
    lo = a.at(0).number() * scale;
    hi = a.at(1).number() * scale;
  };
  pair("onset_" + u, ang, x.lo_onset, x.hi_onset);
  pair("rom_" + u, ang, x.lo_rom, x.hi_rom);
  pair(translation ? "m_rom_N" : "m_rom_Nm", 1.0, x.m_lo, x.m_hi);
  if (!(x.hi_onset > x.lo_onset))
    p["onset_" + u].error(fmt::format("progressive stop: onset hi must be > lo, found [{:g}, {:g}] {}", x.lo_onset / ang,
                                      x.hi_onset / ang, u));
  if (!(x.lo_rom < x.lo_onset && x.hi_rom > x.hi_onset))
    p["rom_" + u].error(fmt::format("progressive stop: the range of motion [{:g}, {:g}] {} must lie beyond the onsets "
                                    "[{:g}, {:g}] {} on both sides",
                                    x.lo_rom / ang, x.hi_rom / ang, u, x.lo_onset / ang, x.hi_onset / ang, u));
  if (!(x.m_lo >= 0.0 && x.m_hi >= 0.0))
    p[translation ? "m_rom_N" : "m_rom_Nm"].error(
        fmt::format("progressive stop: loads at the range of motion must be >= 0, found [{:g}, {:g}]", x.m_lo, x.m_hi));
  x.exponent = p["exponent"].number(config::between(1.0 + 1e-9, 9.0));
  x.damping = p[translation ? "damping_Ns_per_m" : "damping_Nms_per_rad"].number_or(
      0.0, config::non_negative(translation ? "N·s/m" : "N·m·s/rad"));
}

void read_law(const Value& v, bool translation, PassiveLaw& law) {
  if (!v.present()) return;
  const double ang = translation ? mm : deg;  // unit of q-like keys
  const std::string q_unit = translation ? "mm" : "deg";
  if (v["double_exponential"].present()) {
    Value e = v["double_exponential"];
    if (translation) e.error("double_exponential is defined for rotations only");
    law.has_double_exponential = true;
    auto& x = law.double_exponential;
    x.k1 = e["k1_Nm"].number();
    x.k2 = e["k2_per_rad"].number();
    x.k3 = e["k3_Nm"].number();
    x.k4 = e["k4_per_rad"].number();
    x.theta1 = e["theta1_rad"].number();
    x.theta2 = e["theta2_rad"].number();
    x.sign = e["sign"].number_or(1.0);
    if (x.sign != 1.0 && x.sign != -1.0) e["sign"].error(fmt::format("expected 1 or -1, found {:g}", x.sign));
  }
  if (v["power"].present()) {
    Value p = v["power"];
    law.has_power = true;
    auto& x = law.power;
    const std::string k_key = translation ? "k_lin_N_per_m" : "k_lin_Nm_per_rad";
    const std::string m_key = translation ? "m_ref_N" : "m_ref_Nm";
    x.k_lin = p[k_key].number_or(0.0, config::non_negative(translation ? "N/m" : "N·m/rad"));
    x.m_ref = p[m_key].number_or(0.0, config::non_negative(translation ? "N" : "N·m"));
    x.q0 = p["q0_" + q_unit].number_or(0.0) * ang;
    if (x.m_ref > 0.0) {
      x.q_ref = p["q_ref_" + q_unit].number(config::positive(q_unit), 1.0) * ang;
      x.exponent = p["exponent"].number(config::between(1.0, 9.0), 1.0);
    }
  }
  if (v["stops"].present()) {
    Value p = v["stops"];
    law.has_stops = true;
    auto& x = law.stops;
    const std::string ku = translation ? "N_per_mm" : "Nm_per_deg";
    x.lo = p["lo_" + q_unit].number() * ang;
    x.hi = p["hi_" + q_unit].number() * ang;
    x.k_lo = p["k_lo_" + ku].number(config::non_negative()) / ang;
    x.k_hi = p["k_hi_" + ku].number(config::non_negative()) / ang;
    x.transition = p["transition_" + q_unit].number_or(0.0, config::non_negative(q_unit)) * ang;
    if (!(x.hi > x.lo)) p.error(fmt::format("hi_{} must be > lo_{}", q_unit, q_unit));
  }
  if (v["progressive_stops"].present()) read_progressive_stops(v["progressive_stops"], translation, law);
  const std::string d_key = translation ? "damping_Ns_per_m" : "damping_Nms_per_rad";
  law.damping = v[d_key].number_or(0.0, config::non_negative(translation ? "N·s/m" : "N·m·s/rad"));
}

void read_joints(config::Document& doc, Specs& s) {
  Value r = doc.root();
  Value js = r["joints"];
  const auto points = point_names();
  const auto segs = segment_and_bone_names();
  for (const auto& name : js.keys()) {
    Value j = js[name];
    JointSpec J;
    J.name = name;
    if (j["sides"].present()) {
      Value sd = j["sides"];
      for (std::size_t i = 0; i < sd.size(); ++i) J.sides.push_back(sd.at(i).choice({"r", "l"}));
      if (J.sides != std::vector<std::string>{"r", "l"}) sd.error("expected [r, l] (written for the right side)");
    }
    const std::string t = j["type"].choice({"hinge", "universal", "ball", "free6"});
    J.type = t == "hinge" ? Joint::Type::hinge : t == "universal" ? Joint::Type::universal
           : t == "ball"  ? Joint::Type::ball  : Joint::Type::free6;
    J.parent = j["parent"].string();
    J.child = j["child"].string();
    J.at = j["at"].string();
    for (auto [key, val] : {std::pair{"parent", J.parent}, std::pair{"child", J.child}}) {
      const std::string r_name = replace_all(val, "{s}", "r");
      if (!segs.count(r_name)) j[key].error(fmt::format("unknown segment or bone '{}'", val));
    }
    if (!points.count(replace_all(J.at, "{S}", "R"))) j["at"].error(fmt::format("unknown anatomical point '{}'", J.at));
    Value cs = j["coordinates"];
    int n_rot = 0, n_trans = 0;
    for (std::size_t i = 0; i < cs.size(); ++i) {
      Value c = cs.at(i);
      Coordinate C;
      C.name = c["name"].string();
      const bool has_r = c["rotation_axis"].present(), has_t = c["translation_axis"].present();
      if (has_r == has_t) {
        c.error("needs exactly one of rotation_axis and translation_axis");
        c.accept_all();
        continue;
      }
      C.translation = has_t;
      const Vec3 axis = read_vec3(has_t ? c["translation_axis"] : c["rotation_axis"]);
      if (std::abs(axis.norm() - 1.0) > 1e-9) (has_t ? c["translation_axis"] : c["rotation_axis"]).error("must be a unit vector");
      C.axis = axis.norm() > 0 ? Vec3(axis.normalized()) : Vec3::UnitX();
      if (!has_t && n_trans > 0) c.error("rotations must be listed before translations");
      (has_t ? n_trans : n_rot)++;
      const std::string rk = has_t ? "range_mm" : "range_deg";
      const auto range = c[rk].numbers(config::any(), 2);
      if (range.size() == 2) {
        C.lo = range[0] * (has_t ? mm : deg);
        C.hi = range[1] * (has_t ? mm : deg);
        if (!(C.hi > C.lo)) c[rk].error("upper limit must be > lower limit");
      } else if (c[rk].present()) {
        c[rk].error("expected [lo, hi]");
      }
      read_law(c["law"], has_t, C.law);
      const ProgressiveStops& ps = C.law.progressive_stops;
      if (C.law.has_progressive_stops && range.size() == 2 && !(ps.lo_rom > C.lo && ps.hi_rom < C.hi)) {
        const double u = has_t ? mm : deg;
        c["law"]["progressive_stops"][has_t ? "rom_mm" : "rom_deg"].error(fmt::format(
            "joint '{}' coordinate '{}': the progressive stops' range of motion [{:g}, {:g}] {} must lie inside the hard range "
            "{} [{:g}, {:g}] (the engine's rigid backstop beyond the compliant stops)",
            J.name, C.name, ps.lo_rom / u, ps.hi_rom / u, has_t ? "mm" : "deg", rk, C.lo / u, C.hi / u));
      }
      J.coords.push_back(C);
    }
    const int want_rot = J.type == Joint::Type::hinge ? 1 : J.type == Joint::Type::universal ? 2 : 3;
    const int want_trans = J.type == Joint::Type::free6 ? 3 : 0;
    if (n_rot != want_rot || n_trans != want_trans)
      cs.error(fmt::format("a {} joint needs {} rotation and {} translation coordinates, found {} and {}", t, want_rot,
                           want_trans, n_rot, n_trans));
    // Axes of a joint must be mutually orthogonal.
    for (std::size_t a = 0; a < J.coords.size(); ++a)
      for (std::size_t b = a + 1; b < J.coords.size(); ++b)
        if (J.coords[a].translation == J.coords[b].translation && std::abs(J.coords[a].axis.dot(J.coords[b].axis)) > 1e-9)
          cs.error(fmt::format("axes of '{}' and '{}' are not orthogonal", J.coords[a].name, J.coords[b].name));
    s.joints.push_back(J);
  }
  Value ph = r["posture_hold"];
  for (const auto& k : ph.keys()) {
    Value v = ph[k];
    const double kp = v["kp_Nm_per_rad"].number(config::non_negative("N·m/rad"));
    const double kd = v["kd_Nms_per_rad"].number(config::non_negative("N·m·s/rad"));
    bool found = false;
    for (auto& J : s.joints)
      if (J.name == k) {
        J.kp = kp;
        J.kd = kd;
        found = true;
      }
    if (!found) v.error(fmt::format("unknown joint '{}'", k));
  }
}

// ---- bones.yaml --------------------------------------------------------------------------------------

void read_bones(config::Document& doc, const std::string& data_dir, Specs& s) {
  Value r = doc.root();
  Value bf = r["bone_data_file"];
  const std::string rel = bf.string("injury/bone.yaml");
  injury::BoneData data;
  bool have_data = false;
  try {
    data = injury::load_bone_data(data_dir + "/" + rel);
    have_data = true;
  } catch (const InputError& e) {
    bf.error(fmt::format("cannot read the bone data file: {}", e.what()));
  }
  Value bs = r["bones"];
  for (const auto& name : bs.keys()) {
    Value b = bs[name];
    BoneSpec B;
    B.name = name;
    if (name != "femur" && name != "tibia") b.error("unknown bone (expected femur or tibia)");
    B.segment = b["segment"].choice({"thigh", "shank"});
    const std::string sec = b["section"].string();
    if (have_data) {
      try {
        B.section = data.section(sec);
        B.material = data.material(B.section.material);
      } catch (const InputError& e) {
        b["section"].error(e.what());
      }
    }
    Value cuts = b["cuts"];
    for (std::size_t i = 0; i < cuts.size(); ++i) {
      Value c = cuts.at(i);
      CutSpec C;
      if (c["fraction"].present()) {
        C.kind = CutSpec::Kind::fraction;
        C.value = c["fraction"].number(config::Range{0.0, 1.0, true, true, ""});
      } else if (c["height_m"].present()) {
        C.kind = CutSpec::Kind::height;
        C.value = c["height_m"].number(config::positive("m"));
      } else if (c["closing"].present()) {
        C.kind = CutSpec::Kind::closing;
        if (!c["closing"].boolean()) c["closing"].error("only 'closing: true' is meaningful");
        if (i + 1 != cuts.size()) c.error("the closing cut must be the last one");
      } else {
        c.error("needs one of fraction, height_m or closing: true");
      }
      C.section = c["section"].string_or("");
      B.cuts.push_back(C);
    }
    if (B.cuts.size() < 2) cuts.error(fmt::format("a flexible bone needs at least 2 cuts (3 pieces), found {}", B.cuts.size()));
    B.zeta = b["damping_ratio"].number(config::between(0.0, 2.0), 0.05);
    B.min_density_ratio = b["min_density_ratio"].number(config::between(0.0, 1.0), 0.5);
    s.bones.push_back(B);
  }
  for (const char* need : {"femur", "tibia"}) {
    bool found = false;
    for (const auto& B : s.bones) found |= B.name == need;
    if (!found) bs.error(fmt::format("missing bone '{}'", need));
  }
}

// ---- derivation --------------------------------------------------------------------------------------

Mat3 diag(double a, double b, double c) { return Vec3(a, b, c).asDiagonal(); }

Mat3 delva_inertia(const DeLevaRow& row, double m, double L, bool foot = false) {
  const double sx = row.r_sag * L, sy = row.r_trans * L, sz = row.r_long * L;
  // Foot: long axis x; the larger radius (r_sag) about the vertical z, r_trans about y.
  if (foot) return diag(m * sz * sz, m * sy * sy, m * sx * sx);
  return diag(m * sx * sx, m * sy * sy, m * sz * sz);
}

Shape make_shape(const std::string& type, const Segment& seg, const Vec3& edges) {
  Shape sh;
  const Vec3 half = edges / 2.0;
  if (type == "box") {
    sh.type = Shape::Type::box;
    sh.pose.p = seg.com;
    sh.size = half;
  } else if (type == "ellipsoid") {
    sh.type = Shape::Type::ellipsoid;
    sh.pose.p = seg.com;
    sh.size = half;
  } else if (type == "sphere") {
    sh.type = Shape::Type::sphere;
    sh.pose.p = seg.com;
    sh.size = Vec3(std::cbrt(half.x() * half.y() * half.z()), 0, 0);
  } else {  // capsule along the segment axis, spanning it
    sh.type = Shape::Type::capsule;
    const Vec3 d = seg.axis_to - seg.axis_from;
    sh.pose.p = 0.5 * (seg.axis_to + seg.axis_from);
    sh.pose.q = Quat::FromTwoVectors(Vec3::UnitZ(), d.norm() > 0 ? Vec3(d.normalized()) : Vec3::UnitZ());
    // Radius: mean of the two half-edges across the axis.
    const Vec3 dir = d.norm() > 0 ? Vec3(d.normalized().cwiseAbs()) : Vec3::UnitZ();
    int ax = 0;
    dir.maxCoeff(&ax);
    const double r = 0.5 * (half[(ax + 1) % 3] + half[(ax + 2) % 3]);
    sh.size = Vec3(r, 0.5 * d.norm(), 0);
  }
  return sh;
}

BodyModel derive(const Specs& s) {
  BodyModel m;
  m.name = s.name;
  const Anthropometry& a = s.a;
  m.stature = a.stature;
  m.subject_mass = a.mass;
  const double sL = length_scale(a);
  const double hA = ankle_height(a);
  const auto P = anatomical_points(a);
  auto pt = [&](const std::string& n) { return P.at(n); };
  auto row = [&](const std::string& n) { return a.rows.at(n); };
  auto share = [&](const std::string& anat) { return s.muscle_share.count(anat) ? s.muscle_share.at(anat) : 0.0; };

  // A rigid segment from one de Leva row: origin, axis from->to (de Leva landmarks), COM fraction along it.
  auto add_rigid = [&](const std::string& name, const std::string& anat, const std::string& group, char side,
                       const Vec3& origin, const Vec3& from, const Vec3& to, double mass, double com_fraction,
                       const Mat3& inertia) {
    Segment g;
    g.name = name;
    g.anatomical = anat;
    g.group = group;
    g.side = side;
    g.mass = mass;
    g.reference.p = origin;
    g.axis_from = from - origin;
    g.axis_to = to - origin;
    g.length = (to - from).norm();
    g.com = g.axis_from + com_fraction * (g.axis_to - g.axis_from);
    g.inertia = inertia;
    g.muscle_mass_share = share(anat);
    m.segments.push_back(g);
    return static_cast<int>(m.segments.size()) - 1;
  };
  auto add_shape = [&](int i, const Vec3& edges) {
    Segment& g = m.segments[static_cast<std::size_t>(i)];
    g.shapes.push_back(make_shape(s.shapes.at(g.anatomical), g, edges));
  };
  auto edges_of = [&](const Segment& g) {
    return equivalent_box(g.name, g.mass, Vec3(g.inertia(0, 0), g.inertia(1, 1), g.inertia(2, 2)));
  };

  // Trunk, neck, head.
  {
    const auto& lt = row("lower_trunk");
    const double mass = lt.mass_fraction * a.mass;
    const int i = add_rigid("pelvis", "pelvis", "trunk", 0, pt("MIDH"), pt("OMPH"), pt("MIDH"), mass, lt.com_fraction,
                            delva_inertia(lt, mass, sL * lt.length));
    add_shape(i, edges_of(m.segments[static_cast<std::size_t>(i)]));
    m.root = i;
  }
  {
    const auto& mt = row("middle_trunk");
    const double mass = mt.mass_fraction * a.mass;
    const int i = add_rigid("lower_torso", "lower_torso", "trunk", 0, pt("OMPH"), pt("XYPH"), pt("OMPH"), mass,
                            mt.com_fraction, delva_inertia(mt, mass, sL * mt.length));
    add_shape(i, edges_of(m.segments[static_cast<std::size_t>(i)]));
  }
  {
    const auto& ut = row("upper_trunk");
    const double mass = ut.mass_fraction * a.mass;
    const int i = add_rigid("upper_torso", "upper_torso", "trunk", 0, pt("XYPH"), pt("CERV"), pt("XYPH"), mass,
                            ut.com_fraction, delva_inertia(ut, mass, sL * ut.length));
    add_shape(i, edges_of(m.segments[static_cast<std::size_t>(i)]));
  }
  {
    // Neck: split from the de Leva head(+neck) mass; uniform solid cylinder of the neck radius.
    const double mass = a.neck_mass_fraction * a.mass;
    const double L = (pt("MIDG") - pt("CERV")).norm();
    const double r = a.neck_radius;
    const double It = mass * (3 * r * r + L * L) / 12.0;
    const int i = add_rigid("neck", "neck", "trunk", 0, pt("CERV"), pt("CERV"), pt("MIDG"), mass, 0.5,
                            diag(It, It, mass * r * r / 2.0));
    Segment& g = m.segments[static_cast<std::size_t>(i)];
    Shape sh;
    sh.type = Shape::Type::capsule;
    sh.pose.p = 0.5 * (g.axis_from + g.axis_to);
    sh.size = Vec3(r, 0.5 * L, 0);
    if (s.shapes.at("neck") != "capsule") {
      g.shapes.push_back(make_shape(s.shapes.at("neck"), g, Vec3(2 * r, 2 * r, std::max(L, 2 * r))));
    } else {
      g.shapes.push_back(sh);
    }
  }
  {
    // Head: de Leva head row (VERT-MIDG) with the neck mass taken out; de Leva COM (HC) and radii kept.
    const auto& h = row("head");
    const double mass = (h.mass_fraction - a.neck_mass_fraction) * a.mass;
    const int i = add_rigid("head", "head", "trunk", 0, pt("MIDG"), pt("VERT"), pt("MIDG"), mass, h.com_fraction,
                            delva_inertia(h, mass, sL * h.length));
    add_shape(i, edges_of(m.segments[static_cast<std::size_t>(i)]));
  }

  // Arms.
  for (int k = 0; k < 2; ++k) {
    const std::string sx = k == 0 ? "_r" : "_l", SX = k == 0 ? "_R" : "_L";
    const char side = k == 0 ? 'r' : 'l';
    const std::string group = std::string("arm") + sx;
    {
      const auto& ua = row("upper_arm");
      const double mass = ua.mass_fraction * a.mass;
      const int i = add_rigid("upper_arm" + sx, "upper_arm", group, side, pt("SJC" + SX), pt("SJC" + SX), pt("EJC" + SX),
                              mass, ua.com_fraction, delva_inertia(ua, mass, sL * ua.length));
      add_shape(i, edges_of(m.segments[static_cast<std::size_t>(i)]));
    }
    {
      // Forearm + hand as one rigid body (parallel-axis combination of the two de Leva rows).
      const auto& fa = row("forearm");
      const auto& hd = row("hand");
      const double m1 = fa.mass_fraction * a.mass, m2 = hd.mass_fraction * a.mass;
      const Vec3 E = pt("EJC" + SX), W = pt("WJC" + SX), M3 = pt("MET3" + SX);
      const Vec3 c1 = E + fa.com_fraction * (W - E), c2 = W + hd.com_fraction * (M3 - W);
      const Vec3 c = (m1 * c1 + m2 * c2) / (m1 + m2);
      const Mat3 I1 = delva_inertia(fa, m1, sL * fa.length), I2 = delva_inertia(hd, m2, sL * hd.length);
      auto shift = [](double mm_, const Vec3& d) { return Mat3(mm_ * (d.squaredNorm() * Mat3::Identity() - d * d.transpose())); };
      const Mat3 I = I1 + shift(m1, c1 - c) + I2 + shift(m2, c2 - c);
      const double frac = (c - E).norm() / (M3 - E).norm();
      const int i = add_rigid("forearm_hand" + sx, "forearm_hand", group, side, E, E, M3, m1 + m2, frac, I);
      // Shape radius from the forearm's own equivalent box (the hand would widen it).
      add_shape(i, equivalent_box("forearm" + sx, m1, Vec3(I1(0, 0), I1(1, 1), I1(2, 2))));
    }
  }

  // Legs: flexible femur and tibia, patella, foot.
  std::map<std::string, std::vector<int>> bone_pieces;  // "femur_r" -> segment indices
  std::map<std::string, std::vector<double>> bone_nodes_of;
  for (int k = 0; k < 2; ++k) {
    const std::string sx = k == 0 ? "_r" : "_l", SX = k == 0 ? "_R" : "_L";
    const char side = k == 0 ? 'r' : 'l';
    const std::string group = std::string("leg") + sx;
    for (const BoneSpec& B : s.bones) {
      const bool femur = B.name == "femur";
      const auto& rw = row(B.segment);
      const Vec3 Pp = pt(femur ? "HJC" + SX : "KJC" + SX), Pd = pt(femur ? "KJC" + SX : "AJC" + SX);
      const double L = (Pd - Pp).norm();
      const Vec3 u = (Pd - Pp) / L;
      double mass = rw.mass_fraction * a.mass;
      if (femur) mass -= s.patella.mass;  // the patella's mass comes out of the thigh
      // Cuts as fractions.
      std::vector<double> cuts;
      for (const CutSpec& C : B.cuts) {
        if (C.kind == CutSpec::Kind::fraction) cuts.push_back(C.value);
        if (C.kind == CutSpec::Kind::height) cuts.push_back((Pp.z() - C.value) / (Pp.z() - Pd.z()));
        if (C.kind == CutSpec::Kind::closing) cuts.push_back(0.5 * (bone_nodes(cuts).back() + 1.0));
      }
      const std::string bname = B.name + sx;
      std::vector<double> edges{0.0};
      for (double c : cuts) {
        check(c > edges.back() && c < 1.0, "bone '{}': cuts must lie strictly inside the bone and increase, got {:g}", bname, c);
        edges.push_back(c);
      }
      edges.push_back(1.0);
      const auto nodes = bone_nodes(cuts);
      check(std::abs(nodes.back() - 1.0) < 1e-6,
              "bone '{}': the cut set does not close: the last piece node is at {:g} of the length, expected 1 "
              "(make every cut the midpoint of two nodes, or end the list with 'closing: true')",
              bname, nodes.back());
      for (std::size_t j = 0; j < nodes.size(); ++j)
        check(nodes[j] >= edges[j] - 1e-12 && nodes[j] <= edges[j + 1] + 1e-12,
                "bone '{}': piece {} node at {:g} lies outside the piece [{:g}, {:g}]", bname, j + 1, nodes[j], edges[j],
                edges[j + 1]);
      // Shape radius from the whole segment's equivalent box.
      const Mat3 Iseg = delva_inertia(rw, rw.mass_fraction * a.mass, L);
      const Vec3 eb = equivalent_box(bname, rw.mass_fraction * a.mass, Vec3(Iseg(0, 0), Iseg(1, 1), Iseg(2, 2)));
      const double R = 0.25 * (eb.x() + eb.y());
      const auto pieces = split_bone(bname, mass, L, rw.com_fraction, Vec3(rw.r_sag, rw.r_trans, rw.r_long),
                                     rw.r_long * rw.r_long / 2.0, cuts, B.min_density_ratio);
      std::vector<int> idx;
      for (std::size_t j = 0; j < pieces.size(); ++j) {
        const BonePiece& bp = pieces[j];
        Segment g;
        g.name = bname + "_" + std::to_string(j + 1);
        g.anatomical = B.segment;
        g.bone = bname;
        g.group = group;
        g.side = side;
        g.mass = bp.mass;
        g.reference.p = Pp + bp.x0 * L * u;
        g.axis_from = Vec3::Zero();
        g.axis_to = (bp.x1 - bp.x0) * L * u;
        g.length = (bp.x1 - bp.x0) * L;
        g.com = (bp.com - bp.x0) * L * u;
        g.inertia = diag(bp.inertia.x(), bp.inertia.y(), bp.inertia.z());
        g.muscle_mass_share = share(B.segment);
        Shape sh;
        sh.type = Shape::Type::capsule;
        sh.pose.p = 0.5 * g.axis_to;
        sh.size = Vec3(R, 0.5 * g.length, 0);
        g.shapes.push_back(sh);
        m.segments.push_back(g);
        idx.push_back(static_cast<int>(m.segments.size()) - 1);
      }
      bone_pieces[bname] = idx;
      bone_nodes_of[bname] = nodes;
      // Springs at the cuts, in the section frame S (x distal along the bone, y = segment y, z = x cross y).
      Mat3 Sax;
      Sax.col(0) = u;
      Sax.col(1) = Vec3::UnitY();
      Sax.col(2) = u.cross(Vec3::UnitY());
      const Quat Sq(Sax);
      const auto& G = B.section;
      for (std::size_t j = 0; j < cuts.size(); ++j) {
        BoneSpring sp;
        sp.name = bname + "_cut" + std::to_string(j + 1);
        sp.bone = bname;
        sp.parent = idx[j];
        sp.child = idx[j + 1];
        sp.in_parent = (cuts[j] - edges[j]) * L * u;
        sp.in_child = Vec3::Zero();
        sp.frame = Sq;
        sp.element_length = (nodes[j + 1] - nodes[j]) * L;
        sp.stiffness = beam_spring_stiffness(B.material.youngs_modulus_pa, B.material.poisson_ratio, G.area_m2, G.iy_m4,
                                             G.iz_m4, G.j_m4, sp.element_length);
        // Damping: fraction of critical for the reduced mass (translations) and the reduced inertia of the two
        // pieces about the cut (rotations), per S axis.
        const Segment& pa = m.segments[static_cast<std::size_t>(sp.parent)];
        const Segment& pb = m.segments[static_cast<std::size_t>(sp.child)];
        const double mred = pa.mass * pb.mass / (pa.mass + pb.mass);
        for (int d = 0; d < 3; ++d) {
          const auto ax = static_cast<std::size_t>(d);
          sp.damping[ax] = 2.0 * B.zeta * std::sqrt(sp.stiffness[ax] * mred);
          const Vec3 e = Sax.col(d);
          auto about_cut = [&](const Segment& g, const Vec3& cut) {
            const Vec3 rr = g.com - cut;
            return e.dot(g.inertia * e) + g.mass * (rr.squaredNorm() - std::pow(rr.dot(e), 2));
          };
          const double Ia = about_cut(pa, sp.in_parent), Ib = about_cut(pb, sp.in_child);
          sp.damping[3 + ax] = 2.0 * B.zeta * std::sqrt(sp.stiffness[3 + ax] * Ia * Ib / (Ia + Ib));
        }
        const std::size_t spring_index = m.springs.size();
        m.springs.push_back(sp);
        if (!B.cuts[j].section.empty()) {
          Section S;
          S.name = B.cuts[j].section + sx;
          S.spring = static_cast<int>(spring_index);
          S.geometry = B.section;
          S.material = B.material;
          m.sections.push_back(S);
        }
      }
    }
    {
      // Patella: own body, origin at the knee joint centre (its hinge), COM at the given position.
      Segment g;
      g.name = "patella" + sx;
      g.anatomical = "patella";
      g.group = group;
      g.side = side;
      g.mass = s.patella.mass;
      g.reference.p = pt("KJC" + SX);
      g.com = k == 0 ? s.patella.position : mirror_point(s.patella.position);
      g.axis_from = g.axis_to = g.com;
      g.inertia = diag(s.patella.inertia.x(), s.patella.inertia.y(), s.patella.inertia.z());
      g.muscle_mass_share = share("patella");
      Shape sh;
      sh.type = Shape::Type::sphere;
      sh.pose.p = g.com;
      sh.size = Vec3(s.patella.radius, 0, 0);
      g.shapes.push_back(sh);
      m.segments.push_back(g);
    }
    {
      // Foot: de Leva foot row (HEEL-TTIP), origin at the ankle joint centre; COM on the heel-toe line raised to
      // the middle of the foot box height.
      const auto& ft = row("foot");
      const double mass = ft.mass_fraction * a.mass;
      const Vec3 A = pt("AJC" + SX), H = pt("HEEL" + SX), T = pt("TTIP" + SX);
      const Mat3 I = delva_inertia(ft, mass, sL * ft.length, true);
      const Vec3 eb = equivalent_box("foot" + sx, mass, Vec3(I(0, 0), I(1, 1), I(2, 2)));
      const int i = add_rigid("foot" + sx, "foot", group, side, A, H, T, mass, ft.com_fraction, I);
      Segment& g = m.segments[static_cast<std::size_t>(i)];
      g.com.z() += 0.5 * eb.z();
      Shape sh;
      sh.type = Shape::Type::box;
      sh.size = Vec3(0.5 * (T - H).norm(), 0.5 * eb.y(), 0.5 * eb.z());
      sh.pose.p = Vec3(0.5 * (g.axis_from.x() + g.axis_to.x()), 0.0, -hA + 0.5 * eb.z());
      g.shapes.push_back(sh);
    }
  }

  // Resolve a segment or bone name to a segment index (bone: first piece as child, last as parent, or the
  // piece containing a point).
  auto resolve = [&](const std::string& n, int which /*0 first, 1 last*/) -> int {
    if (bone_pieces.count(n)) return which == 0 ? bone_pieces[n].front() : bone_pieces[n].back();
    const int i = m.segment_index(n);
    check(i >= 0, "body model: unknown segment '{}'", n);
    return i;
  };
  auto resolve_point = [&](const std::string& n, const Vec3& p_body) -> int {
    if (!bone_pieces.count(n)) return resolve(n, 0);
    const auto& idx = bone_pieces[n];
    for (int i : idx) {
      const Segment& g = m.segments[static_cast<std::size_t>(i)];
      const double t = (p_body - g.reference.p).dot(g.axis_to.normalized());
      if (t >= -1e-9 && t <= g.length + 1e-9) return i;
    }
    return idx.back();
  };

  // Joints (right side written; left mirrored).
  for (const JointSpec& J : s.joints) {
    std::vector<std::string> sides = J.sides.empty() ? std::vector<std::string>{""} : J.sides;
    for (const auto& sd : sides) {
      const bool left = sd == "l";
      const std::string low = sd, up = sd == "r" ? "R" : sd == "l" ? "L" : "";
      Joint j;
      j.name = sd.empty() ? J.name : J.name + "_" + sd;
      j.type = J.type;
      j.parent = resolve(replace_all(J.parent, "{s}", low), 1);
      j.child = resolve(replace_all(J.child, "{s}", low), 0);
      check(j.parent != j.child, "joint '{}': parent and child are the same segment", j.name);
      const Vec3 at = pt(replace_all(J.at, "{S}", up));
      j.in_parent = m.segments[static_cast<std::size_t>(j.parent)].reference.inverse().apply(at);
      j.in_child = m.segments[static_cast<std::size_t>(j.child)].reference.inverse().apply(at);
      for (Coordinate c : J.coords) {
        c.name = j.name + "_" + c.name;
        if (left) c.axis = c.translation ? mirror_point(c.axis) : mirror_axis(c.axis);
        if (!c.translation) {
          c.hold_kp = J.kp;
          c.hold_kd = J.kd;
        }
        j.coords.push_back(c);
      }
      m.joints.push_back(j);
    }
  }
  // Every segment except the root must be reached exactly once by a joint or a bone spring (a tree).
  {
    std::vector<int> parent_count(m.segments.size(), 0);
    for (const auto& j : m.joints) parent_count[static_cast<std::size_t>(j.child)]++;
    for (const auto& sp : m.springs) parent_count[static_cast<std::size_t>(sp.child)]++;
    for (std::size_t i = 0; i < m.segments.size(); ++i) {
      if (static_cast<int>(i) == m.root) {
        check(parent_count[i] == 0, "body model '{}': the root segment '{}' must not be a joint child", m.name, m.segments[i].name);
        continue;
      }
      check(parent_count[i] == 1, "body model '{}': segment '{}' must be the child of exactly one joint, found {}", m.name,
              m.segments[i].name, parent_count[i]);
    }
  }

  // Patellar ligaments.
  for (int k = 0; k < 2; ++k) {
    const std::string sx = k == 0 ? "_r" : "_l";
    LinkSpring l;
    l.name = "patellar_ligament" + sx;
    l.a = m.segment_index("patella" + sx);
    l.b = bone_pieces["tibia" + sx].front();
    const Segment& pa = m.segments[static_cast<std::size_t>(l.a)];
    const Segment& tb = m.segments[static_cast<std::size_t>(l.b)];
    l.on_a = pa.com + (k == 0 ? s.patella.lig_patella : mirror_point(s.patella.lig_patella));
    const Vec3 tib_body = pt(k == 0 ? "KJC_R" : "KJC_L") + (k == 0 ? s.patella.lig_tibia : mirror_point(s.patella.lig_tibia));
    l.on_b = tb.reference.inverse().apply(tib_body);
    l.rest_length = (pa.reference.apply(l.on_a) - tb.reference.apply(l.on_b)).norm();
    check(l.rest_length > 0.0, "patellar ligament '{}': attachment points coincide", l.name);
    l.stiffness = s.patella.lig_k;
    l.damping = 2.0 * s.patella.lig_zeta * std::sqrt(l.stiffness * pa.mass);
    m.links.push_back(l);
  }

  // Landmarks.
  for (const LandmarkSpec& L : s.landmarks) {
    Landmark lm;
    lm.name = L.name;
    if (L.kind == "com") {
      lm.segment = resolve(L.segment, 0);
      lm.point = m.segments[static_cast<std::size_t>(lm.segment)].com + L.offset;
    } else {
      const Vec3 pb = L.kind == "point" ? pt(L.p) : Vec3(pt(L.p) + L.fraction * (pt(L.q) - pt(L.p)));
      lm.segment = resolve_point(L.segment, pb);
      lm.point = m.segments[static_cast<std::size_t>(lm.segment)].reference.inverse().apply(pb) + L.offset;
    }
    m.landmarks.push_back(lm);
  }

  m.self_collision = s.self_collision;
  return m;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path);
  check(in.good(), "body model: cannot open '{}'", path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

std::string am50_directory() { return std::string(PED_DATA_DIR) + "/bodies/am50"; }

BodyModel parse_body_model(const BodyModelSources& src, const std::vector<std::string>& overrides) {
  std::vector<std::string> ob, oj, ox;
  for (const auto& o : overrides) {
    const auto colon = o.find(':');
    const auto eq = o.find('=');
    check(colon != std::string::npos && (eq == std::string::npos || colon < eq),
            "body model override '{}': expected 'body:', 'joints:' or 'bones:' before the key", o);
    const std::string f = o.substr(0, colon), rest = o.substr(colon + 1);
    if (f == "body") ob.push_back(rest);
    else if (f == "joints") oj.push_back(rest);
    else if (f == "bones") ox.push_back(rest);
    else throw InputError(fmt::format("body model override '{}': unknown file '{}' (expected body, joints or bones)", o, f));
  }
  auto body = config::Document::parse(src.body, src.name_body, ob);
  auto joints = config::Document::parse(src.joints, src.name_joints, oj);
  auto bones = config::Document::parse(src.bones, src.name_bones, ox);
  Specs s;
  read_body(body, s);
  read_joints(joints, s);
  read_bones(bones, src.data_dir, s);
  std::string messages;
  for (config::Document* d : {&body, &joints, &bones}) {
    try {
      d->finish();
    } catch (const InputError& e) {
      messages += (messages.empty() ? "" : "\n") + std::string(e.what());
    }
  }
  if (!messages.empty()) throw InputError(messages);
  return derive(s);
}

BodyModel load_body_model(const std::string& dir, const std::vector<std::string>& overrides) {
  BodyModelSources src;
  src.name_body = dir + "/body.yaml";
  src.name_joints = dir + "/joints.yaml";
  src.name_bones = dir + "/bones.yaml";
  src.data_dir = (std::filesystem::path(dir) / ".." / "..").lexically_normal().string();
  src.body = read_file(src.name_body);
  src.joints = read_file(src.name_joints);
  src.bones = read_file(src.name_bones);
  return parse_body_model(src, overrides);
}

}  // namespace ped::bodies
