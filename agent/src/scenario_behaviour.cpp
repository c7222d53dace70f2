#include "rc3d/agent/scenario_behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::agent {
namespace {
double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}
}  // namespace

ScenarioBehaviour::ScenarioBehaviour(const scenario::Scenario& scenario, const Params& params)
    : scenario_(scenario), params_(params) {}

void ScenarioBehaviour::reset() {
  arrived_ = false;
  home_.reset();
  fell_at_s_.reset();
  last_entry_ = nullptr;
}

Pose2 ScenarioBehaviour::start_pose() const {
  return {scenario_.start.x_m, scenario_.start.y_m, scenario_.start.rot_rad};
}

nao::WalkCommand ScenarioBehaviour::go_to_start(const Pose2& pose) {
  const Pose2 goal = home();
  const double ex_w = goal.x_m - pose.x_m;
  const double ey_w = goal.y_m - pose.y_m;
  const double dist = std::hypot(ex_w, ey_w);
  if (arrived_ && dist > params_.goto_leave_m) arrived_ = false;
  if (!arrived_ && dist < params_.goto_arrive_m) arrived_ = true;
  if (arrived_) return {};
  // Error into the robot frame (x forward, y left).
  const double c = std::cos(pose.yaw_rad), s = std::sin(pose.yaw_rad);
  const double ex = c * ex_w + s * ey_w;
  const double ey = -s * ex_w + c * ey_w;
  // Straight at the goal, with a speed proportional to the distance (within limits).
  nao::WalkCommand cmd;
  const double speed = std::clamp(params_.goto_gain_per_s * dist, params_.goto_min_speed_mps,
                                  params_.goto_max_speed_mps);
  cmd.vx_mps = speed * ex / dist;
  cmd.vy_mps = speed * ey / dist;
  const double heading_error = wrap(goal.yaw_rad - pose.yaw_rad);
  const double w = params_.goto_max_turn_radps;
  if (std::abs(heading_error) > params_.goto_heading_deadband_rad)
    cmd.omega_radps = std::clamp(params_.goto_heading_gain_per_s * heading_error, -w, w);
  return cmd;
}

ScenarioBehaviour::Output ScenarioBehaviour::update(const Input& in, double /*dt_s*/) {
  Output out;
  if (!home_ && in.pose && in.t_s < params_.home_capture_s) home_ = in.pose;
  out.entry = scenario::entry_at(scenario_, in.t_s);
  const bool entry_started = out.entry != last_entry_;
  last_entry_ = out.entry;
  const bool stop_on_fall = scenario_.on_fall == scenario::OnFall::kStop;
  if (stop_on_fall && in.fallen && !fell_at_s_) fell_at_s_ = in.t_s;
  out.finished = in.t_s >= scenario_.duration_s ||
                 (fell_at_s_ && in.t_s - *fell_at_s_ >= params_.stop_after_fall_s);
  if (in.fallen || fell_at_s_ || out.finished || out.entry == nullptr) return out;  // stand
  if (entry_started && out.entry->action == scenario::Action::kFall)
    out.fall_request = out.entry->fall_direction;
  if (entry_started && out.entry->action == scenario::Action::kKick)
    out.kick_request = out.entry->kick;
  if (out.entry->action == scenario::Action::kGoToStart) {
    if (in.pose) out.command = go_to_start(*in.pose);
    out.arrived = arrived_;
  } else {
    out.command = out.entry->command;
  }
  return out;
}

BehaviourOutput ScenarioBehaviour::update(const BehaviourInput& in, double dt_s) {
  const Output o = update(Input{in.t_s, in.pose, in.fallen}, dt_s);
  BehaviourOutput out;
  out.walk = o.command;
  out.fall_request = o.fall_request;
  if (o.kick_request)
    out.kick = KickRequest{o.kick_request->right_foot ? KickFoot::kRight : KickFoot::kLeft,
                           o.kick_request->distance_m, o.kick_request->direction_rad};
  out.finished = o.finished;
  out.completed = o.finished && in.t_s >= scenario_.duration_s;
  return out;
}

}  // namespace rc3d::agent
