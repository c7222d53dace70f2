#pragma once
// Private to rc3d_sim_referee: the state of a Referee (the stock SoccerRuleAspect's
// members and BallStateAspect's) and the rules, one concern per file:
//   referee.cpp          the update order, the trainer commands, the velocity history
//   ball_state.cpp       BallStateAspect: last toucher, ball on the field, goal boxes
//   play_modes.cpp       the Update<Mode> rules, half time, the awards
//   ball_out.cpp         goals and the ball leaving the field
//   kick_rules.cpp       kick-off scoring ban, indirect kicks, the taker's second touch
//   clearing.cpp         clearing circles, boxes and halves, repelling, drop ball
//   safe_reposition.cpp  GetSafeReposition
//   fouls.cpp            the counters, enforceable fouls, foul records, what a foul does
//   foul_analysis.cpp    distances, standing, illegal defence: the positional fouls
//   touch_groups.cpp     touching groups
//   charging.cpp         charging
//   self_collision.cpp   frozen joints and their foul records
//   pass_mode.cpp        (pass) and pass mode
#include "pitch.hpp"
#include "rc3d/sim/referee/referee.hpp"
#include "salt.hpp"

#include <array>
#include <bitset>
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <vector>

namespace rc3d::sim::referee {

inline constexpr int kTeamSlots = 3;     ///< TI_NONE, TI_LEFT, TI_RIGHT
inline constexpr int kUnumSlots = 12;    ///< unums 0-11
inline constexpr int kVelocityHistory = 3;  ///< AVERAGE_VELOCITY_MEASUREMENTS

inline std::size_t slot(Team team) { return static_cast<std::size_t>(team); }

/// The stock's per-(unum, team) arrays of one player.
struct PlayerRecord {
  int ground = 0;        ///< unpaused cycles with the torso below 0.15 m
  int not_standing = 0;  ///< unpaused cycles with the torso below 0.25 m
  int standing = 250;    ///< unpaused cycles at or above 0.25 m (reset: 5 s)
  int inside_own_area = 0;
  int prev_inside_own_area = 0;
  int foul_time = 0;
  FoulType last_foul = FoulType::kNone;
  int time_since_ball_touch = 50;  ///< ChargingImmunityTime / 0.02
  int charging_time = 10;          ///< (int)(ChargingCollisionMinTime / 0.02)
  int time_since_moved = 50;       ///< unpaused cycles since the referee moved it
  int self_collisions = 0;
  float dist_ball = 1000.0f;  ///< distArr
  int order_ball = 1;         ///< ordArr
  float dist_goal = 1000.0f;  ///< distGArr
  int order_goal = 1;         ///< ordGArr
  std::array<salt::Vec3f, kVelocityHistory> velocities{};
  /// lastTimeJointFrozen: game time of each joint's last freeze, −1000 = none.
  std::array<float, nao::kJointCount> joint_frozen_at_s{};
};

/// The stock's per-team values.
struct TeamRecord {
  int inside_own_area = 0;        ///< numPlInsideOwnArea
  int repos_inside_own_area = 0;  ///< numPlReposInsideOwnArea
  int closest_player = 1;
  float closest_dist = 1000.0f;
  salt::Vec3f pass_mode_ball{};         ///< passModeBallPos
  bool ball_left_pass_circle = false;   ///< ballLeftPassModeCircle
  int unum_touched_since_pass = 0;      ///< playerUNumTouchedBallSincePassMode
  bool multiple_touched_since_pass = false;
};

/// AgentState's touch group: a set of robots shared by every member.
struct TouchGroup {
  std::uint64_t serial = 0;  ///< creation order: merges go into the older group
  std::set<RobotId> members;
};

/// AgentState's state that belongs to the robot, not to its (unum, team).
struct RobotRecord {
  std::shared_ptr<TouchGroup> group;
  std::shared_ptr<TouchGroup> old_group;
  /// OpponentCollisionInfoVec: per opponent unum, the mean contact point and count
  /// (recorded under left-team robots only).
  struct OpponentContact {
    int unum = 0;
    salt::Vec3f mean{};
    int count = 0;
  };
  std::vector<OpponentContact> opponent_contacts;
  std::bitset<nao::kJointCount> disabled_joints;
};

/// BallStateAspect.
struct BallState {
  std::optional<RobotId> last_toucher;  ///< mLastCollidingAgent
  float last_touch_time_s = 0.0f;
  std::vector<RobotId> touching;  ///< this step's colliding agents
  bool touched_by_left = false;
  bool touched_by_right = false;
  bool on_field = false;
  salt::Vec3f last_valid{};
  Team goal = Team::kNone;  ///< the goal the ball is in (kLeft = the goal at x < 0)
};

/// One robot of a charging pair as AnalyseChargingFouls sees it.
struct ChargingSide {
  const Agent* agent = nullptr;
  salt::Vec3f pos;                 ///< torso body
  salt::Vec3f velocity;            ///< mean of the velocity history
  float speed = 0;                 ///< of the mean velocity, horizontal
  float to_ball = 0;               ///< horizontal distance to the ball
  float heading_to_ball_deg = 0;   ///< aVB: velocity direction against the ball's
  float heading_to_other_deg = 0;  ///< aVO: against the other robot's
  bool goalie_in_area = false;
};

using PlayerTable = std::array<std::array<PlayerRecord, kTeamSlots>, kUnumSlots>;

struct Referee::Impl {
  explicit Impl(RefereeParams p);

