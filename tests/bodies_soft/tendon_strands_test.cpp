// Unit test (label unit: the chain bookkeeping, the law against muscles::Ehtm itself, the forces against the
// energy's gradient; no outside reference) of the tendon strands of the soft muscle volumes
// (bodies/soft/tendon_strands.h):
//  * chains: for every muscle of the shipped library (12/3 mesh) the proximal chain runs from the origin anchor node
//    through tendon / transition segments to the first belly node, the distal chain from the last belly node to
//    the insertion anchor node; rest lengths > 0, weights sum to 1 per muscle;
//  * law: a strand stretched by a known strain carries w F_SEE(l_SEE,0 (1 + strain)), nothing when shortened;
//  * forces: they sum to zero and are minus the gradient of the stored energy (finite differences);
//  * element: stored energy = Σ w E_SEE after apply() (twice), work = -stored; explicit stability rho of the
//    shipped meshes in the assembled AM50 body (12/3 and 8/2, dt = 1e-4 s), and the NumericalError at a too
//    large dt.
#include "bodies/soft/tendon_strands.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>

#include "bodies/load.h"
#include "engine/core/error.h"
#include "tests/bodies_soft/soft_fixture.h"

using namespace ped::bodies;
using namespace ped::bodies::soft;
using ::testing::HasSubstr;

namespace {

const MuscleLibrary& lib() { return ped::test::muscle_library(); }
const BodyModel& am50() { return ped::test::am50_model(); }
using ped::test::reference_segment_poses;
MeshSettings mesh(int elements, int cells) {
  MeshSettings m = lib().mesh;
  m.elements_per_length = elements;
  m.cross_section_cells = cells;
  return m;
}
const LegMuscles& legs_12_3() {
  static const LegMuscles l =
      build_leg_muscles(lib(), lib().standin, reference_poses(lib().standin), mesh(12, 3), "rl");
  return l;
}
const MuscleVolume& volume(const std::string& name) {
  for (const auto& v : legs_12_3().volumes)
    if (v.name == name) return v;
  throw std::runtime_error("no volume " + name);
}

bool in_set(const NodeSet& s, int node) { return std::find(s.nodes.begin(), s.nodes.end(), node) != s.nodes.end(); }

}  // namespace

TEST(TendonStrands, ChainsRunFromTheAnchorsToTheBellyForEveryShippedMuscle) {
  for (std::size_t k = 0; k < legs_12_3().volumes.size(); ++k) {
    const MuscleVolume& v = legs_12_3().volumes[k];
    SCOPED_TRACE(v.name);
    const auto strands = make_tendon_strands(v, static_cast<int>(k));
    ASSERT_EQ(strands.size(), v.strands.size());  // every shipped muscle has a tendon or transition zone
    double w = 0.0;
    for (const TendonStrand& t : strands) {
      const FibreStrand& fs = v.strands[static_cast<std::size_t>(t.strand)];
      EXPECT_EQ(t.soft, static_cast<int>(k));
      EXPECT_EQ(t.weight, fs.weight);
      EXPECT_GT(t.rest_length, 0.0);
      EXPECT_FALSE(t.proximal.empty() && t.distal.empty());
      EXPECT_NE(t.proximal.size(), 1u);
      EXPECT_NE(t.distal.size(), 1u);
      w += t.weight;
      const std::size_t n = fs.segment_zone.size();
      if (!t.proximal.empty()) {
        EXPECT_TRUE(in_set(v.origin, t.proximal.front()));
        const std::size_t p = t.proximal.size() - 1;  // segments in the chain
        for (std::size_t s = 0; s < p; ++s) {
          EXPECT_EQ(t.proximal[s], fs.nodes[s]);
          EXPECT_TRUE(fs.segment_zone[s] == Zone::proximal_tendon || fs.segment_zone[s] == Zone::proximal_transition);
        }
        EXPECT_EQ(fs.segment_zone[p], Zone::belly);  // the chain's last node is the first belly node
      } else {
        EXPECT_EQ(fs.segment_zone.front(), Zone::belly);
      }
      if (!t.distal.empty()) {
        EXPECT_TRUE(in_set(v.insertion, t.distal.back()));
        const std::size_t d = n - (t.distal.size() - 1);  // first distal segment
        for (std::size_t s = d; s < n; ++s) {
          EXPECT_EQ(t.distal[s - d + 1], fs.nodes[s + 1]);
          EXPECT_TRUE(fs.segment_zone[s] == Zone::distal_tendon || fs.segment_zone[s] == Zone::distal_transition);
        }
        EXPECT_EQ(fs.segment_zone[d - 1], Zone::belly);  // the chain's first node is the last belly node
      } else {
        EXPECT_EQ(fs.segment_zone.back(), Zone::belly);
      }
      // the rest length is that of the zones' layers along the strand (centre line: the zone lengths)
      EXPECT_NEAR(t.rest_length,
                  chain_length(t.proximal, v.mesh().nodes) + chain_length(t.distal, v.mesh().nodes), 1e-15);
    }
    EXPECT_NEAR(w, 1.0, 1e-12);
  }
  // the soleus has a fleshy origin: no proximal chains; the semitendinosus has a proximal transition only
  for (const TendonStrand& t : make_tendon_strands(volume("soleus_r"), 0)) EXPECT_TRUE(t.proximal.empty());
  const auto st = make_tendon_strands(volume("semitendinosus_r"), 0);
  EXPECT_EQ(st.front().proximal.size(), 2u);
}

