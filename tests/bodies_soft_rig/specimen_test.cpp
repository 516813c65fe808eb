// Unit tests of bodies/soft/rig/specimen.h and reference.h: the specimen volume against its muscle set, the world
// and the measured quantities of a run, the reference curves, the NRMSE, and the derived *MAT_S15 set of the rabbit
// tibialis anterior against the EHTM it was sampled from.
#include "bodies/soft/rig/specimen.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "bodies/soft/rig/reference.h"
#include "bodies/soft/rig/rig_file.h"
#include "engine/core/error.h"

using namespace ped::bodies::soft;
using namespace ped::bodies::soft::rig;
namespace muscles = ped::muscles;

namespace {

const SpecimenSpec& rabbit() {
  static const SpecimenSpec s = load_specimen("rabbit_tibialis_anterior");
  return s;
}

SpecimenSpec coarse() {
  SpecimenSpec s = rabbit();
  s.mesh.elements_per_length = 8;
  s.mesh.cross_section_cells = 2;
  return s;
}

TEST(Specimen, VolumeHasTheSizeOfItsMuscleSet) {
  const SpecimenSpec& s = rabbit();
  const MuscleVolume v = build_specimen_volume(s);
  const double l_opt = s.ehtm.l_ce_opt, l_see0 = s.ehtm.l_see0;
  EXPECT_NEAR(v.length, l_opt + l_see0, 1e-9);
  const ZoneInfo& belly = v.zones[static_cast<std::size_t>(Zone::belly)];
  EXPECT_NEAR(belly.length, l_opt, 1e-9);
  EXPECT_NEAR(belly.volume, s.ehtm.pcsa * l_opt, 1e-3 * s.ehtm.pcsa * l_opt);  // muscle_volume.h: V = PCSA l_CE,opt
  EXPECT_NEAR(belly.mass, s.materials.belly.rho * belly.volume, 1e-12);
  // tendon shares: 10 % proximal (short: all transition zone), the rest distal with transition and free tendon
  EXPECT_EQ(v.zones[static_cast<std::size_t>(Zone::proximal_tendon)].layers, 0);
  EXPECT_NEAR(v.zones[static_cast<std::size_t>(Zone::proximal_transition)].length, 0.1 * l_see0, 1e-9);
  EXPECT_GT(v.zones[static_cast<std::size_t>(Zone::distal_tendon)].layers, 0);
  EXPECT_EQ(v.strands.size(), 16u);  // 12/3: one per section grid line
  EXPECT_NEAR(s.section.specific_tension, 22.5e4, 1e-4 * 22.5e4);  // F_max / PCSA of the set (PCSA rounded there)
}

TEST(Specimen, RunAtRestCarriesNoForceAndMeasuresItsBelly) {
  SpecimenSettings st;
  st.kind = FibreKind::passive;
  st.dt = 1e-5;
  SpecimenRun run(coarse(), st);
  EXPECT_GE(run.substeps(), 1);
  EXPECT_EQ(run.fibre_reference_length(), 0.0);
  EXPECT_EQ(run.fibre_stable_step(), std::numeric_limits<double>::infinity());
  for (int i = 0; i < 20; ++i) run.step(0.0);
  const SpecimenSample s = run.sample();
  EXPECT_NEAR(s.force_fixed, 0.0, 1e-6);
  EXPECT_NEAR(s.belly_length, run.belly_rest_length(), 1e-9);
  // the strands follow the spindle's profile: the mean belly polyline is a little longer than the centre line
  EXPECT_GT(run.belly_rest_length(), coarse().ehtm.l_ce_opt);
  EXPECT_NEAR(run.belly_rest_length(), coarse().ehtm.l_ce_opt, 0.005 * coarse().ehtm.l_ce_opt);
  EXPECT_NEAR(s.mid_area, run.mid_area_rest(), 1e-12);
  EXPECT_GT(run.mid_area_rest(), coarse().ehtm.pcsa);  // the spindle's widest section: A_m > the mean PCSA
  double sum = 0.0;
  for (double l : s.layer_length) sum += l;
  EXPECT_NEAR(sum, s.belly_length, 1e-12);
  EXPECT_NEAR(s.j_min, 1.0, 1e-9);
}

TEST(Specimen, PulledPassiveSpecimenPassesItsForceFromEndToEnd) {
  SpecimenSettings st;
  st.kind = FibreKind::passive;
  st.dt = 1e-5;
  SpecimenRun run(coarse(), st);
  const double v = 0.02;  // [m/s] 2 mm in 0.1 s (about 5 % of the belly), then held for 0.1 s
  for (int i = 0; i < 10000; ++i) run.step(0.0 + v);
  for (int i = 0; i < 10000; ++i) run.step(0.0);
  const SpecimenSample s = run.sample();
  EXPECT_NEAR(s.end_position, 2e-3, 1e-9);
  EXPECT_GT(s.force_fixed, 0.0);
  // held 0.1 s: nearly the same force at both ends (measured 4 %: the soft belly still rings a little)
  EXPECT_NEAR(s.force_moving, s.force_fixed, 0.1 * s.force_fixed);
  EXPECT_GT(s.belly_length, run.belly_rest_length());                // the soft belly takes the stretch
  EXPECT_LT(s.mid_area, run.mid_area_rest());  // it narrows (nu 0.499)
}

// keep_going is asked every kKeepGoingEvery steps; false ends the run with a NumericalError naming the specimen.
TEST(Specimen, KeepGoingFalseInterruptsTheRunAtTheNextQuestion) {
  SpecimenSettings st;
  st.kind = FibreKind::passive;
  st.dt = 1e-5;
  int asked = 0;
  st.keep_going = [&asked] { return ++asked < 2; };
  SpecimenRun run(coarse(), st);
  for (long i = 0; i < 2 * kKeepGoingEvery - 1; ++i) run.step(0.0);  // asked once, answered true
  EXPECT_EQ(asked, 1);
  try {
    run.step(0.0);
    FAIL() << "the second question is answered false";
  } catch (const ped::NumericalError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("specimen 'rabbit_tibialis_anterior_r': interrupted at t = ", 0), 0u) << e.what();
  }
  EXPECT_EQ(asked, 2);
}

