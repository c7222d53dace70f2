#pragma once
// Every parameter of simserver-lite's referee, with the stock rcssserver3d 0.7.3 value
// (naosoccersim.rb, read through SimSpark's GetFloat/GetInt) and the C++ type the stock
// referee keeps it in: the float and int types decide on which cycle a rule fires, so
// they are kept (docs/referee.md §1, §2.4). SI units; a value in other units says so.

namespace rc3d::sim::referee {

struct RefereeParams {
  // ---- field (docs/referee.md §1.2) ----
  float field_length_m = 30.0f;
  float field_width_m = 20.0f;
  float goal_width_m = 2.1f;
  float goal_height_m = 0.8f;
  float goal_depth_m = 0.6f;  ///< the goal sensor boxes (goal.rsg)
  float penalty_length_m = 1.8f;  ///< depth of the penalty area from the goal line
  float penalty_width_m = 3.9f;   ///< area width = this + goal width = 6.0 m
  float ball_radius_m = 0.042f;
  float agent_radius_m = 0.4f;

  // ---- kicks and clearings (§3) ----
  float free_kick_distance_m = 2.0f;   ///< FreeKickDistance: radius kept clear of opponents
  float free_kick_move_dist_m = 2.5f;  ///< FreeKickMoveDist: where cleared robots are put
  float kick_repel_dist_m = 0.5f;      ///< KickRepelDist: kick takers repelled once
  float goal_kick_dist_m = 1.0f;       ///< GoalKickDist: goal-kick spot from the goal line
  bool start_any_field_position = false;  ///< StartAnyFieldPosition: no half clearings
  int max_num_safe_reposition_attempts = 100;

  // ---- times (§2) ----
  float goal_pause_time_s = 3.0f;     ///< RuleGoalPauseTime
  float kick_in_pause_time_s = 1.0f;  ///< RuleKickInPauseTime (every kick)
  float half_time_s = 300.0f;         ///< RuleHalfTime
  float drop_ball_time_s = 15.0f;     ///< RuleDropBallTime
  bool single_half_time = false;
  bool change_sides_in_second_half = false;  ///< ChangeSidesInSecondHalf (stock: off)
  /// CoinTossForKickOff false: the first `kickOff None` of half 1 goes to the left team.
  bool coin_toss_for_kick_off = false;

  // ---- automatic fouls (§4) ----
  int max_touch_group_size = 2;        ///< robots
  int max_players_inside_own_area = 3;  ///< robots, the goalie counted
  int not_standing_max_time_s = 30;     ///< NotStandingMaxTime (int, as stock)
  int goalie_not_standing_max_time_s = 60;
  int ground_max_time_s = 15;
  int goalie_ground_max_time_s = 30;
  float min_opp_distance_m = 0.0f;  ///< crowding: 0 disables it (§4.5)
  float min_2pl_distance_m = 0.0f;
  float min_3pl_distance_m = 0.0f;
  float foul_hold_time_s = 0.5f;  ///< FoulHoldTime: a fouled robot is held in the air
  int max_foul_time_s = 0;        ///< MaxFoulTime (never read from the rb: 0)

  // ---- charging (§4.3) ----
  bool use_charging = true;
  float charging_min_speed_mps = 0.4f;
  float charging_min_ball_speed_angle_deg = 30.0f;
  float charging_min_delta_dist_m = 0.05f;
  float charging_min_delta_ang_deg = 15.0f;
  int charging_immunity_time_s = 1;  ///< int, as stock
  float charging_collision_min_time_s = 0.2f;
  float charging_max_ball_rules_dist_m = 1.0f;
  float charging_min_coll_ball_dist_m = 0.1f;
  float charging_min_collision_speed_mps = 0.2f;

  // ---- self collisions (§4.9) ----
  float self_collisions_tolerance_m = 0.04f;
  bool foul_on_self_collisions = true;
  float self_collision_joint_frozen_time_s = 1.0f;
  float self_collision_joint_thaw_time_s = 2.0f;

  // ---- pass mode (§4.7) ----
  float pass_mode_max_ball_speed_mps = 0.05f;
  float pass_mode_max_ball_dist_m = 0.5f;
  float pass_mode_min_opp_ball_dist_m = 1.0f;
  float pass_mode_duration_s = 4.0f;
  float pass_mode_score_wait_time_s = 10.0f;
  float pass_mode_retry_wait_time_s = 3.0f;

  // ---- init limits (§5) ----
  int max_robot_type_count = 7;
  int min_robot_types_count = 3;
  int max_sum_two_robot_types = 9;
  /// simserver-lite's own limit (the stock server has none): every opponent's See
  /// carries the name, so a longer one is refused at init.
  int max_team_name_length = 64;
};

}  // namespace rc3d::sim::referee