TEST(TendonStrands, AMuscleWithoutTendonGetsNoStrands) {
  MuscleVolume v = volume("vastus_medialis_r");
  for (auto& fs : v.strands) std::fill(fs.segment_zone.begin(), fs.segment_zone.end(), Zone::belly);
  EXPECT_TRUE(make_tendon_strands(v, 0).empty());
}

TEST(TendonStrands, LawIsTheMusclesSeeLawMappedOntoItsSlackLength) {
  const MuscleVolume& v = volume("gastrocnemius_medialis_r");
  const TendonLaw law = make_tendon_law(lib(), v);
  const ped::muscles::EhtmParameters& p = law.see.parameters();
  EXPECT_EQ(p.l_see0, v.hill.l_slack);
  EXPECT_EQ(p.f_max, v.hill.f_max);
  EXPECT_NEAR(p.df_see0, lib().active.df_see0_per_f_max * v.hill.f_max, 1e-12);
  const ped::muscles::Ehtm ref(tendon_see_parameters(lib(), v));
  const TendonStrand t = make_tendon_strands(v, 0)[5];
  // stretch every node of the chains away from the belly end so that L = R (1 + strain): scale along the chain
  for (double strain : {-0.02, 0.0, 0.01, 0.03, 0.0425, 0.06}) {
    std::vector<Vec3> x = v.mesh().nodes;
    for (const auto* chain : {&t.proximal, &t.distal}) {
      if (chain->empty()) continue;
      const bool from_back = chain == &t.proximal;  // the belly end stays, the anchor end moves
      const Vec3 fix = x[static_cast<std::size_t>(from_back ? chain->back() : chain->front())];
      for (int n : *chain) {
        Vec3& xn = x[static_cast<std::size_t>(n)];
        xn = fix + (1.0 + strain) * (xn - fix);
      }
    }
    const TendonStrandState s = tendon_strand_state(t, law, x);
    EXPECT_NEAR(s.length, t.rest_length * (1 + strain), 1e-14);
    EXPECT_NEAR(s.strain, strain, 1e-12);
    EXPECT_NEAR(s.see_length, p.l_see0 * (1 + strain), 1e-14);
    const double f = ref.f_see(p.l_see0 * (1 + strain));
    EXPECT_NEAR(s.tension, t.weight * f, 1e-9 * (1 + t.weight * f)) << strain;
    // stored energy: the SEE's energy at that strain, for a tendon of the strand's length R instead of l_SEE,0
    EXPECT_NEAR(s.energy, t.weight * t.rest_length / p.l_see0 * ref.see_energy(p.l_see0 * (1 + strain)), 1e-12)
        << strain;
    if (strain <= 0.0) {
      EXPECT_EQ(s.tension, 0.0);
      EXPECT_EQ(s.energy, 0.0);
    } else {
      EXPECT_GT(s.tension, 0.0);
    }
  }
}