  RefereeParams params;
  MatchState state;
  GlibcRand rand;
  BallState ball;
  PlayerTable players{};
  std::array<TeamRecord, kTeamSlots> teams{};
  std::map<RobotId, RobotRecord> robots;
  std::uint64_t next_group_serial = 1;
  std::vector<FoulRecord> fouls;

  // Derived geometry (UpdateCachedInternal).
  salt::Box2f left_half, right_half, left_area, right_area;
  float goal_ball_line_x = 0;

  // Kick state.
  salt::Vec3f free_kick_pos{};
  bool repel_players_for_kick = false;
  std::optional<RobotId> last_kick_off_taker;
  bool allow_kick_off_team_to_score = true;
  std::optional<RobotId> last_free_kick_taker;
  float last_free_kick_time_s = 0.0f;
  bool check_free_kick_taker = false;
  bool indirect_kick = false;

  PlayerRecord& player(int unum, Team team) {
    return players[static_cast<std::size_t>(unum)][slot(team)];
  }
  PlayerRecord& player(const Agent& a) { return player(a.unum, a.team); }
  RobotRecord& robot(RobotId id);
  const salt::Box2f& own_area(Team team) const { return team == Team::kLeft ? left_area : right_area; }

  // referee.cpp
  void update(Pitch& p, const RefereeInput& in, float dt_s, RefereeOutput& out);
  void forget_gone_robots(const Pitch& p);
  void record_velocities(Pitch& p);
  void automatic_referee(Pitch& p, RefereeOutput& out);
  void move_ball(Pitch& p, salt::Vec3f pos);
  /// SoccerRuleAspect::MoveAgent: resets the moved counter, safe reposition if `safe`.
  void move_agent(Pitch& p, const Agent& a, salt::Vec3f pos, bool safe = true,
                  bool avoid_ball = true);

  // ball_state.cpp
  void update_ball_state(Pitch& p, const RefereeInput& in);
  bool touched_by(Team team) const;
  /// The last toucher, if it still has a robot (GetLastCollidingAgent + GetAgentState).
  const Agent* last_toucher(const Pitch& p) const;

  // play_modes.cpp
  void check_time(Pitch& p);
  void update_mode(Pitch& p);
  void update_before_kick_off(Pitch& p);
  void update_kick_off(Pitch& p, Team team);
  /// The start of every kick's update: unpaused; true during its 1 s pause.
  bool in_kick_pause();
  bool drop_ball_due() const;
  /// The ball touched later than the kick's pause + 0.03 s, after the takers' repel.
  bool kick_taken() const;
  /// Kick-in, free and corner kick after the pause: opponents cleared, drop ball, the
  /// kick taken or the ball held.
  void take_or_hold_kick(Pitch& p, Team team, bool indirect, bool wait_for_toucher);
  void update_kick_in(Pitch& p, Team team);
  void update_free_kick(Pitch& p, Team team, bool indirect);
  void update_goal_kick(Pitch& p, Team team);
  void update_corner_kick(Pitch& p, Team team);
  void update_goal(Pitch& p);
  void update_game_over();
  void update_play_on(Pitch& p);
  void award_goal_kick(Pitch& p, Team team);
  void award_corner_kick(Pitch& p, Team team);
  void award_kick_in(Pitch& p, Team team);
  void award_free_kick(Pitch& p, Team team, bool indirect);

