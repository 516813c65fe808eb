// The energy audit (scenarios/energy_audit.cpp) on a real Sim, without files: its columns (every force element's
// account by name, one of the test's own included), a residual of exactly 0 at t = 0, and a residual that is what
// the balance makes of the row's own columns; the result's element accounts and error measures.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include "scenarios/recorders.h"
#include "tests/scenarios/sim_fixture.h"

using namespace ped::scenarios;
using test::kRigidOde;
using test::sample;
namespace en = ped::engine;

namespace {



/// A spring-damper that pulls one body's COM towards an anchor 2 cm to its left: F = -k (x - a) - c v, held
/// over the step. work: F . dx over every step; stored: k |x - a|^2 / 2 now; dissipated: c |v|^2 dt summed.
class Anchor final : public en::ForceElement {
 public:
  Anchor(const en::World& w, en::BodyId b) : body_(b), anchor_(w.pose(b).position + en::Vec3(0, 0.02, 0)) {}
  std::string name() const override { return "anchor"; }
  void apply(en::World& w) override {
    x0_ = w.pose(body_).position;
    const en::Vec3 v = w.linear_velocity(body_);
    f_ = -k_ * (x0_ - anchor_) - c_ * v;
    dissipated_ += c_ * v.squaredNorm() * w.settings().dt;
    w.add_force_at_com(body_, f_);
  }
  void settle(const en::World& w) override { work_ += f_.dot(w.pose(body_).position - x0_); }
  en::ElementEnergy energy() const override {
    return {work_, 0.5 * k_ * (x0_ - anchor_).squaredNorm(), dissipated_};
  }

 private:
  en::BodyId body_;
  en::Vec3 anchor_, x0_ = en::Vec3::Zero(), f_ = en::Vec3::Zero();
  double k_ = 2000.0, c_ = 20.0, work_ = 0.0, dissipated_ = 0.0;
};

}  // namespace

