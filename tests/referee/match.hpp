#pragma once
// A scripted match for the referee tests: a World without vision noise, the Referee,
// the agent list the server would hand it, and the cycle of the server (ball before the
// step, World::step, Referee::update). Robots are placed where a test wants them, the
// ball is moved with a velocity, contacts are made by rolling the ball against a foot.
#include "rc3d/nao/world.hpp"
#include "rc3d/sim/referee/referee.hpp"
#include "rc3d/sim/world.hpp"

#include <Eigen/Core>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace rc3d::sim::referee::test {

class Match {
 public:
  explicit Match(RefereeParams params = {}) : referee(params) {}

  World world{WorldParams{.vision_noise = false}};
  Referee referee;
  std::vector<AgentEntry> agents;
  int cycle_count = 0;  ///< referee updates so far
  std::vector<std::string> log;
  std::vector<SelfCollisionFreeze> freezes;

  /// A robot of `team` with `unum`, standing at (x, y) facing `yaw_rad` (0 = +x).
  RobotId add(Team team, int unum, double x, double y, double yaw_rad = 0.0,
              nao::RobotType type = nao::RobotType::kType0) {
    const RobotId id = world.add_robot(type);
    world.place_robot(id, x, y, nao::Placement::kAgentRadius_m, yaw_rad);
    agents.push_back({id, team, unum, type});
    return id;
  }
  /// A connection without a body (counts in the agent count only).
  void connect_without_body() { agents.push_back({}); }

  /// One server cycle: the step and the referee's update.
  void cycle() {
    const Eigen::Vector3d before = world.ball().p_world_m;
    world.step();
    auto out = referee.update(world, {agents, before}, 0.02f);
    ++cycle_count;
    log.insert(log.end(), out.log.begin(), out.log.end());
    freezes.insert(freezes.end(), out.freezes.begin(), out.freezes.end());
  }
  void cycles(int n) {
    for (int k = 0; k < n; ++k) cycle();
  }
  /// Cycles until `done` holds after one (at most `max`); the number run, or -1.
  int until(const std::function<bool()>& done, int max) {
    for (int k = 1; k <= max; ++k) {
      cycle();
      if (done()) return k;
    }
    return -1;
  }
  int until_mode(PlayMode mode, int max) {
    return until([&] { return this->mode() == mode; }, max);
  }

  PlayMode mode() const { return referee.state().play_mode(); }
  Eigen::Vector3d torso(RobotId id) const { return world.ground_truth(id).torso.p_world_m; }
  Eigen::Vector3d ball() const { return world.ball().p_world_m; }

  /// The ball rolled at `speed` against the toes of `id` from 0.25 m in front of it, and
  /// cycles until the robot touches it (at most 40). True if it did; the touch is the
  /// last cycle's.
  bool touch(RobotId id, double speed_mps = 1.0) {
    const auto gt = world.ground_truth(id);
    const Eigen::Vector3d forward(std::cos(gt.yaw_rad), std::sin(gt.yaw_rad), 0);
    Eigen::Vector3d at = gt.torso.p_world_m + 0.25 * forward;
    at.z() = nao::Ball::kRadius_m;
    world.place_ball(at, -speed_mps * forward);
    for (int k = 0; k < 40; ++k) {
      cycle();
      for (const RobotId r : world.ball_contacts())
        if (r == id) return true;
    }
    return false;
  }

  /// The robot `id` put with its toes against the ball where it is (the referee holds
  /// it there during a kick), facing it, and cycles until it touches (at most 10).
  bool step_onto_ball(RobotId id) {
    const Eigen::Vector3d b = ball();
    const Eigen::Vector3d t = torso(id);
    const double yaw = std::atan2(b.y() - t.y(), b.x() - t.x());
    // The toes reach 0.105 m in front of the torso: 0.13 m overlaps the ball by 1.7 cm.
    const Eigen::Vector3d at = b - 0.13 * Eigen::Vector3d(std::cos(yaw), std::sin(yaw), 0);
    world.place_robot(id, at.x(), at.y(), nao::Placement::kAgentRadius_m, yaw);
    for (int k = 0; k < 10; ++k) {
      cycle();
      for (const RobotId r : world.ball_contacts())
        if (r == id) return true;
    }
    return false;
  }
};

}  // namespace rc3d::sim::referee::test