TEST(TendonStrands, ForcesSumToZeroAndAreMinusTheEnergyGradient) {
  const MuscleVolume& v = volume("semitendinosus_r");  // proximal and distal chains
  const TendonLaw law = make_tendon_law(lib(), v);
  const TendonStrand t = make_tendon_strands(v, 0)[6];
  ASSERT_FALSE(t.proximal.empty());
  ASSERT_FALSE(t.distal.empty());
  // a stretched, slightly bent state
  std::vector<Vec3> x = v.mesh().nodes;
  for (std::size_t i = 0; i < t.distal.size(); ++i)
    x[static_cast<std::size_t>(t.distal[i])] += Vec3(0.001 * std::sin(1.0 + i), 0.0005 * i, -0.004 * i);
  x[static_cast<std::size_t>(t.proximal.front())] += Vec3(0.0, 0.0, 0.003);
  const TendonStrandState s = tendon_strand_state(t, law, x);
  ASSERT_GT(s.tension, 0.0);
  std::vector<Vec3> f(x.size(), Vec3::Zero());
  add_tendon_forces(t, s.tension, x, f);
  Vec3 sum = Vec3::Zero();
  for (const Vec3& fi : f) sum += fi;
  EXPECT_LT(sum.norm(), 1e-12 * s.tension);
  // end nodes: T along the end segments
  const auto& d = t.distal;
  const Vec3 x_end = x[static_cast<std::size_t>(d.back())];
  const Vec3 u_end = (x[static_cast<std::size_t>(d[d.size() - 2])] - x_end).normalized();
  EXPECT_LT((f[static_cast<std::size_t>(d.back())] - s.tension * u_end).norm(), 1e-12 * s.tension);
  // f = -dE/dx by central differences at every chain node
  const double h = 1e-7;
  for (const auto* chain : {&t.proximal, &t.distal})
    for (int n : *chain)
      for (int c = 0; c < 3; ++c) {
        std::vector<Vec3> xp = x, xm = x;
        xp[static_cast<std::size_t>(n)][c] += h;
        xm[static_cast<std::size_t>(n)][c] -= h;
        const double g = (tendon_strand_state(t, law, xp).energy - tendon_strand_state(t, law, xm).energy) / (2 * h);
        EXPECT_NEAR(f[static_cast<std::size_t>(n)][c], -g, 1e-5 * s.tension) << "node " << n << " axis " << c;
      }
  std::vector<Vec3> f0(x.size(), Vec3::Zero());
  add_tendon_forces(t, 0.0, x, f0);  // slack: nothing
  for (const Vec3& fi : f0) EXPECT_EQ(fi, Vec3::Zero());
}

namespace {

/// One volume as a soft body in a Bullet world (gravity off), anchored to two fixed bodies.
struct OneMuscleWorld {
  std::unique_ptr<ped::engine::World> world;
  ped::engine::SoftBodyId id;
};
OneMuscleWorld one_muscle_world(const MuscleVolume& v, double dt, int substeps) {
  ped::engine::WorldSettings ws;
  ws.backend = ped::engine::Backend::bullet;
  ws.bullet_deformable_world = true;
  ws.gravity = Vec3::Zero();
  ws.dt = dt;
  ws.substeps = substeps;
  OneMuscleWorld w;
  w.world = ped::engine::make_world(ws);
  ped::engine::BodyDesc b;
  b.motion = ped::engine::Motion::fixed;
  b.name = "origin";
  b.pose.position = v.origin.positions.front();
  const auto a = w.world->add_body(b);
  b.name = "insertion";
  b.pose.position = v.insertion.positions.front();
  const auto c = w.world->add_body(b);
  SoftBodyOptions so;
  const auto pick = [&](const NodeSet& set, int, const Vec3&) { return &set == &v.origin ? a : c; };
  const SoftMuscleBody sb = to_soft_body(v, carrier_materials(v, lib().materials), so, pick);
  w.id = w.world->add_soft_body(sb.desc);
  return w;
}

}  // namespace