TEST(EnergyAudit, ColumnsResidualAndEveryElementsAccountIncludingOneOfTheCallers) {
  auto sim = test::sim("tb024/fcr-40kmh.yaml", kRigidOde);
  const en::BodyId pelvis = sim->body.bodies[static_cast<std::size_t>(sim->body.model.root)];
  sim->elements.push_back(std::make_unique<Anchor>(*sim->world, pelvis));
  const auto* anchor = sim->elements.back().get();
  const double contact_work0 = sim->world->contact_work();
  auto rec = energy_audit(*sim);
  EXPECT_EQ(rec->file(), "timeseries.csv");

  std::vector<std::string> expect{"energy_kinetic_J", "energy_potential_J", "energy_elastic_J"};
  std::vector<std::string> elements;
  for (const auto& e : sim->elements) elements.push_back(e->name());
  ASSERT_EQ(elements, (std::vector<std::string>{"passive_joints", "ligaments", "vehicle", "anchor"}));
  for (const auto& e : elements)
    for (const char* q : {"work", "stored", "dissipated"}) expect.push_back("energy_" + e + "_" + q + "_J");
  for (const char* c : {"energy_spring_damping_J", "energy_body_contact_dissipated_J", "energy_joint_constraint_work_J",
                        "energy_error_J"})
    expect.push_back(c);
  EXPECT_EQ(rec->columns(), expect);
  const std::size_t E = elements.size(), sd = 3 + 3 * E, bc = sd + 1, cw = sd + 2, err = sd + 3;

  std::vector<std::vector<double>> rows;
  for (int n = 0; n <= 80; ++n) {  // 8 ms: the bumper's contact from about 5 ms
    if (n > 0) {
      test::step(*sim);
      rec->on_step(*sim);
    }
    if (n % 4 != 0) continue;
    rows.push_back(sample(*rec, *sim));
    const auto& row = rows.back();
    // The pedestrian's kinetic energy, body by body (the vehicle's body is kinematic: not counted).
    double ke = 0.0;
    for (auto b : sim->body.bodies) ke += sim->world->kinetic_energy(b);
    EXPECT_NEAR(row[0], ke, 1e-9 * (1.0 + ke)) << sim->world->time();
    EXPECT_EQ(row[1], sim->world->potential_energy());
    EXPECT_EQ(row[2], sim->world->spring_energy());
    const auto a = anchor->energy();
    EXPECT_EQ(row[3 + 3 * 3], a.work);
    EXPECT_EQ(row[3 + 3 * 3 + 1], a.stored);
    EXPECT_EQ(row[3 + 3 * 3 + 2], a.dissipated);
    for (std::size_t i = 0; i < E; ++i) {
      const auto en_i = sim->elements[i]->energy();
      EXPECT_EQ(row[3 + 3 * i], en_i.work) << elements[i];
      EXPECT_EQ(row[3 + 3 * i + 1], en_i.stored) << elements[i];
      EXPECT_EQ(row[3 + 3 * i + 2], en_i.dissipated) << elements[i];
    }
    EXPECT_EQ(row[sd], sim->world->spring_damping_work());
    EXPECT_EQ(row[bc], -(sim->world->contact_work() - contact_work0));
  }
  ASSERT_EQ(rows.size(), 21u);
  EXPECT_EQ(rows[0][err], 0.0);  // t = 0: exactly nothing to account for
  const double e0 = rows[0][0] + rows[0][1] + rows[0][2];
  double err_max = 0.0, scale = std::max(1.0, rows[0][0]);
  for (const auto& row : rows) {
    double works = 0.0;
    for (std::size_t i = 0; i < E; ++i) works += row[3 + 3 * i];
    const double residual = (row[0] + row[1] + row[2]) - e0 - works - row[cw] + row[sd] + row[bc];
    EXPECT_NEAR(row[err], residual, 1e-9 * (1.0 + std::abs(e0)));
    err_max = std::max(err_max, std::abs(row[err]));
    scale = std::max(scale, row[0]);
    for (std::size_t i = 0; i < E; ++i) scale = std::max(scale, std::abs(row[3 + 3 * i]));
  }
  const auto& last = rows.back();
  EXPECT_GT(last[3 + 3 * 2], 0.0);            // the vehicle has done work on the pedestrian
  EXPECT_NE(last[3 + 3 * 3], 0.0);            // and so has the anchor
  EXPECT_GT(last[3 + 3 * 3 + 1], 0.0);
  EXPECT_GT(last[3 + 3 * 3 + 2], 0.0);
  // A sanity bound, not the model's accuracy: 3 ms into the bumper contact the residual (the O(h) error of the held
  // penalty loads, the ligaments' start-up) is about 9 % of the largest energy in play.
  EXPECT_LT(std::abs(last[err]), 0.15 * scale);

  RunResult r;
  rec->finish(*sim, r);
  EXPECT_DOUBLE_EQ(r.energy.error_max_J, err_max);
  EXPECT_DOUBLE_EQ(r.energy.error_max, err_max / scale);
  ASSERT_EQ(r.energy.elements.size(), E);
  for (std::size_t i = 0; i < E; ++i) {
    EXPECT_EQ(r.energy.elements[i].name, elements[i]);
    EXPECT_EQ(r.energy.elements[i].energy.work, last[3 + 3 * i]);
  }
  EXPECT_FALSE(r.energy.note.empty());
  std::vector<double> kinetic, error;
  for (const auto& row : rows) {
    kinetic.push_back(row[0]);
    error.push_back(row[err]);
  }
  EXPECT_EQ(r.traces.series.at("energy_kinetic"), kinetic);
  EXPECT_EQ(r.traces.series.at("energy_error"), error);
}

TEST(EnergyAudit, WithoutAVehicleTheBalanceHasNoVehicleColumns) {
  auto sim = test::sim("standing.yaml", kRigidOde);
  auto rec = energy_audit(*sim);
  const auto cols = rec->columns();
  EXPECT_EQ(cols.size(), 3u + 3u * 2u + 4u);  // passive joints and ligaments
  for (const auto& c : cols) EXPECT_EQ(c.find("vehicle"), std::string::npos) << c;
  EXPECT_EQ(sample(*rec, *sim).back(), 0.0);
  for (int n = 0; n < 20; ++n) {
    test::step(*sim);
    rec->on_step(*sim);
  }
  const auto row = sample(*rec, *sim);
  EXPECT_LT(std::abs(row.back()), 0.05 * std::max(1.0, row[0]));
}