// A run continued from a saved state (the stress-strain rig's rates share one settle) goes on as the run it came from.
TEST(Specimen, RunContinuedFromItsSavedStateGoesOnTheSame) {
  SpecimenSettings st;
  st.kind = FibreKind::ehtm;
  st.fibre.ehtm = coarse().ehtm;
  st.activation.model = muscles::ActivationModel::direct;
  st.drive.active = true;
  st.drive.level = muscles::Curve::constant(1.0);
  st.dt = 1e-5;
  SpecimenRun a(coarse(), st);
  for (int i = 0; i < 2000; ++i) a.step(0.0);
  const SpecimenState saved = a.save_state();
  SpecimenRun b(coarse(), st);
  b.restore_state(saved);
  for (int i = 0; i < 500; ++i) {
    a.step(0.05);
    b.step(0.05);
  }
  const SpecimenSample sa = a.sample(), sb = b.sample();
  EXPECT_GT(sa.force_fixed, 5.0);
  // not bit for bit (the CVODE history restarts, engine/api/world.h WorldState): measured 7e-8 of the force
  EXPECT_NEAR(sb.force_fixed, sa.force_fixed, 1e-6 * sa.force_fixed);
  EXPECT_NEAR(sb.l_ce, sa.l_ce, 1e-8);
  EXPECT_NEAR(sb.end_position, sa.end_position, 1e-12);
  EXPECT_EQ(b.time(), a.time());
}