TEST(TendonStrandLoads, StoredEnergyIsTheSumOfTheStrandsScaledSeeEnergyAndWorkIsMinusIt) {
  const MuscleVolume& v = volume("semitendinosus_r");
  OneMuscleWorld w = one_muscle_world(v, 1e-4, 2);
  TendonStrandLoads el(make_tendon_strands(v, 0), {make_tendon_law(lib(), v)}, {w.id}, *w.world);
  EXPECT_EQ(el.name(), "tendons");
  EXPECT_EQ(el.hold_beta(), 0.25);  // two engine sub-steps: the loads at x + (s - 1) / (2 s) dt v
  EXPECT_LT(el.energy().stored, 1e-40);  // as built: slack (to the rounding of the engine's node positions)
  EXPECT_EQ(el.energy().work, 0.0);
  EXPECT_EQ(el.strands().size(), 16u);
  // stretch the muscle by 2 % along its chord (anchors included; set_state moves every node)
  ped::engine::WorldState s = w.world->state();
  const Vec3 o = v.origin.positions.front();
  for (Vec3& p : s.soft_bodies[0].positions) p = o + 1.02 * (p - o);
  w.world->set_state(s);
  double expected = 0.0;
  const ped::muscles::Ehtm ref(tendon_see_parameters(lib(), v));
  for (const TendonStrand& t : el.strands()) {
    const auto& xs = s.soft_bodies[0].positions;
    const double l = (chain_length(t.proximal, xs) + chain_length(t.distal, xs)) * v.hill.l_slack / t.rest_length;
    EXPECT_NEAR(l / v.hill.l_slack, 1.02, 1e-12);
    expected += t.weight * (t.rest_length / v.hill.l_slack) * ref.see_energy(l);
  }
  for (int i = 0; i < 2; ++i) {
    el.apply(*w.world);
    EXPECT_NEAR(el.energy().stored, expected, 1e-12 * expected);
    EXPECT_EQ(el.energy().work, -el.energy().stored);
    EXPECT_EQ(el.energy().dissipated, 0.0);
  }
  EXPECT_GT(expected, 0.0);
  double sum_t = 0.0;
  for (const auto& st : el.states()) sum_t += st.tension;
  EXPECT_NEAR(sum_t, ref.f_see(1.02 * v.hill.l_slack), 1e-9 * sum_t);  // Σw = 1, equal strains
}

TEST(TendonStrandLoads, StabilityOfTheShippedMeshesInTheBody) {
  for (auto [elements, cells] : {std::pair{12, 3}, std::pair{8, 2}}) {
    const BodyModel& m = am50();
    const auto poses = reference_segment_poses(m);
    const SoftLegPlan plan = plan_soft_legs(lib(), m, poses, mesh(elements, cells));
    ped::engine::WorldSettings ws;
    ws.backend = ped::engine::Backend::bullet;
    ws.bullet_deformable_world = true;
    ws.substeps = std::max(2, plan.substeps(1e-4));  // the bone springs need 2
    ws.dt = 1e-4;
    auto world = ped::engine::make_world(ws);
    const AssembledBody body = assemble(*world, plan.model, poses);
    const SoftLegs legs = add_soft_legs(*world, body, plan);
    const auto strands = make_tendon_strands(plan);
    const auto laws = make_tendon_laws(lib(), plan);
    EXPECT_EQ(strands.size(), 20u * static_cast<std::size_t>((cells + 1) * (cells + 1)));
    const TendonStability st = tendon_stability(strands, laws, *world, legs.ids, 1e-4);
    std::cout << "[ tendons  ] mesh " << elements << "/" << cells << ", dt 1e-4 s: design rho = " << st.rho << " ("
              << st.muscle << ", strand " << st.strand << ", k = " << st.stiffness << " N/m, T = " << st.tension
              << " N); at T = w F_max " << st.rho_f_max << "; bones " << st.bone_rho << " (" << st.bone
              << "); node-between-two-springs bound 4 k dt^2 / m_min = " << st.simple_rho
              << "; stable world step " << tendon_stable_step(strands, laws, *world, legs.ids) << " s\n";
    // per muscle (right side; the left mirrors it), for the issue note
    struct Row {
      double rho = 0, axial = 0, geometric = 0, geometric_f_max = 0, simple = 0, ratio = 0;
    };
    std::map<std::string, Row> rows;
    for (std::size_t i = 0; i < strands.size(); ++i) {
      const TendonLaw& law = laws[static_cast<std::size_t>(strands[i].soft)];
      const auto& f = st.factors[i];
      const double w = strands[i].weight, R = strands[i].rest_length;
      const double k = w * law.see.constants().k_see_l * law.see.parameters().l_see0 / R;
      const double ax = 1e-8 * k * f.axial, geo = 1e-8 * w * law.see.parameters().df_see0 * f.geometric;
      Row& r = rows[law.muscle];
      r.rho = std::max(r.rho, ax + geo + f.bones);
      r.axial = std::max(r.axial, ax);
      r.geometric = std::max(r.geometric, geo);
      r.geometric_f_max = std::max(r.geometric_f_max, 1e-8 * w * law.see.parameters().f_max * f.geometric);
      r.simple = std::max(r.simple, 4e-8 * k / f.m_min);
      r.ratio = law.see.parameters().l_see0 / strands[i].rest_length;
      EXPECT_GE(f.bones, 0.0);
    }
    for (const auto& [name, r] : rows)
      if (name.back() == 'r')
        std::cout << "[ tendons  ]   " << name << ": rho " << r.rho << " (axial " << r.axial << ", geometric "
                  << r.geometric << "; geometric at F_max " << r.geometric_f_max << "; 4k/m_min " << r.simple
                  << "; l_SEE,0/R " << r.ratio << ")\n";
    EXPECT_LE(st.rho, 2.0);
    EXPECT_NEAR(tendon_stability_rho(strands, laws, *world, legs.ids, 1e-4), st.rho, 0.0);
    EXPECT_LE(st.rho_f_max, 4.0);  // stable (< 4) up to the maximum isometric force
    EXPECT_LE(st.bone_rho, 2.0);
    EXPECT_NEAR(tendon_stable_step(strands, laws, *world, legs.ids), 1e-4 * std::sqrt(2.0 / st.rho), 1e-15);
    TendonStrandLoads el(strands, laws, legs, *world);  // does not throw
    EXPECT_LT(el.energy().stored, 1e-40);  // as built (to the rounding of the engine's node positions)
    EXPECT_NEAR(el.stability().rho, st.rho, 1e-12);
  }
}

