#pragma once
// The agent's picture of itself and the game, updated from one typed
// Perception per cycle. A separate layer from the parser: it never sees text,
// only SI values in the frames of rc3d/nao/frames.hpp.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "rc3d/agent/fall_detector.hpp"
#include "rc3d/agent/field_pose.hpp"
#include "rc3d/agent/orientation_filter.hpp"
#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/perception.hpp"

namespace rc3d::agent {

/// One foot's pressure sensor (FRP), foot frame (x right, y forward, z up).
struct FootContact {
  bool in_contact = false;  ///< force z above WorldModel::Params::contact_force_n
  Eigen::Vector3d force_n = Eigen::Vector3d::Zero();
  Eigen::Vector3d point_m = Eigen::Vector3d::Zero();  ///< centre of pressure, foot frame
};

struct GameInfo {
  parser::PlayMode play_mode = parser::PlayMode::kUnknown;
  std::optional<int> unum;               ///< once the server assigned one
  std::optional<parser::TeamSide> side;  ///< once the server assigned one
  double game_time_s = 0.0;
  int score_left = 0;
  int score_right = 0;
};

struct WorldState {
  double server_time_s = 0.0;  ///< `time now`, s
  long cycles = 0;             ///< perceptions taken
  OrientationFilter::Output trunk;
  FallDetector::Output fall;
  Eigen::Vector3d gyro_radps = Eigen::Vector3d::Zero();  ///< last GYR, torso frame
  Eigen::Vector3d acc_mps2{0, 0, 9.81};                  ///< last ACC, torso frame
  /// Last known joint angles, rad, indexed by nao::index(JointId); 0 until seen.
  std::array<double, nao::kJointCount> joint_angle_rad{};
  std::array<bool, nao::kJointCount> joint_seen{};
  /// Indexed by parser::FootSensor (lf, rf, lf1, rf1). Absent FRP = no contact.
  std::array<FootContact, parser::kFootSensorCount> feet{};
  GameInfo game;
  /// Own pose from vision ground truth (`mypos`/`myorien`) when the server sends it.
  std::optional<Pose2> vision_pose;
  double vision_pose_time_s = 0.0;

  double joint(nao::JointId id) const {
    return joint_angle_rad[static_cast<std::size_t>(nao::index(id))];
  }
  const FootContact& foot(parser::FootSensor s) const { return feet[static_cast<std::size_t>(s)]; }
};

class WorldModel {
 public:
  struct Params {
    OrientationFilter::Params orientation;
    FallDetector::Params fall;
    double contact_force_n = 1.0;  ///< FRP force z above which a foot counts as in contact
  };

  WorldModel() : WorldModel(Params{}) {}
  explicit WorldModel(const Params& params);

  /// Takes one percept. Fields absent from it keep their last value (joint
  /// angles, game state) or mean "none" (FRP: no contact). dt_s is the time since
  /// the previous percept (0.02 s on the SimSpark cycle); a bad dt skips the filters.
  const WorldState& update(const parser::Perception& perception, double dt_s);

  /// Forget everything; heading `yaw_rad` (e.g. the beam rotation).
  void reset(double yaw_rad = 0.0);
  /// Reset the heading, keep the rest.
  void set_heading(double yaw_rad) {
    filter_.set_yaw(yaw_rad);
    state_.trunk = filter_.output();
  }
  /// A beam puts the torso upright at heading `yaw_rad`: restart the orientation
  /// filter (with its fast start-up gain) and the fall detector.
  void on_beam(double yaw_rad) {
    filter_.reset(yaw_rad);
    fall_.reset();
    state_.trunk = filter_.output();
    state_.fall = fall_.output();
  }

  const WorldState& state() const { return state_; }

 private:
  Params params_;
  OrientationFilter filter_;
  FallDetector fall_;
  WorldState state_;
};

}  // namespace rc3d::agent
