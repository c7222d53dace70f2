#pragma once
// A server-to-agent percept message as typed values in SI units (protocol.md §4,
// §5). Degrees and deg/s are converted to radians and rad/s here and nowhere else.
//
// Frames: "torso frame" / "foot frame" / "camera frame" are the body frames of
// rc3d/nao/frames.hpp (protocol.md §5.1): x to the robot's right, y forward, z up.

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/result.hpp"

namespace rc3d::parser {

/// A 3-vector, standard library only (the parser does not depend on Eigen).
struct Vec3 {
  double x = 0.0;
  double y = 0.0;
  double z = 0.0;
  friend bool operator==(const Vec3&, const Vec3&) = default;
};

/// A direction and distance seen from the camera (`(pol d theta phi)`, §5.8).
struct Polar {
  double distance_m = 0.0;  ///< from the camera to the point, m
  double theta_rad = 0.0;   ///< horizontal angle, 0 = straight ahead, + = to the left, rad
  double phi_rad = 0.0;     ///< elevation above the camera's horizontal plane, rad
  friend bool operator==(const Polar&, const Polar&) = default;
};

/// Play modes in the order of protocol.md §9.1 (the monitor's index), plus kUnknown.
enum class PlayMode : std::uint8_t {
  kBeforeKickOff,
  kKickOffLeft,
  kKickOffRight,
  kPlayOn,
  kKickInLeft,
  kKickInRight,
  kCornerKickLeft,
  kCornerKickRight,
  kGoalKickLeft,
  kGoalKickRight,
  kOffsideLeft,
  kOffsideRight,
  kGameOver,
  kGoalLeft,
  kGoalRight,
  kFreeKickLeft,
  kFreeKickRight,
  kDirectFreeKickLeft,
  kDirectFreeKickRight,
  kPassLeft,
  kPassRight,
  kUnknown,  ///< a string not in §9.1 (kept in GameState::unknown_play_mode)
};
inline constexpr int kPlayModeCount = 21;  ///< known modes (kUnknown excluded)

/// Wire strings of the known play modes, indexed by PlayMode (exact case).
inline constexpr std::array<std::string_view, kPlayModeCount> kPlayModeNames{
    "BeforeKickOff",
    "KickOff_Left",
    "KickOff_Right",
    "PlayOn",
    "KickIn_Left",
    "KickIn_Right",
    "corner_kick_left",
    "corner_kick_right",
    "goal_kick_left",
    "goal_kick_right",
    "offside_left",
    "offside_right",
    "GameOver",
    "Goal_Left",
    "Goal_Right",
    "free_kick_left",
    "free_kick_right",
    "direct_free_kick_left",
    "direct_free_kick_right",
    "pass_left",
    "pass_right"};

/// PlayMode of a wire string; kUnknown when it is not one of §9.1 (case-sensitive).
PlayMode play_mode_from_string(std::string_view name) noexcept;
/// Wire string of a known mode; "" for kUnknown.
std::string_view to_string(PlayMode mode) noexcept;

/// Field side of a team (`(team left|right)` in GS).
enum class TeamSide : std::uint8_t { kLeft, kRight };

/// `(GS ...)`, §5.3.
struct GameState {
  std::optional<int> unum;       ///< sent once, in the first GS after a successful init
  std::optional<TeamSide> team;  ///< sent once, with unum
  int score_left = 0;            ///< `sl`
  int score_right = 0;           ///< `sr`
  double game_time_s = 0.0;      ///< `t`, the game clock (0-600 s, not reset at half time)
  PlayMode play_mode = PlayMode::kUnknown;  ///< `pm`
  std::string unknown_play_mode;  ///< the `pm` string when play_mode == kUnknown, else empty

