#include "rc3d/agent/motion_selector.hpp"

#include <cmath>
#include <numbers>

namespace rc3d::agent {
std::string_view to_string(ActiveMotion motion) {
  switch (motion) {
    case ActiveMotion::kWalk: return "walk";
    case ActiveMotion::kFall: return "fall";
    case ActiveMotion::kLying: return "lying";
    case ActiveMotion::kGetUpFront: return "get_up_front";
    case ActiveMotion::kGetUpBack: return "get_up_back";
    case ActiveMotion::kRollOver: return "roll_over";
    case ActiveMotion::kKickStop: return "kick_stop";
    case ActiveMotion::kKick: return "kick";
  }
  return "?";
}

MotionSelector::MotionSelector(std::unique_ptr<Motion> walk, nao::RobotType type,
                               const Params& params)
    : MotionSelector(std::move(walk), type, params,
                     params.get_up_shape.value_or(get_up_front_params(type)),
                     params.get_up_shape.value_or(get_up_params(type))) {}

MotionSelector::MotionSelector(std::unique_ptr<Motion> walk, nao::RobotType type,
                               const Params& params, const GetUpParams& front,
                               const GetUpParams& back)
    : walk_(std::move(walk)),
      params_(params),
      fall_front_("fall front", fall_front_keyframes(type), type),
      fall_back_("fall back", fall_back_keyframes(type), type),
      lying_("lying", lying_keyframes(type), type),
      get_up_front_("get up from the front", shaped_get_up_front(type, front), type),
      get_up_back_("get up from the back", shaped_get_up_back(type, back), type),
      roll_over_("roll over", roll_over_keyframes(type), type),
      type_(type),
      settle_min_s_(back.settle_min_s) {}

std::string MotionSelector::name() const {
  return walk_->name() + "; get up from the front and back, kicks (keyframes)";
}

void MotionSelector::reset() {
  walk_->reset();
  state_ = ActiveMotion::kWalk;
  in_state_s_ = tilted_s_ = 0.0;
  get_ups_ = failed_get_ups_ = 0;
  kick_request_.reset();
  kick_.reset();
  kicks_ = dropped_kicks_ = 0;
  odometry_base_ = odometry_ = Pose2{};
}

KeyframeMotion& MotionSelector::keyframes(ActiveMotion m) {
  switch (m) {
    case ActiveMotion::kGetUpFront: return get_up_front_;
    case ActiveMotion::kGetUpBack: return get_up_back_;
    case ActiveMotion::kRollOver: return roll_over_;
    case ActiveMotion::kLying: return lying_;
    case ActiveMotion::kFall:
      return fall_direction_ == scenario::FallDirection::kBack ? fall_back_ : fall_front_;
    case ActiveMotion::kKick:
      if (kick_) return *kick_;
      break;
    case ActiveMotion::kWalk:
    case ActiveMotion::kKickStop: break;
  }
  return lying_;  // never asked for the walk
}

void MotionSelector::enter(ActiveMotion next) {
  if (next == ActiveMotion::kWalk) {
    walk_->reset();
    odometry_base_ = odometry_;
  }
  if (next == ActiveMotion::kLying) acc_sum_.setZero();
  if (!walk_drives(next)) keyframes(next).reset();
  if (next != ActiveMotion::kKickStop) kick_request_.reset();
  state_ = next;
  in_state_s_ = tilted_s_ = stand_s_ = double_support_s_ = 0.0;
}

Eigen::Vector3d MotionSelector::up_torso() const {
  const double n = acc_sum_.norm();
  return n > 1e-9 ? Eigen::Vector3d(acc_sum_ / n) : Eigen::Vector3d(0, 0, 1);
}

MotionOutput MotionSelector::walk_cycle(const MotionInput& in, double dt_s) {
  MotionOutput out = walk_->update(in, dt_s);
  if (out.odometry) odometry_ = place_odometry(odometry_base_, *out.odometry);
  return out;
}

void MotionSelector::lying_cycle(const WorldState& w) {
  if (w.acc_mps2.allFinite()) acc_sum_ += w.acc_mps2;
  const bool still = w.gyro_radps.norm() < params_.still_gyro_radps;
  if (!((in_state_s_ >= settle_min_s_ && still) || in_state_s_ >= params_.settle_max_s))
    return;
  const Eigen::Vector3d up = up_torso();
  if (up.z() > params_.upright_cos) {
    enter(ActiveMotion::kWalk);  // not down after all
  } else if (up.y() < -params_.side_down_cos) {
    enter(ActiveMotion::kGetUpFront);  // forward axis down: face down
  } else if (up.y() > params_.side_down_cos) {
    enter(ActiveMotion::kGetUpBack);
  } else {
    enter(ActiveMotion::kRollOver);
  }
}

void MotionSelector::get_up_cycle(const WorldState& w, double dt_s) {
  if (!keyframes(state_).finished()) return;
  stand_s_ += dt_s;
  const bool upright = std::cos(w.trunk.tilt_rad) > params_.upright_cos;
  const bool settled = w.trunk.tilt_rad < params_.stand_tilt_rad &&
                       w.gyro_radps.norm() < params_.still_gyro_radps;
  if (upright && !settled && stand_s_ < params_.stand_wait_max_s) return;  // hold the stand
  ++(upright ? get_ups_ : failed_get_ups_);
  enter(upright ? ActiveMotion::kWalk : ActiveMotion::kLying);
}

void MotionSelector::transition(const MotionInput& in, double dt_s) {
  const WorldState& w = *in.world;
  switch (state_) {
    case ActiveMotion::kWalk:
    case ActiveMotion::kKickStop:
      tilted_s_ = w.trunk.tilt_rad > params_.fell_tilt_rad ? tilted_s_ + dt_s : 0.0;
      if (in.fall_request) {
        fall_direction_ = *in.fall_request;
        enter(ActiveMotion::kFall);
      } else if (w.fall.fell_now || tilted_s_ >= params_.fell_confirm_s) {
        enter(ActiveMotion::kLying);
      } else if (in.kick) {
        take_kick_request(*in.kick);
      }
      break;
    case ActiveMotion::kKick:
      tilted_s_ = w.trunk.tilt_rad > params_.fell_tilt_rad ? tilted_s_ + dt_s : 0.0;
      kick_cycle(w);
      break;
    case ActiveMotion::kFall:
      if (w.fall.state == FallDetector::State::kFallen || in_state_s_ >= params_.fall_timeout_s)
        enter(ActiveMotion::kLying);
      break;
    case ActiveMotion::kLying:
      lying_cycle(w);
      break;
    case ActiveMotion::kGetUpFront:
    case ActiveMotion::kGetUpBack:
      get_up_cycle(w, dt_s);
      break;
    case ActiveMotion::kRollOver:
      if (roll_over_.finished()) enter(ActiveMotion::kLying);
      break;
  }
}

void MotionSelector::take_kick_request(const KickRequest& request) {
  kick_request_ = request;
  if (state_ == ActiveMotion::kWalk) {
    state_ = ActiveMotion::kKickStop;  // the walk keeps running (no reset) and stops
    in_state_s_ = double_support_s_ = 0.0;
  }
}

void MotionSelector::kick_stop_cycle(const MotionOutput& walk_out, double dt_s) {
  double_support_s_ = walk_out.debug.support == 0 ? double_support_s_ + dt_s : 0.0;
  if (double_support_s_ >= params_.kick_stand_s - 1e-9) {
    const KickRequest& r = *kick_request_;
    const KickShape shape = params_.kick_params.value_or(kick_params_for(type_, r));
    kick_.emplace("kick", kick_keyframes(type_, r.foot, shape), type_);
    enter(ActiveMotion::kKick);
  } else if (in_state_s_ >= params_.kick_stop_max_s) {
    ++dropped_kicks_;
    kick_request_.reset();
    state_ = ActiveMotion::kWalk;  // still walking: no reset
  }
}

void MotionSelector::kick_cycle(const WorldState& w) {
  if (w.fall.fell_now || tilted_s_ >= params_.fell_confirm_s) {
    enter(ActiveMotion::kLying);
    return;
  }
  if (!kick_->finished()) return;
  const bool upright = std::cos(w.trunk.tilt_rad) > params_.upright_cos;
  if (upright) ++kicks_;
  enter(upright ? ActiveMotion::kWalk : ActiveMotion::kLying);
}

MotionOutput MotionSelector::update(const MotionInput& in, double dt_s) {
  MotionOutput out;
  if (in.world == nullptr || !(std::isfinite(dt_s) && dt_s > 0.0 && dt_s <= 1.0)) {
    out.active = state_;
    return out;
  }
  in_state_s_ += dt_s;
  transition(in, dt_s);
  if (state_ == ActiveMotion::kWalk) {
    out = walk_cycle(in, dt_s);
  } else if (state_ == ActiveMotion::kKickStop) {
    MotionInput stop = in;
    stop.command = {};
    out = walk_cycle(stop, dt_s);
    out.active = state_;
    kick_stop_cycle(out, dt_s);  // may start the kick for the next cycle
    return out;
  } else {
    out = keyframes(state_).update(in, dt_s);
    out.odometry = odometry_;
  }
  out.active = state_;
  return out;
}

}  // namespace rc3d::agent
