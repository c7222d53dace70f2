#pragma once
// The motion layer between behaviour and wire: a walk command and the world
// state in, hinge velocities (rad/s) and debug signals out. Two implementations:
// the paper's WalkEngine (walk/, when built) and a stand-still joint PD.

#include <Eigen/Core>
#include <array>
#include <memory>
#include <optional>
#include <string>

#include "rc3d/agent/world_model.hpp"
#include "rc3d/nao/joints.hpp"
#include "rc3d/scenario/scenario.hpp"

namespace rc3d::agent {

struct MotionInput {
  scenario::WalkCommand command;  ///< robot frame, SI
  const WorldState* world = nullptr;
};

/// Debug signals for the cycle log (NaN when the motion does not provide them).
/// Positions in the motion's own odometry frame (ground plane, x forward at start).
struct MotionDebug {
  Eigen::Vector2d com_m{NAN, NAN};
  Eigen::Vector2d zmp_ref_m{NAN, NAN};    ///< planned ZMP
  Eigen::Vector2d zmp_model_m{NAN, NAN};  ///< cart-table model ZMP
  Eigen::Vector2d left_foot_m{NAN, NAN};
  Eigen::Vector2d right_foot_m{NAN, NAN};
  int support = -1;  ///< 0 double, 1 left, 2 right, -1 unknown
};

struct MotionOutput {
  /// Hinge target velocities, rad/s, indexed by nao::index(JointId).
  std::array<double, nao::kJointCount> velocity_radps{};
  MotionDebug debug;
  /// Displacement of the robot since reset, from the motion's own odometry, in
  /// its start frame (x forward at start, y left), m and rad; nullopt if unknown.
  std::optional<Pose2> odometry;
};

class Motion {
 public:
  virtual ~Motion() = default;
  virtual MotionOutput update(const MotionInput& input, double dt_s) = 0;
  virtual void reset() = 0;
  virtual std::string name() const = 0;
  /// Writes the preview gains G_p (paper Fig. 5) as CSV `i,t_s,gain`; false if
  /// this motion has none or the file cannot be written.
  virtual bool write_preview_gains(const std::string& /*path*/) const { return false; }
};

/// Holds a slightly crouched stand with a proportional joint controller.
class StandMotion final : public Motion {
 public:
  struct Params {
    double gain_per_s = 8.0;            ///< velocity per rad of angle error, 1/s
    double max_speed_radps = 6.0;       ///< below the server clamp (6.1395 rad/s)
    double hip_pitch_rad = 0.45;        ///< thigh forward
    double knee_pitch_rad = -0.9;       ///< knee bends with negative angles
    double ankle_pitch_rad = 0.45;      ///< keeps the sole parallel to the torso
    double shoulder_pitch_rad = -1.57;  ///< arms down
  };
  StandMotion() : StandMotion(Params{}) {}
  explicit StandMotion(const Params& params);
  MotionOutput update(const MotionInput& input, double dt_s) override;
  void reset() override {}
  std::string name() const override { return "stand (joint PD; no walk engine)"; }

  /// The stand's target angle of every joint, rad.
  const std::array<double, nao::kJointCount>& targets() const { return target_rad_; }

 private:
  Params params_;
  std::array<double, nao::kJointCount> target_rad_{};
};

/// The paper's walk engine when walk/ is built, else StandMotion.
/// `walk_params_path`: a walk parameter file (walk/params, YAML) over the
/// defaults, empty = defaults; its robot_type is overridden by `type`. On a bad
/// file or invalid parameters returns nullptr and sets `error` (file, key, reason).
std::unique_ptr<Motion> make_motion(nao::RobotType type, const std::string& walk_params_path,
                                    std::string& error);
/// True when make_motion returns the walk engine.
bool have_walk_engine();

}  // namespace rc3d::agent