  // ball_out.cpp
  bool check_goal(Pitch& p);
  bool check_ball_left_field(Pitch& p);

  // kick_rules.cpp
  void reset_kick_checks();
  void set_kick_taken(float time_s, RobotId agent, bool indirect);
  void update_kick_off_scoring_ban(Pitch& p);
  bool was_last_kick_from_free_kick(Pitch& p);
  bool check_free_kick_taker_foul(Pitch& p);
  void punish_indirect_kick_goal(Pitch& p, const Agent& agent, Team scored_on);

  // clearing.cpp
  void clear_circle(Pitch& p, salt::Vec3f pos, float radius, float min_dist, Team team);
  void clear_box(Pitch& p, const salt::Box2f& box, float min_dist, Team team);
  void clear_before_kick_off(Pitch& p, Team kicking);
  void repel(Pitch& p, salt::Vec3f pos, float radius, Team team, float pad, bool avoid_ball);
  void repel_for_kick(Pitch& p, Team team);
  void move_out_of_penalty_areas(salt::Vec3f& pos) const;
  void drop_ball(Pitch& p, salt::Vec3f pos);
  void clear_selected(Pitch& p, const std::vector<RobotId>& selected);

  // safe_reposition.cpp
  salt::Vec3f safe_reposition(Pitch& p, salt::Vec3f target, int unum, Team team, bool avoid_ball);

  // fouls.cpp
  void reset_foul_counter(int unum, Team team);
  void reset_foul_counters(Team team);
  bool has_enforceable_foul(int unum, Team team) const;
  void calculate_distance_arrays(Pitch& p, Team team);
  void process_agent_state(salt::Vec3f pos, int unum, Team team);
  /// SimpleOrder: ranks of unums 1-11 by one of the distances (fouled ones -1).
  void simple_order(Team team, float PlayerRecord::*dist, int PlayerRecord::*order);
  /// The crowding rule for the `rank`-th closest player (off with the stock values).
  bool crowding(Team team, const PlayerRecord& rec, int unum, float max_dist, int rank) const;
  void update_times_since_ball_touch(Pitch& p);
  void analyse_fouls(Pitch& p, Team team);
  void penalise_illegal_defence(Pitch& p, int unum, Team team);
  void clear_players_automatic(Pitch& p, Team team);
  salt::Vec3f reposition_outside_pos(salt::Vec3f ball, int unum, Team team) const;
  void add_foul(FoulType type, const Agent& a);

  // touch_groups.cpp
  void record_robot_contacts(Pitch& p);
  /// AgentCollisionHandler::HandleCollision of `self`'s collider against `other`.
  void handle_robot_contact(const Agent& self, const Agent& other, const Eigen::Vector3d& p_world_m);
  /// `joined` made its group too large: who is pushed away.
  void judge_touch_group(Pitch& p, Team team, const Agent& joined, TouchGroup& group);
  void penalise_touching(Pitch& p, const Agent& a, salt::Vec3f centre);
  void analyse_touch_groups(Pitch& p, Team team, bool only_newly_joined = true);
  void reset_touch_groups(Pitch& p, Team team);

  // charging.cpp
  void analyse_charging_fouls(Pitch& p);
  /// One left-right contact: the new counters and fouls go to `fresh`.
  void judge_charging_pair(ChargingSide& a, ChargingSide& b, salt::Vec3f contact,
                           salt::Vec3f ball_pos, PlayerTable& fresh);
  std::array<bool, 2> charging_by_heading(const ChargingSide& a, const ChargingSide& b) const;

  // self_collision.cpp
  void analyse_self_collisions(Pitch& p, Team team, RefereeOutput& out);
  void update_self_collisions(Pitch& p, bool reset);

  // pass_mode.cpp
  PassResult can_activate_pass_mode(Pitch& p, int unum, Team team);
  void start_pass_mode(Pitch& p, Team team);
  void update_pass_mode(Pitch& p, Team team);
  /// The pass-mode scoring window: the ball leaving the circle, a second teammate's touch.
  void update_pass_mode_scoring(Pitch& p);

};

}  // namespace rc3d::sim::referee
