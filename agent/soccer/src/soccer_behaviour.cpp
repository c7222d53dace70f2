#include "rc3d/soccer/soccer_behaviour.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

#include "rc3d/soccer/foul_avoidance.hpp"
#include "rc3d/soccer/radio.hpp"

namespace rc3d::soccer {

SoccerBehaviour::SoccerBehaviour(std::string team, int unum, const Params& params)
    : team_name_(std::move(team)),
      unum_(unum),
      params_(params),
      ball_(params.ball),
      team_(params.team),
      dribble_(params.dribble) {}

void SoccerBehaviour::reset() {
  ball_.reset();
  players_.reset();
  team_.reset();
  dribble_.reset();
  role_ = Role::kFormation;
  situation_ = Situation::kStop;
  last_mode_ = parser::PlayMode::kUnknown;
  beamed_in_mode_ = kick_off_restricted_ = fallen_ = false;
  charging_slowdowns_ = kicks_ = 0;
  lining_up_since_s_.reset();
  shoot_retry_at_s_ = -1e9;
  set_piece_since_s_.reset();
  taken_at_s_.reset();
}

void SoccerBehaviour::perceive(const agent::BehaviourInput& in, double t_s) {
  team_.hear(in.hear, team_name_, unum_, t_s);
  BallModel::Input b;
  b.t_s = t_s;
  b.pose = in.pose;
  if (in.localizer) b.pose_covariance = in.localizer->covariance;
  // The camera's pose means little while falling, lying or getting up.
  const bool upright = !in.fallen && in.active_motion == agent::ActiveMotion::kWalk;
  const auto& seen_ball =
      in.vision ? in.vision->landmarks[static_cast<std::size_t>(parser::Landmark::kBall)]
                : std::nullopt;
  if (upright && seen_ball) {
    const Eigen::Vector3d p = in.camera.level_point(*seen_ball);
    b.seen_robot_m = Vec2(p.x(), p.y());
  }
  if (const auto heard = team_.heard_ball()) {
    b.heard_field_m = heard->first;
    b.heard_seen_at_s = heard->second;
  }
  ball_.update(b);
  if (upright && in.vision && in.pose)
    players_.update(players_seen(*in.vision, in.camera, *in.pose, team_name_, unum_), t_s);
}

agent::BehaviourOutput SoccerBehaviour::update(const agent::BehaviourInput& in, double /*dt_s*/) {
  agent::BehaviourOutput out;
  const agent::WorldState& w = *in.world;
  const double t_s = w.server_time_s;
  if (w.game.unum) unum_ = *w.game.unum;
  const parser::TeamSide side = w.game.side.value_or(parser::TeamSide::kLeft);
  const parser::PlayMode mode = w.game.play_mode;
  if (mode != last_mode_) {
    beamed_in_mode_ = false;
    dribble_.reset();
    if (soccer::situation(mode, side) == Situation::kOurKickOff) kick_off_restricted_ = true;
    // A new stoppage starts a new kick (PlayOn is what our own kick started).
    if (mode != parser::PlayMode::kPlayOn) {
      taken_at_s_.reset();
      set_piece_since_s_.reset();
    }
    last_mode_ = mode;
  }
  situation_ = soccer::situation(mode, side);
  fallen_ = in.fallen;
  perceive(in, t_s);
  update_yield(t_s);
  const bool can_walk = !in.fallen && in.active_motion == agent::ActiveMotion::kWalk && in.pose;
  if (kick_off_restricted_ &&
      (ball_.output().position_m.norm() > params_.kick_off_circle_m ||
       (situation_ != Situation::kOurKickOff && situation_ != Situation::kPlayOn)))
    kick_off_restricted_ = false;
  switch (situation_) {
    case Situation::kBeamAndWait:
      if (in.beam_allowed && !beamed_in_mode_) {
        const bool ours = mode == parser::PlayMode::kBeforeKickOff || !we_scored(mode, side);
        out.beam = kick_off_beam(ours);
        beamed_in_mode_ = true;
        ball_.reset();
      }
      role_ = unum_ == params_.roles.goalie_unum ? Role::kGoalie : Role::kFormation;
      break;
    case Situation::kStop:
    case Situation::kTheirKickOff:
      break;
    case Situation::kOurKickOff:
      if (can_walk && unum_ == formation::kKickOffTaker && ball_.output().known) {
        role_ = Role::kOnBall;
        const Act act = take_kick(*in.pose, ball_.output().position_m, params_.kick_off_target_m, t_s);
        out.walk = act.walk;
        out.kick = act.kick;
      }
      break;
    case Situation::kOurSetPiece:
    case Situation::kPlayOn:
    case Situation::kTheirSetPiece:
      if (can_walk) {
        const Act act = play(*in.pose, t_s, situation_ == Situation::kTheirSetPiece);
        out.walk = act.walk;
        out.kick = act.kick;
      }
      break;
  }
  if (out.walk.is_zero() || !can_walk) {
    smoothed_ = out.walk;  // stopping (or down) is not smoothed
  } else {
    const double a = std::clamp(0.02 / std::max(params_.command_smoothing_s, 0.02), 0.0, 1.0);
    smoothed_.vx_mps += a * (out.walk.vx_mps - smoothed_.vx_mps);
    smoothed_.vy_mps += a * (out.walk.vy_mps - smoothed_.vy_mps);
    smoothed_.omega_radps += a * (out.walk.omega_radps - smoothed_.omega_radps);
    out.walk = smoothed_;
  }
  if (can_walk && !out.walk.is_zero()) {
    const std::vector<Vec2> opponents = players_.recent_opponents(t_s, params_.opponent_memory_s);
    const ChargingCheck c =
        avoid_charging(out.walk, *in.pose, opponents, ball_.output().position_m, params_.charging);
    if (c.slowed) ++charging_slowdowns_;
    out.walk = smoothed_ = c.walk;
  }
  if (in.pose && radio::my_turn(t_s, unum_, params_.team_size))
    out.say = radio_message(*in.pose, t_s);
  return out;
}

SoccerBehaviour::Act SoccerBehaviour::play(const Pose2& pose, double t_s, bool their_set_piece) {
  const BallModel::Output& b = ball_.output();
  if (!b.known || b.age_s > params_.ball_lost_s) {
    // Lost: turn on the spot (the head scan sweeps the rest).
    role_ = unum_ == params_.roles.goalie_unum ? Role::kGoalie : Role::kFormation;
    Act a;
    a.walk.omega_radps = params_.search_turn_radps;
    return a;
  }
  const RoleAssigner::Output roles = assign_roles(pose, b.position_m, t_s);
  role_ = RoleAssigner::role_of(unum_, roles, params_.roles);
  if (role_ != Role::kOnBall) lining_up_since_s_.reset();
  if (role_ == Role::kOnBall && situation_ == Situation::kOurSetPiece)
    return take_kick(pose, b.position_m, kTheirGoal_m, t_s);
  if (role_ == Role::kOnBall && !their_set_piece) return on_ball(pose, b.position_m, t_s);
  return {play_role(pose, b.position_m, their_set_piece), std::nullopt};
}

SoccerBehaviour::Act SoccerBehaviour::on_ball(const Pose2& pose, const Vec2& ball, double t_s) {
  if (kick_off_restricted_) return {dribble_.update(pose, ball, params_.kick_off_target_m).walk, {}};
  const std::vector<Vec2> opponents = players_.recent_opponents(t_s, params_.opponent_memory_s);
  const skills::ShootParams& sp = params_.shoot;
  const skills::ShotCheck shot = skills::check_shot(pose, ball, kTheirGoal_m, opponents, sp);
  // Line up for a shot from behind the ball only (a dribble that pushes it, or a
  // line-up under way), and for a limited time: a walk that cannot settle on the
  // spot dribbles on instead.
  const bool behind = dribble_.dribbling() || lining_up_since_s_.has_value();
  if (!shot.worth_it() || !behind || t_s < shoot_retry_at_s_) {
    lining_up_since_s_.reset();
    return {dribble_.update(pose, ball, kTheirGoal_m).walk, {}};
  }
  if (!lining_up_since_s_) {
    lining_up_since_s_ = t_s;
    shot_foot_ = shot.foot;
  }
  if (t_s - *lining_up_since_s_ > sp.line_up_max_s) {
    lining_up_since_s_.reset();
    shoot_retry_at_s_ = t_s + sp.retry_after_s;
    return {dribble_.update(pose, ball, kTheirGoal_m).walk, {}};
  }
  if (skills::on_kick_spot(to_robot(pose, ball), shot_foot_, sp) && shot.aimed) {
    ++kicks_;
    lining_up_since_s_.reset();
    dribble_.reset();
    return {nao::WalkCommand{}, agent::KickRequest{shot_foot_, std::nullopt, 0.0}};
  }
  return {skills::go_to_pose(pose, skills::shot_pose(ball, kTheirGoal_m, shot_foot_, sp), sp.go_to), {}};
}

nao::WalkCommand SoccerBehaviour::play_role(const Pose2& pose, const Vec2& ball,
                                            bool their_set_piece) {
  const auto face_ball = [&ball](const Vec2& p) { return Pose2{p.x(), p.y(), bearing(p, ball)}; };
  const auto go = [&](Vec2 p) {
    if (their_set_piece) p = keep_away(p, ball);
    return skills::go_to_pose(pose, face_ball(p), params_.go_to);
  };
  switch (role_) {
    case Role::kGoalie: {
      if (!their_set_piece && skills::goalie_clears(ball, params_.goalie)) {
        const Vec2 clear_to(ball.x() + 5.0, ball.y() >= 0.0 ? 6.0 : -6.0);
        return dribble_.update(pose, ball, clear_to).walk;
      }
      const Pose2 g = skills::goalie_pose(ball, params_.goalie);
      return skills::go_to_pose(pose, g, params_.go_to);
    }
    case Role::kOnBall: {
      // Their set piece (our own play is on_ball()). Block: stand on the ball's line
      // to the own goal, outside the keep-away circle.
      const Vec2 u = (kOwnGoal_m - ball).normalized();
      return go(ball + u * params_.keep_away_m);
    }
    case Role::kSupporter: {
      const double side = ball.y() > 0.0 ? -1.0 : 1.0;
      Vec2 p = ball + Vec2(-params_.support_back_m, side * params_.support_side_m);
      p.x() = std::max(p.x(), -Field::kHalfLength_m + Field::kPenaltyDepth_m + 0.6);
      return go(p);
    }
    case Role::kFormation: return go(formation::shifted(unum_, ball));
  }
  return {};
}

Pose2 SoccerBehaviour::kick_off_beam(bool our_kick_off) const {
  if (!our_kick_off || unum_ != formation::kKickOffTaker)
    return formation::kick_off_beam(unum_, our_kick_off);
  // Lined up for the kick, kick_off_back_m farther back: a taker whose body reaches
  // into their half would be moved 2.5 m back (the kick-off clearing, docs/referee.md
  // §3.2; it happened to a taker lined up at the ball), so it steps up to the spot.
  Pose2 p = skills::shot_pose(Vec2::Zero(), params_.kick_off_target_m, agent::KickFoot::kRight,
                              params_.shoot);
  p.x_m -= params_.kick_off_back_m * std::cos(p.yaw_rad);
  p.y_m -= params_.kick_off_back_m * std::sin(p.yaw_rad);
  return p;
}

SoccerBehaviour::Act SoccerBehaviour::take_kick(const Pose2& pose, const Vec2& ball,
                                                const Vec2& target, double t_s) {
  // The taker of a kick-off or a set piece may touch the ball once (docs/referee.md
  // §4.1: a second touch before anyone else's is a free kick for them). So it lines
  // up and kicks. A line-up that does not settle in time kicks from a looser spot
  // and aim (a shorter or wider kick, still one touch); only one that still has
  // not kicked falls back to a dribble (a second touch unless someone else comes).
  if (!set_piece_since_s_) set_piece_since_s_ = t_s;
  const double lining_up_s = t_s - *set_piece_since_s_;
  if (lining_up_s > params_.set_piece_dribble_after_s)
    return {dribble_.update(pose, ball, target).walk, {}};
  const bool late = lining_up_s > params_.set_piece_line_up_max_s;
  skills::ShootParams sp = params_.shoot;
  if (late) sp.spot_tolerance_m *= params_.set_piece_late_looseness;
  const double aim_rad = params_.set_piece_aim_rad * (late ? params_.set_piece_late_looseness : 1.0);
  const Vec2 b = to_robot(pose, ball);
  const agent::KickFoot foot = skills::foot_for(b);
  const bool on_spot = skills::on_kick_spot(b, foot, sp);
  const bool aimed = std::abs(wrap_angle(pose.yaw_rad - bearing(ball, target))) <= aim_rad;
  // Far from the ball: the approach (round it, behind it); near: the precise line-up.
  const skills::ApproachOutput a =
      skills::approach_ball(pose, ball, target, params_.set_piece_approach);
  if (!a.aligned && (ball - position(pose)).norm() > params_.set_piece_precise_within_m)
    return {a.walk, {}};
  if (on_spot && aimed) {
    ++kicks_;
    taken_at_s_ = t_s;
    set_piece_since_s_.reset();
    return {nao::WalkCommand{}, agent::KickRequest{foot, std::nullopt, 0.0}};
  }
  return {skills::go_to_pose(pose, skills::shot_pose(ball, target, foot, sp), sp.go_to), {}};
}

void SoccerBehaviour::update_yield(double t_s) {
  if (!taken_at_s_) return;
  const Vec2 ball = ball_.output().position_m;
  bool touched = t_s - *taken_at_s_ > params_.taker_yield_max_s;
  // Someone else at the ball (a teammate by its last message, an opponent seen)
  // has touched it, or is about to: the taker may play it again.
  for (int u = 1; u <= radio::kMaxUnum && !touched; ++u)
    if (u != unum_ && team_.alive(u, t_s) &&
        (team_.mate(u).last.position_m - ball).norm() < params_.other_at_ball_m)
      touched = true;
  for (const Vec2& o : players_.recent_opponents(t_s, 0.5))
    if ((o - ball).norm() < params_.other_at_ball_m) touched = true;
  if (touched) taken_at_s_.reset();
}

RoleAssigner::Output SoccerBehaviour::assign_roles(const Pose2& pose, const Vec2& ball,
                                                   double t_s) const {
  std::array<RoleAssigner::Candidate, 12> team{};
  for (int u = 1; u <= radio::kMaxUnum; ++u) {
    if (u == unum_ || !team_.alive(u, t_s)) continue;
    const TeamMessage& m = team_.mate(u).last;
    team[static_cast<std::size_t>(u)] = {true, m.position_m, m.fallen, m.on_ball};
  }
  // A taker that must not touch the ball again is no candidate at all.
  const bool yielding = taken_at_s_.has_value();
  team[static_cast<std::size_t>(unum_)] = {!yielding, position(pose), fallen_,
                                           role_ == Role::kOnBall && !yielding};
  return RoleAssigner::assign(team, ball, params_.roles);
}

Vec2 SoccerBehaviour::keep_away(const Vec2& target, const Vec2& ball) const {
  const Vec2 d = target - ball;
  const double n = d.norm();
  if (n >= params_.keep_away_m) return target;
  const Vec2 u = n > 1e-6 ? Vec2(d / n) : Vec2((kOwnGoal_m - ball).normalized());
  return ball + u * params_.keep_away_m;
}

std::optional<std::string> SoccerBehaviour::radio_message(const Pose2& pose, double t_s) const {
  TeamMessage m;
  m.unum = unum_;
  m.position_m = position(pose);
  m.fallen = unavailable();
  m.on_ball = role_ == Role::kOnBall;
  const BallModel::Output& b = ball_.output();
  // Pass on only what was seen by this player (a heard ball would echo round the team).
  if (b.known && !b.from_teammate) {
    m.ball_m = b.position_m;
    m.ball_age_s = std::max(0.0, t_s - b.seen_at_s);
  }
  return radio::encode(m, team_name_);
}

std::string SoccerBehaviour::progress() const {
  std::ostringstream s;
  const BallModel::Output& b = ball_.output();
  s << to_string(situation_) << " " << to_string(role_) << " ball (" << std::fixed
    << std::setprecision(2) << b.position_m.x() << ", " << b.position_m.y() << ") age "
    << std::setprecision(1) << std::min(b.age_s, 99.0) << " s, heard " << team_.accepted()
    << ", slowed for opponents " << charging_slowdowns_ << " cycles, kicks " << kicks_;
  if (role_ == Role::kOnBall)
    s << (lining_up_since_s_ ? ", lining up a shot" : dribble_.dribbling() ? ", dribbling" : ", behind the ball");
  return s.str();
}

}  // namespace rc3d::soccer
