// Unit test (not validation: no reference outside the code): two worlds stepped in two threads give
// bit-identical results to the same worlds stepped one after the other, on Bullet and on ODE.
#include "engine/api/world.h"
#include "tests/engine/chain_drop.h"
#include "tests/engine/engine_test_util.h"

#include <gtest/gtest.h>

#include <cstring>
#include <thread>

namespace ped::engine::test {
namespace {

// ---------------------------------------------------------------------------------------------------
// Threads: two worlds stepped in two threads give bit-identical results to sequential runs.

void expect_bit_identical(const WorldState& a, const WorldState& b) {
  ASSERT_EQ(a.bodies.size(), b.bodies.size());
  EXPECT_EQ(a.time, b.time);
  for (size_t i = 0; i < a.bodies.size(); ++i) {
    EXPECT_EQ(std::memcmp(a.bodies[i].pose.position.data(), b.bodies[i].pose.position.data(), 3 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.bodies[i].pose.orientation.coeffs().data(), b.bodies[i].pose.orientation.coeffs().data(),
                          4 * sizeof(double)),
              0);
    EXPECT_EQ(std::memcmp(a.bodies[i].linear_velocity.data(), b.bodies[i].linear_velocity.data(), 3 * sizeof(double)), 0);
    EXPECT_EQ(std::memcmp(a.bodies[i].angular_velocity.data(), b.bodies[i].angular_velocity.data(), 3 * sizeof(double)), 0);
  }
}

TEST(EngineThreads, TwoWorldsInTwoThreadsMatchSequentialRunsBitForBit) {
  WorldState seq_b, seq_o;
  chain_drop(kBulletDiscrete, &seq_b);
  chain_drop(kOde, &seq_o);
  for (const auto& [ca, cb] : {std::pair{kBulletDiscrete, kOde}, std::pair{kBulletDiscrete, kBulletDiscrete},
                               std::pair{kOde, kOde}}) {
    WorldState ra, rb;
    std::thread ta([&, c = ca] { chain_drop(c, &ra); });
    std::thread tb([&, c = cb] { chain_drop(c, &rb); });
    ta.join();
    tb.join();
    SCOPED_TRACE(std::string(ca.name) + " + " + cb.name);
    expect_bit_identical(ra, ca.backend == Backend::ode ? seq_o : seq_b);
    expect_bit_identical(rb, cb.backend == Backend::ode ? seq_o : seq_b);
  }
}

}  // namespace
}  // namespace ped::engine::test
