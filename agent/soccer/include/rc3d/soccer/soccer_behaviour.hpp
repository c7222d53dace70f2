#pragma once
// One soccer player's decision each cycle (agent::Behaviour): the ball model, the
// players seen and the radio bring the world up to date; the play mode says the
// situation (play_modes.hpp); the roles say who goes for the ball; the skills turn
// that into a walk command; and the player says its part on its radio slot.

#include <string>

#include "rc3d/agent/behaviour.hpp"
#include "rc3d/soccer/ball_model.hpp"
#include "rc3d/soccer/field_players.hpp"
#include "rc3d/soccer/formation.hpp"
#include "rc3d/soccer/foul_avoidance.hpp"
#include "rc3d/soccer/play_modes.hpp"
#include "rc3d/soccer/roles.hpp"
#include "rc3d/soccer/skills/dribble.hpp"
#include "rc3d/soccer/skills/go_to_pose.hpp"
#include "rc3d/soccer/skills/goalie.hpp"
#include "rc3d/soccer/skills/shoot.hpp"
#include "rc3d/soccer/team_state.hpp"

namespace rc3d::soccer {

class SoccerBehaviour final : public agent::Behaviour {
 public:
  struct Params {
    BallModel::Params ball;
    TeamState::Params team;
    RoleAssigner::Params roles;
    skills::Dribble::Params dribble;
    skills::GoToParams go_to;
    skills::GoalieParams goalie;
    int team_size = formation::kPlayers;  ///< the radio's slots
    double keep_away_m = 2.3;     ///< from the ball at their set pieces (the rule: 2 m)
    double ball_lost_s = 4.0;     ///< no sighting this long (own or heard): look for it
    double search_turn_radps = 1.0;
    Vec2 kick_off_target_m = formation::kKickOffTarget_m;
    double kick_off_circle_m = 2.2;  ///< the ball beyond this from the centre: free play
    /// The supporter stands this far behind the ball (toward the own goal) and aside.
    double support_back_m = 1.8, support_side_m = 1.0;
    /// Time constant of the walk command's low-pass: the skills react to a noisy
    /// pose and ball, and a walk command that jitters from cycle to cycle falls.
    double command_smoothing_s = 0.25;
    /// Not charging: slow down near an opponent in the way (foul_avoidance.hpp),
    /// an opponent seen within opponent_memory_s.
    ChargingParams charging;
    double opponent_memory_s = 1.5;
    /// Shooting: when and how the on-ball player kicks at the goal.
    skills::ShootParams shoot;
    /// Our kick-off and set pieces: the taker kicks once, lined up within
    /// set_piece_aim_rad of the target, the precise line-up within
    /// set_piece_precise_within_m of the ball; a line-up over set_piece_line_up_max_s
    /// kicks within set_piece_late_looseness times the spot tolerance and the aim,
    /// one over set_piece_dribble_after_s dribbles instead (the referee drops the
    /// ball at 15 s). Then it leaves the ball to the others until another player
    /// came within other_at_ball_m of it, or for at most taker_yield_max_s.
    double set_piece_aim_rad = 0.15;
    skills::ApproachParams set_piece_approach;  ///< the taker's walk to the ball
    double set_piece_precise_within_m = 0.45;
    double set_piece_line_up_max_s = 8.0;
    double set_piece_late_looseness = 2.5;
    double set_piece_dribble_after_s = 13.0;
    double other_at_ball_m = 0.35;
    double taker_yield_max_s = 12.0;
    double kick_off_back_m = 0.06;  ///< the taker's beam behind its kick's place

    /// The defaults with the kick's spot of robot `type`.
    static Params for_type(nao::RobotType type) {
      Params p;
      p.shoot.right_spot_robot_m = skills::ShootParams::right_spot_of(type);
      return p;
    }
  };

  SoccerBehaviour(std::string team, int unum, const Params& params);
  SoccerBehaviour(std::string team, int unum) : SoccerBehaviour(std::move(team), unum, Params{}) {}

  bool plays_match() const override { return true; }
  Pose2 start_pose() const override { return kick_off_beam(true); }
  agent::BehaviourOutput update(const agent::BehaviourInput& input, double dt_s) override;
  void reset() override;
  std::string progress() const override;

  const BallModel::Output& ball() const { return ball_.output(); }
  const TeamState& team() const { return team_; }
  const FieldPlayers& players() const { return players_; }
  Role role() const { return role_; }
  /// The walk command of the last update (after the low-pass).
  const nao::WalkCommand& walk() const { return smoothed_; }
  Situation situation() const { return situation_; }
  /// Cycles in which the walk was slowed so as not to charge an opponent.
  long charging_slowdowns() const { return charging_slowdowns_; }
  /// Kicks asked for.
  long kicks() const { return kicks_; }
  /// The dribble pushes the ball (false: lining up behind it, or not dribbling).
  bool dribbling() const { return dribble_.dribbling(); }

 private:
  void perceive(const agent::BehaviourInput& in, double t_s);
  /// One cycle's motion request.
  struct Act {
    nao::WalkCommand walk;
    std::optional<agent::KickRequest> kick;
  };
  Act play(const Pose2& pose, double t_s, bool their_set_piece);
  /// The on-ball player in our play: dribble toward the goal, or line up and shoot.
  Act on_ball(const Pose2& pose, const Vec2& ball, double t_s);
  /// Where to beam for a kick-off (the taker lined up for its kick if it is ours).
  Pose2 kick_off_beam(bool our_kick_off) const;
  /// The taker of our kick-off or set piece: line up and kick toward `target`.
  Act take_kick(const Pose2& pose, const Vec2& ball, const Vec2& target, double t_s);
  /// Ends the taker's wait once another player is at the ball.
  void update_yield(double t_s);
  /// Not to be given the ball: down, or a taker that must not touch it again yet
  /// (the radio's fallen flag carries both: teammates then pass it over).
  bool unavailable() const { return fallen_ || taken_at_s_.has_value(); }
  nao::WalkCommand play_role(const Pose2& pose, const Vec2& ball, bool their_set_piece);
  RoleAssigner::Output assign_roles(const Pose2& pose, const Vec2& ball, double t_s) const;
  /// `target` moved out of the keep-away circle round the ball.
  Vec2 keep_away(const Vec2& target, const Vec2& ball) const;
  std::optional<std::string> radio_message(const Pose2& pose, double t_s) const;

  std::string team_name_;
  int unum_;
  Params params_;
  BallModel ball_;
  FieldPlayers players_;
  TeamState team_;
  skills::Dribble dribble_;
  Role role_ = Role::kFormation;
  Situation situation_ = Situation::kStop;
  parser::PlayMode last_mode_ = parser::PlayMode::kUnknown;
  bool beamed_in_mode_ = false;
  bool kick_off_restricted_ = false;  ///< our kick-off's ball has not left the circle yet
  bool fallen_ = false;
  nao::WalkCommand smoothed_;  ///< the walk command sent last cycle
  long charging_slowdowns_ = 0;  ///< cycles slowed so as not to charge
  long kicks_ = 0;               ///< kicks asked for
  std::optional<double> lining_up_since_s_;  ///< lining up a shot since then
  agent::KickFoot shot_foot_ = agent::KickFoot::kRight;  ///< ... with this foot
  double shoot_retry_at_s_ = -1e9;
  std::optional<double> set_piece_since_s_;  ///< lining up our set piece's kick since then
  std::optional<double> taken_at_s_;  ///< we took a set piece's kick then, and yield the ball  ///< a line-up that took too long: dribble until then
};

}  // namespace rc3d::soccer
