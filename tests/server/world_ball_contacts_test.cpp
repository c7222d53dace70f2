// World::ball_contacts(): the robots whose bodies touched the ball in the last
// step, as the collision callback records them (the referee's "ball touched").
// Lives in tests/server/ (the game layer's use of it), not tests/server/world/.
#include <gtest/gtest.h>

#include "rc3d/nao/world.hpp"
#include "rc3d/sim/world.hpp"

#include <algorithm>
#include <numbers>

namespace rc3d::sim {
namespace {

bool contains(const std::vector<RobotId>& ids, RobotId id) {
  return std::find(ids.begin(), ids.end(), id) != ids.end();
}

/// A robot standing at (x, 0), facing +x, after it settled.
RobotId standing_robot(World& world, double x_m) {
  const RobotId id = world.add_robot(nao::RobotType::kType0);
  world.place_robot(id, x_m, 0.0, nao::Placement::kAgentRadius_m, 0.0);
  return id;
}

TEST(WorldBallContacts, EmptyBeforeTheFirstStepAndForABallOnTheGround) {
  World world(WorldParams{.vision_noise = false});
  EXPECT_TRUE(world.ball_contacts().empty());
  const RobotId far = standing_robot(world, -5.0);
  world.place_ball(Eigen::Vector3d(0, 0, nao::Ball::kRadius_m), Eigen::Vector3d(0, 1, 0));
  for (int k = 0; k < 60; ++k) {
    world.step();
    ASSERT_TRUE(world.ball_contacts().empty()) << "step " << k << ": ground contact is no touch";
  }
  EXPECT_TRUE(world.has_robot(far));
}

TEST(WorldBallContacts, ABallRollingIntoARobotIsItsTouchOnlyWhileInContact) {
  World world(WorldParams{.vision_noise = false});
  const RobotId near = standing_robot(world, -0.6);
  const RobotId far = standing_robot(world, -5.0);
  for (int k = 0; k < 50; ++k) world.step();  // both land and settle
  world.place_ball(Eigen::Vector3d(0.3, 0, nao::Ball::kRadius_m), Eigen::Vector3d(-3, 0, 0));
  int touching_steps = 0;
  int first_touch = -1;
  for (int k = 0; k < 100; ++k) {
    world.step();
    const auto contacts = world.ball_contacts();
    EXPECT_FALSE(contains(contacts, far)) << "step " << k;
    EXPECT_LE(contacts.size(), 1u);
    if (contains(contacts, near)) {
      ++touching_steps;
      if (first_touch < 0) first_touch = k;
    }
  }
  ASSERT_GE(first_touch, 0) << "the ball never touched the robot";
  // 0.9 m minus the ball radius and the foot's reach at <= 3 m/s: not before 0.2 s.
  EXPECT_GE(first_touch, 8);
  EXPECT_LT(touching_steps, 100) << "a touch is per step, not latched";
  // The ball bounced back: it is moving away from the robot or at rest, not inside it.
  EXPECT_GT(world.ball().p_world_m.x(), -0.6);
}

TEST(WorldBallContacts, ARemovedRobotIsNotReported) {
  World world(WorldParams{.vision_noise = false});
  const RobotId id = standing_robot(world, -0.6);
  for (int k = 0; k < 50; ++k) world.step();
  // The ball resting against the robot's feet touches it every step.
  world.place_ball(Eigen::Vector3d(-0.45, 0, nao::Ball::kRadius_m), Eigen::Vector3d(-1, 0, 0));
  bool touched = false;
  for (int k = 0; k < 50 && !touched; ++k) {
    world.step();
    touched = contains(world.ball_contacts(), id);
  }
  ASSERT_TRUE(touched);
  ASSERT_TRUE(world.remove_robot(id));
  EXPECT_TRUE(world.ball_contacts().empty());
}

}  // namespace
}  // namespace rc3d::sim
