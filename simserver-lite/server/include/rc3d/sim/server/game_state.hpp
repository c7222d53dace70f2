#pragma once
// Referee side of simserver-lite: play modes, teams and the init rules, default
// places, the beam rule, the game clock and the automatic transitions we need.
// Pure logic (no sockets, no physics); section numbers refer to protocol.md.

#include <Eigen/Core>

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/world.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/world.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace rc3d::sim::server {

/// Play modes: the parser's enum, in the monitor header's index order (§9.1).
using PlayMode = parser::PlayMode;
/// A team side: the World's enum (kNone = not (yet) in a team).
using Team = TeamSide;

/// "left" / "right" / "none" as in GS (§5.3).
std::string_view team_wire_name(Team team);
/// Trainer spelling: exactly "Left" or "Right" (§10.4).
std::optional<Team> team_from_trainer(std::string_view name);
/// The parser's side of a team (precondition: team != kNone).
parser::TeamSide to_parser_side(Team team);

/// Referee constants of naosoccersim.rb (§8) that the World does not need (the
/// field, ball and placement numbers live in rc3d/nao/world.hpp).
struct RefereeRules {
  static constexpr double kFreeKickMoveDist_m = 2.5;
  static constexpr double kBeamNoiseXY_m = 0.05;
  static constexpr double kBeamNoiseAngle_deg = 10.0;
  static constexpr double kHalfTime_s = 300.0;
  static constexpr double kGoalPauseTime_s = 3.0;
  static constexpr double kDropBallTime_s = 15.0;
  static constexpr double kSelfCollisionFrozenTime_s = 1.0;  ///< SelfCollisionJointFrozenTime
  static constexpr double kSelfCollisionThawTime_s = 2.0;    ///< SelfCollisionJointThawTime
  static constexpr int kMaxPlayers = 11;
  static constexpr int kMaxRobotTypeCount = 7;
  static constexpr int kMaxSumTwoRobotTypes = 9;
  static constexpr int kMinRobotTypesCount = 3;
};

/// A robot's place on the field: torso centre and heading in the World's yaw
/// convention (direction of the robot's forward axis, torso +y, radians from world
/// +x, counter-clockwise).
struct FieldPose {
  Eigen::Vector3d p_world_m{0, 0, 0};
  double heading_rad = 0.0;
};

/// Team names, uniform numbers and robot types of every initialised player, with
/// the init rules of §3.
class TeamRegistry {
 public:
  struct InitResult {
    Team team = Team::kNone;  ///< kNone = rejected
    int unum = 0;
    FieldPose place;    ///< default init place (§3); (0,0,10) when rejected
    std::string error;  ///< reason when rejected
  };

  /// Applies (init (unum n)(teamname name)) for a robot of `type`. unum 0 picks the
  /// smallest free number. Rejections: a third team name, numbers outside 0-11
  /// (upstream has no check but its arrays hold 0-11), a taken number, a full team,
  /// the heterogeneous-type quota.
  InitResult try_init(int unum, std::string_view team_name, nao::RobotType type);

  /// Frees a player's number (disconnect or trainer kill). The team name stays.
  void release(Team team, int unum);

  /// "" if the side has no name yet.
  const std::string& name(Team team) const;
  /// The side a name plays on, kNone if the name is not registered.
  Team side_of(std::string_view team_name) const;
  bool occupied(Team team, int unum) const;
  int player_count(Team team) const;

  /// The quota check alone: may a robot of `type` join `team` now? Reason if not.
  std::optional<std::string> type_quota_violation(Team team, nao::RobotType type) const;

 private:
  static std::size_t side_index(Team team) { return team == Team::kRight ? 1 : 0; }
  FieldPose next_init_place(Team team);

  std::array<std::string, 2> names_{};
  std::array<bool, 2> named_{false, false};
  /// members_[side][unum] = robot type of that player (index 0 unused).
  std::array<std::array<std::optional<nao::RobotType>, 12>, 2> members_{};
  /// Next default place per side (upstream GameStateAspect::RequestInitPosition).
  std::array<Eigen::Vector2d, 2> next_place_{
      Eigen::Vector2d(nao::Placement::kInitX_m, nao::Placement::kInitFirstY_m),
      Eigen::Vector2d(-nao::Placement::kInitX_m, nao::Placement::kInitFirstY_m)};
};

/// The beam effector's arguments, own-team frame (§6.2).
struct BeamRequest {
  double x_m = 0;
  double y_m = 0;
  double rot_deg = 0;
};

/// Result of beam_target: the torso place, or why the beam is ignored.
struct BeamResult {
  std::optional<FieldPose> place;
  std::string error;
};

/// True in the play modes where beam is allowed: BeforeKickOff, Goal_Left, Goal_Right.
bool beam_allowed(PlayMode mode);

/// Where (beam x y rot) puts a robot of `team` (§6.2): adds `unit_noise` (each
/// component in [-1, 1], scaled by 0.05 m / 0.05 m / 10 deg; zeros when noise is
/// off), clamps x to [-15, 0] and y to [-10, 10] in the own-team frame, converts to
/// the world frame (x and y negated and heading + pi for the right team), z = 0.4.
/// Rejects non-finite values, a robot without a team and play modes that forbid it.
BeamResult beam_target(Team team, PlayMode mode, const BeamRequest& request,
                       const std::array<double, 3>& unit_noise);

/// Game clock, play mode, score and half, with the automatic transitions of §9.2
/// that simserver-lite implements: the clock runs in every mode except
/// BeforeKickOff and GameOver; KickOff_X -> PlayOn on the first ball touch or after
/// 15 s (then a drop ball); PlayOn -> Goal_X when the ball is inside a goal (derived
/// box test of §9.2), Goal_X -> KickOff of the conceding team after 3 s with the ball
/// put back on the centre spot; half time at 300 s (-> BeforeKickOff, half 2) and
/// GameOver at 600 s. Not implemented: kick-in, corner, goal kick, free kicks,
/// fouls, pass mode, player clearing during kick-off.
class GameControl {
 public:
  /// What the cycle must do to the world after update().
  struct Output {
    std::optional<Eigen::Vector3d> place_ball_m;  ///< teleport the ball here, at rest
  };

  /// One cycle of dt_s. `p_ball_m` = ball centre in the world; `ball_touched` =
  /// some robot touched the ball this cycle.
  Output update(double dt_s, const Eigen::Vector3d& p_ball_m, bool ball_touched);

  /// Trainer (playMode X) and (kickOff side): set the mode and restart its timer.
  void set_play_mode(PlayMode mode);
  /// (kickOff Left|Right|None) (§10.4). For None, the first None of a half uses the
  /// stored next-half team (Left first, then Right) and later ones use `coin_toss`
  /// (the caller's random draw, kLeft or kRight).
  void kick_off(Team team, Team coin_toss);
  void set_time(double game_time_s) { game_time_s_ = game_time_s; }
  void set_score(int left, int right) {
    score_left_ = left;
    score_right_ = right;
  }

  PlayMode play_mode() const { return mode_; }
  /// GameStateAspect's paused flag, which gates the fouls and the self-collision rule:
  /// set at the start and in every BeforeKickOff cycle, cleared by a cycle of kick-off,
  /// kick-in, free kick, goal kick, corner kick or pass mode. A trainer's (playMode
  /// PlayOn) straight from BeforeKickOff leaves it set, as upstream.
  bool paused() const { return paused_; }
  double game_time_s() const { return game_time_s_; }
  int score_left() const { return score_left_; }
  int score_right() const { return score_right_; }
  int half() const { return half_; }
  /// Seconds since the current play mode was entered.
  double mode_time_s() const { return mode_time_s_; }

 private:
  void update_paused();

  PlayMode mode_ = PlayMode::kBeforeKickOff;
  bool paused_ = true;
  double game_time_s_ = 0.0;
  double mode_time_s_ = 0.0;
  int score_left_ = 0;
  int score_right_ = 0;
  int half_ = 1;
  Team next_half_kick_off_ = Team::kLeft;
  bool none_kick_off_used_this_half_ = false;
};

/// The self-collision rule of nao-model.md §6.4 for one robot, as SoccerRuleAspect keeps
/// it (AnalyseSelfCollisionFouls, UpdateSelfCollisions): the effectors named by a
/// colliding box are disabled, a disabled hinge effector turns every command into 0 (the
/// joint keeps its motor velocity until the next command), and a joint can be frozen
/// again only once 3 s have passed. Times are game seconds (GameStateAspect::GetTime).
class JointFreeze {
 public:
  /// A collision names `joint` at `now_s`: frozen unless it was frozen in the last
  /// kFrozen + kThaw seconds. True if it was (newly) frozen.
  bool freeze(nao::JointId joint, double now_s) {
    const auto j = static_cast<std::size_t>(nao::index(joint));
    if (last_frozen_s_[j] && !(now_s - *last_frozen_s_[j] > kRefreezeAfter_s)) return false;
    last_frozen_s_[j] = now_s;
    disabled_[j] = true;
    return true;
  }
  /// After the cycle's collision checks: joints frozen kFrozen ago thaw, and joints
  /// frozen kFrozen + kThaw ago may be frozen again from the next cycle.
  void update(double now_s) {
    for (std::size_t j = 0; j < disabled_.size(); ++j) {
      if (!last_frozen_s_[j]) continue;
      const double since = now_s - *last_frozen_s_[j];
      if (since >= RefereeRules::kSelfCollisionFrozenTime_s) disabled_[j] = false;
      if (since >= kRefreezeAfter_s) last_frozen_s_[j].reset();
    }
  }
  /// While the game is paused (GameControl::paused): every joint thaws and is forgotten.
  void reset() {
    disabled_.fill(false);
    last_frozen_s_.fill(std::nullopt);
  }
  /// True while commands to `joint` must be replaced by 0.
  bool frozen(nao::JointId joint) const {
    return disabled_[static_cast<std::size_t>(nao::index(joint))];
  }

 private:
  static constexpr double kRefreezeAfter_s =
      RefereeRules::kSelfCollisionFrozenTime_s + RefereeRules::kSelfCollisionThawTime_s;
  std::array<bool, nao::kJointCount> disabled_{};
  std::array<std::optional<double>, nao::kJointCount> last_frozen_s_{};
};

}  // namespace rc3d::sim::server