TEST(Reference, SiebertRabbitTaCurves) {
  const ForceLengthReference r = load_force_length_reference("siebert2015_rabbit_ta");
  const double u = r.length_unit;
  EXPECT_EQ(u, 0.0367);
  EXPECT_DOUBLE_EQ(r.active(1.0 * u), 1.0);
  EXPECT_DOUBLE_EQ(r.active(1.1 * u), 1.0);  // the plateau
  EXPECT_NEAR(r.active(0.9 * u), 0.92, 1e-12);
  EXPECT_NEAR(r.active(1.805 * u), 0.5, 1e-12);
  EXPECT_EQ(r.active(0.3 * u), 0.0);
  EXPECT_EQ(r.active(2.5 * u), 0.0);
  EXPECT_EQ(r.passive(0.0357), 0.0);
  EXPECT_NEAR(r.passive(0.0367), 0.003 * std::expm1(0.49) / 14.32, 1e-15);
  const double l_02 = 0.0357 + std::log1p(0.2 * 14.32 / 0.003) / 490.0;  // F_PEC = 0.2 F_im
  EXPECT_NEAR(r.passive(l_02), 0.2, 1e-12);
  EXPECT_FALSE(r.extrapolated(l_02 - 1e-6));
  EXPECT_TRUE(r.extrapolated(l_02 + 1e-4));
  EXPECT_THROW(load_force_length_reference("myers1998"), ped::InputError);
}

TEST(Reference, Nrmse) {
  EXPECT_NEAR(nrmse({1.1, 0.9}, {1.0, 1.0}), 0.1, 1e-12);
  EXPECT_NEAR(nrmse({2.0, 2.0}, {1.0, 3.0}), 0.5, 1e-12);        // rmse 1, mean 2
  EXPECT_NEAR(nrmse_range({2.0, 2.0}, {1.0, 3.0}), 0.5, 1e-12);  // rmse 1, range 2
  EXPECT_TRUE(std::isnan(nrmse_range({1.0}, {1.0})));
  EXPECT_THROW(nrmse({1.0}, {1.0, 2.0}), ped::InputError);
  EXPECT_THROW(nrmse({}, {}), ped::InputError);
}

// The *MAT_S15 set was sampled from the EHTM set: every node (as tests/muscles/parameter_sets_test.cpp for piglet_s15).
TEST(RabbitSets, DerivedMatS15TablesMatchTheEhtmAtTheirNodes) {
  const muscles::Ehtm e(muscles::load_parameter_set("rabbit_tibialis_anterior", muscles::ModelKind::ehtm).ehtm);
  const muscles::SpringMuscleS15Parameters s =
      muscles::load_parameter_set("rabbit_tibialis_anterior_s15", muscles::ModelKind::mat_s15).s15;
  const double L = e.parameters().l_ce_opt, F = e.parameters().f_max;
  EXPECT_EQ(s.lo, L);
  EXPECT_EQ(s.fmax, F);
  EXPECT_NEAR(-e.v_max(L, 1.0), s.vmax, 1e-12);
  for (std::size_t i = 0; i < s.tl.xs().size(); ++i)
    EXPECT_NEAR(s.tl.ys()[i], e.f_isom(s.tl.xs()[i] * L), 2e-6) << "tl at " << s.tl.xs()[i];
  for (std::size_t i = 0; i < s.tv.xs().size(); ++i)
    EXPECT_NEAR(s.tv.ys()[i], e.f_ce(L, s.tv.xs()[i] * s.vmax, 1.0) / F, 1e-6) << "tv at " << s.tv.xs()[i];
  for (std::size_t i = 0; i < s.fpe.xs().size(); ++i)
    EXPECT_NEAR(s.fpe.ys()[i], e.f_pee(s.fpe.xs()[i] * L) / F, 1e-6) << "fpe at " << s.fpe.xs()[i];
  for (std::size_t i = 0; i < s.sv.xs().size(); ++i)
    EXPECT_NEAR(s.sv.ys()[i], e.v_max(L, s.sv.xs()[i]) / e.v_max(L, 1.0), 1e-6) << "sv at " << s.sv.xs()[i];
}

}  // namespace