TEST(TendonStrandLoads, TooLargeAStepIsRefusedNamingTheStrand) {
  const MuscleVolume& v = volume("soleus_r");
  OneMuscleWorld w = one_muscle_world(v, 2e-3, 40);  // the 3D body (nu = 0.499) is stable at 5e-5 s sub-steps
  try {
    TendonStrandLoads el(make_tendon_strands(v, 0), {make_tendon_law(lib(), v)}, {w.id}, *w.world);
    FAIL() << "expected a NumericalError";
  } catch (const ped::NumericalError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tendons: muscle 'soleus_r', strand "));
    EXPECT_THAT(e.what(), HasSubstr("> 2 at dt = 0.002 s"));
  }
  // held-load correction for 25 sub-steps: beta = (s - 1) / (2 s)
  OneMuscleWorld w25 = one_muscle_world(v, 1e-4, 25);
  const TendonStrandLoads el25(make_tendon_strands(v, 0), {make_tendon_law(lib(), v)}, {w25.id}, *w25.world);
  EXPECT_NEAR(el25.hold_beta(), 24.0 / 50.0, 1e-15);
  // past the stability limit in a run: apply() ends it naming the strand (soleus stretched 40 %: T about 10 w F_max)
  {
    OneMuscleWorld w3 = one_muscle_world(v, 1e-4, 2);
    TendonStrandLoads el(make_tendon_strands(v, 0), {make_tendon_law(lib(), v)}, {w3.id}, *w3.world);
    ped::engine::WorldState s = w3.world->state();
    const Vec3 o = v.origin.positions.front();
    for (Vec3& p : s.soft_bodies[0].positions) p = o + 1.4 * (p - o);
    w3.world->set_state(s);
    try {
      el.apply(*w3.world);
      FAIL() << "expected a NumericalError";
    } catch (const ped::NumericalError& e) {
      EXPECT_THAT(e.what(), HasSubstr("tendons: muscle 'soleus_r', strand "));
      EXPECT_THAT(e.what(), HasSubstr("> 4 at dt = 0.0001 s (tension "));
    }
  }
  // a bad strand is an input error naming it
  auto strands = make_tendon_strands(v, 0);
  strands[3].rest_length = 0.0;
  OneMuscleWorld w2 = one_muscle_world(v, 1e-4, 2);
  try {
    TendonStrandLoads el(strands, {make_tendon_law(lib(), v)}, {w2.id}, *w2.world);
    FAIL() << "expected an InputError";
  } catch (const ped::InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("tendon strand 3: rest_length must be > 0 m, got 0 m"));
  }
}
