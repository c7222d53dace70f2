// BallStateAspect (docs/referee.md §3.2): the robots touching the ball in this step and
// the last one that did, whether the ball is on the field and where it last was, and
// whether it is in a goal's sensor box.
#include "referee_impl.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::sim::referee {
namespace {

/// The goal sensor box of goal.rsg: the goal minus one ball diameter in depth and
/// width, full height, centred half a goal depth behind the goal line (soccer.rsg);
/// ODE's sphere-box test (contact when the centre is at most one radius from the box).
bool in_sensor_box(const RefereeParams& params, const Eigen::Vector3d& ball, double side) {
  const double radius = static_cast<float>(params.ball_radius_m);
  const double goal_depth = params.goal_depth_m;
  const double half_x = (goal_depth - 2.0 * radius) / 2.0;
  const double half_y = (params.goal_width_m - 2.0 * radius) / 2.0;
  const double half_z = params.goal_height_m / 2.0;
  const double centre_x = side * (params.field_length_m / 2.0 + goal_depth / 2.0);
  const double dx = std::max(std::abs(ball.x() - centre_x) - half_x, 0.0);
  const double dy = std::max(std::abs(ball.y()) - half_y, 0.0);
  const double dz = std::max(std::abs(ball.z() - half_z) - half_z, 0.0);
  return std::sqrt(dx * dx + dy * dy + dz * dz) <= radius;
}

}  // namespace

void Referee::Impl::update_ball_state(Pitch& p, const RefereeInput& in) {
  // UpdateCollidingAgents: the first robot that touched the ball in this step becomes
  // the last toucher, stamped with the game time of this update.
  ball.touched_by_left = false;
  ball.touched_by_right = false;
  ball.touching.clear();
  const std::vector<RobotId> contacts = p.world().ball_contacts();
  if (!contacts.empty()) {
    ball.last_toucher = contacts.front();
    ball.last_touch_time_s = state.time_s();
    for (const RobotId id : contacts) {
      const Agent* a = p.find(id);
      if (a == nullptr) continue;
      ball.touching.push_back(id);
      if (a->team == Team::kLeft) ball.touched_by_left = true;
      if (a->team == Team::kRight) ball.touched_by_right = true;
    }
  }
  // UpdateBallOnField and UpdateLastValidBallPos, from the ball after the step.
  const salt::Vec3f b = p.ball_body();
  const float half_length = params.field_length_m * 0.5f;
  const float half_width = params.field_width_m * 0.5f;
  ball.on_field = std::fabs(b.x) < half_length + params.ball_radius_m + 0.001 &&
                  std::fabs(b.y) < half_width + params.ball_radius_m + 0.001;
  if (ball.on_field) ball.last_valid = b;
  // UpdateGoalState: the sensor boxes record the ball in the collision pass, i.e.
  // where the ball was before the step.
  if (in_sensor_box(params, in.ball_before_step_m, -1.0)) {
    ball.goal = Team::kLeft;
  } else if (in_sensor_box(params, in.ball_before_step_m, 1.0)) {
    ball.goal = Team::kRight;
  } else {
    ball.goal = Team::kNone;
  }
}

bool Referee::Impl::touched_by(Team team) const {
  if (team == Team::kLeft) return ball.touched_by_left;
  if (team == Team::kRight) return ball.touched_by_right;
  return !ball.touched_by_left && !ball.touched_by_right;
}

const Agent* Referee::Impl::last_toucher(const Pitch& p) const {
  return ball.last_toucher ? p.find(*ball.last_toucher) : nullptr;
}

}  // namespace rc3d::sim::referee