  /// The `pm` string as sent.
  std::string_view play_mode_name() const noexcept {
    return play_mode == PlayMode::kUnknown ? std::string_view(unknown_play_mode)
                                           : to_string(play_mode);
  }
};

/// `(hear <team> <time> self|<direction> <message>)`, §5.9.
struct Hear {
  std::string team;          ///< team name of the speaker
  double game_time_s = 0.0;  ///< game clock when heard
  bool self = false;         ///< the agent's own message
  /// Direction to the speaker in the listener team's field frame (atan2 of the
  /// torso offset; not relative to the body), rad. 0 when `self`.
  double direction_rad = 0.0;
  std::string message;
};

/// Foot pressure sensors, `(FRP (n lf|rf|lf1|rf1) ...)`, §5.7.
enum class FootSensor : std::uint8_t { kLeftFoot, kRightFoot, kLeftToe, kRightToe };
inline constexpr int kFootSensorCount = 4;
/// Wire names indexed by FootSensor.
inline constexpr std::array<std::string_view, kFootSensorCount> kFootSensorNames{"lf", "rf", "lf1",
                                                                                 "rf1"};
std::optional<FootSensor> foot_sensor_from_string(std::string_view name) noexcept;

/// One FRP reading, in the frame of the foot (or toe) body, origin at the box centre.
struct ForceResistance {
  Vec3 point_m;  ///< `c`: force-weighted mean contact point, m, foot frame
  Vec3 force_n;  ///< `f`: sum of contact forces on the body, N, foot frame
};

/// `(TCH (n <name>) (val <0|1>))`, §5.10 (not on the NAO).
struct Touch {
  std::string name;
  int value = 0;
};

/// `(AgentState [(pan_tilt p t)] (battery b) (temp c))`, §5.10 (not on the NAO).
struct AgentState {
  std::optional<double> pan_rad;           ///< wire: integer degrees
  std::optional<double> tilt_rad;          ///< wire: integer degrees
  std::optional<double> battery;           ///< as sent (unitless)
  std::optional<double> temperature_degc;  ///< degrees Celsius, as sent
};

/// Static objects of vision, §5.8 (absolute field names, not mirrored per team).
enum class Landmark : std::uint8_t { kF1L, kF2L, kF1R, kF2R, kG1L, kG2L, kG1R, kG2R, kBall };
inline constexpr int kLandmarkCount = 9;
/// Wire names indexed by Landmark ("B" is the ball).
inline constexpr std::array<std::string_view, kLandmarkCount> kLandmarkNames{
    "F1L", "F2L", "F1R", "F2R", "G1L", "G2L", "G1R", "G2R", "B"};
/// The order in which the real server lists the static objects (scene order).
inline constexpr std::array<Landmark, kLandmarkCount> kServerLandmarkOrder{
    Landmark::kG1L, Landmark::kG2L, Landmark::kG2R, Landmark::kG1R, Landmark::kF1L,
    Landmark::kF2L, Landmark::kF1R, Landmark::kF2R, Landmark::kBall};
std::optional<Landmark> landmark_from_string(std::string_view name) noexcept;

/// Body parts of a seen player, in the order the server lists them.
enum class BodyPart : std::uint8_t { kHead, kRLowerArm, kLLowerArm, kRFoot, kLFoot };
inline constexpr int kBodyPartCount = 5;
inline constexpr std::array<std::string_view, kBodyPartCount> kBodyPartNames{
    "head", "rlowerarm", "llowerarm", "rfoot", "lfoot"};
std::optional<BodyPart> body_part_from_string(std::string_view name) noexcept;

/// `(P (team T) (id N) (<part> (pol ...))+)`. The observer's own body is reported too.
struct SeenPlayer {
  std::string team;
  int id = 0;
  std::array<std::optional<Polar>, kBodyPartCount> parts;  ///< indexed by BodyPart
};

/// `(L (pol ...) (pol ...))`: the visible part of a field line, camera frame.
struct SeenLine {
  Polar begin;
  Polar end;
};

/// `(See ...)`, §5.8. Everything in the camera (head) frame unless noted.
struct Vision {
  std::array<std::optional<Polar>, kLandmarkCount> landmarks;  ///< indexed by Landmark
  std::vector<SeenPlayer> players;                             ///< in message order
  std::vector<SeenLine> lines;                                 ///< in message order
  /// Lines dropped because an end point had nan/inf in it (the real server can
  /// send nan in line percepts, protocol.md §4). Any other non-finite number in
  /// a message is an error.
  int dropped_lines = 0;
  /// How many players preceded the static objects in the message. The server
  /// orders groups by pointer value; write_perception uses this to reproduce it.
  std::size_t players_before_landmarks = 0;
  std::optional<Vec3> my_pos_m;        ///< `mypos`: camera position, own team field frame, m
  std::optional<double> my_orien_rad;  ///< `myorien`: camera heading, own team field frame, rad
  std::optional<Vec3> ball_pos_m;      ///< `ballpos`: own team field frame, m

  void clear() noexcept;
};

/// One percept message. Fields absent from the message are empty/nullopt.
struct Perception {
  std::optional<double> time_s;         ///< `(time (now t))`, server time, s
  std::optional<GameState> game_state;  ///< `GS`
  std::vector<Hear> hear;               ///< 0-3 `hear` predicates, in message order
  std::optional<Vec3> gyro_radps;       ///< `GYR` torso angular velocity, rad/s, torso frame
  std::optional<Vec3> acc_mps2;         ///< `ACC` torso acceleration, m/s^2, torso frame
  /// `HJ` angles, rad, indexed by rc3d::nao::index(JointId); nullopt if not sent.
  std::array<std::optional<double>, nao::kJointCount> joint_angle_rad;
  /// `FRP`, indexed by FootSensor; nullopt when not sent (no contact).
  std::array<std::optional<ForceResistance>, kFootSensorCount> foot_pressure;
  std::vector<Touch> touch;               ///< `TCH`
  bool has_vision = false;                ///< a `See` was in the message (maybe empty)
  Vision vision;                          ///< valid when has_vision
  std::optional<AgentState> agent_state;  ///< `AgentState`
  /// Predicates skipped because their name is unknown (UJ included), plus
  /// HJ/FRP entries whose name is not a NAO joint / foot sensor, plus See
  /// entries that are not a landmark, P, L, mypos, myorien or ballpos.
  int unknown_perceptors = 0;

  std::optional<double> joint(nao::JointId id) const noexcept {
    return joint_angle_rad[static_cast<std::size_t>(nao::index(id))];
  }
  const std::optional<ForceResistance>& frp(FootSensor sensor) const noexcept {
    return foot_pressure[static_cast<std::size_t>(sensor)];
  }
  /// Number of HJ angles present.
  int joint_count() const noexcept;

  /// Empties every field, keeping vector capacity.
  void clear() noexcept;
};

/// Parses one percept message (a frame payload) into `out`, which is cleared
/// first; vector capacity is kept, so reusing one Perception per connection does
/// not allocate in steady state.
///
/// Strict where the format is fixed: a known predicate must have its required
/// fields with finite numbers (else a ParseError with the byte offset of the
/// offending token). Unknown predicates and unknown fields inside known
/// predicates are skipped (counted in unknown_perceptors for predicates). A line
/// with nan/inf in See is dropped and counted (Vision::dropped_lines). On error
/// `out` holds what was parsed before the error and must not be trusted.
Status parse_perception(std::string_view msg, Perception& out);

}  // namespace rc3d::parser
