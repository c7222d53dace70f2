#pragma once
// Self-localisation: an extended Kalman filter on the robot's 2D pose (x, y,
// heading, world = own team frame) and the scale of the walk's odometry (the
// walk lands its steps short of the plan at speed: 0.80 of 0.96 m/s forward,
// so the filter learns the factor instead of lagging behind it). It fuses the walk's legged odometry and the
// gyro heading (prediction) with what the camera sees (correction):
//  - the eight named landmarks (flags F1L..F2R, goal posts G1L..G2R) as range
//    and bearing on the ground plane: they are identified by name, so no data
//    association is needed;
//  - points of field lines: each seen end point is matched to the field line
//    nearest to it (direction and distance gated) and must lie on it.
// Why an EKF and not a particle filter: the robot starts from a known beam pose
// and the landmarks carry their names, so the belief stays one peak; the EKF
// costs microseconds a cycle and its covariance says how sure it is. A kidnap
// (robot moved by the referee, a fall that slid it) is caught by the gate: when
// landmark after landmark is rejected, the pose is set again from two of them.

#include <Eigen/Core>
#include <optional>
#include <vector>

#include "rc3d/agent/camera.hpp"
#include "rc3d/agent/world_model.hpp"

namespace rc3d::agent {

/// One named landmark seen: where it is in the world and where the camera put it
/// in the robot's level frame L (rc3d/nao/frames.hpp), m.
struct LandmarkSighting {
  Eigen::Vector3d world_m;
  Eigen::Vector3d level_m;
};

/// The two end points of a seen field line segment, level frame, m.
struct LineSighting {
  Eigen::Vector3d a_level_m;
  Eigen::Vector3d b_level_m;
};

struct Sightings {
  std::vector<LandmarkSighting> landmarks;
  std::vector<LineSighting> lines;
};

class Localizer {
 public:
  struct Params {
    double init_sigma_xy_m = 0.05;      ///< after a beam (the beam pose is known)
    double init_sigma_yaw_rad = 0.035;  ///< 2 deg
    double init_sigma_scale = 0.2;      ///< of the odometry scale (starts at 1)
    double scale_sigma_per_sqrt_s = 0.02;  ///< random walk of the scale while walking
    double min_scale = 0.3, max_scale = 1.5;
    /// Odometry noise: sigma of the translation error per metre walked, and of
    /// the heading per radian turned; plus a floor per second while walking.
    double odo_sigma_per_m = 0.5;
    double yaw_sigma_per_rad = 0.05;
    double walk_sigma_xy_mps = 0.02;
    double walk_sigma_yaw_radps = 0.005;
    /// Extra position uncertainty when a fall is detected (the robot slides).
    double fall_sigma_xy_m = 0.15;
    double fall_sigma_yaw_rad = 0.3;
    /// Growth of the position uncertainty while not upright (falling, lying,
    /// getting up: the robot slides and rolls), per sqrt(s).
    double down_sigma_xy_m_per_sqrt_s = 0.1;
    /// Landmark range and bearing noise (kinematics, tilt and timing dominate
    /// the server's 0.1 % / 0.15 deg): sigma = floor + fraction of the range.
    double landmark_range_sigma_m = 0.03;
    double landmark_range_sigma_frac = 0.01;
    double landmark_bearing_sigma_rad = 0.015;
    /// A line end point: sigma of its distance from the field line.
    double line_sigma_m = 0.05;
    double line_sigma_frac = 0.04;
    /// Line matching: the seen segment's direction within this of the field
    /// line's, both end points within line_gate_m of it and inside its extent
    /// (plus the margin); segments shorter than line_min_length_m are skipped.
    double line_max_angle_rad = 0.26;
    double line_gate_m = 0.5;
    double line_extent_margin_m = 0.3;
    double line_min_length_m = 0.25;
    /// Points farther than this are not used (errors grow with range), m.
    double max_range_m = 40.0;
    /// Mahalanobis gate (chi-square) for a landmark (2 dof) and a line point (1 dof).
    double landmark_gate_chi2 = 13.8;  ///< 99.9 %
    double line_gate_chi2 = 10.8;      ///< 99.9 %
    /// Re-localise from two landmarks after this many vision frames in a row in
    /// which at least two landmarks were seen and every one was rejected.
    int relocalise_after_frames = 5;
  };

  struct Input {
    /// The motion's cumulative odometry (its own frame); nullopt when it has
    /// none this cycle (not walking). A jump of more than 0.1 m in one cycle is
    /// taken as the motion's reset and not integrated.
    std::optional<Pose2> odometry;
    /// Gyro heading of the trunk (the orientation filter's yaw), rad; its change
    /// turns the estimate.
    std::optional<double> imu_yaw_rad;
    bool walking = false;  ///< the walk is running (grows the odometry floor)
    bool fell_now = false;
    /// Upright and on its feet. While not (falling, lying, getting up) the
    /// camera's pose and the heading of a torso that is not vertical mean little:
    /// sightings are not used, and the gyro heading's change is taken only once the
    /// robot is up again, over the whole episode.
    bool upright = true;
    /// This cycle's sightings (vision frames only); nullptr otherwise.
    const Sightings* sightings = nullptr;
  };

  struct Output {
    Pose2 pose;
    Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();  ///< of (x, y, yaw)
    double odometry_scale = 1.0;  ///< metres walked per metre of odometry
    int landmarks_used = 0;   ///< this cycle
    int line_points_used = 0;  ///< this cycle
    int rejected = 0;          ///< this cycle, by the gates
    bool relocalised = false;  ///< this cycle the pose was set from two landmarks
  };

  Localizer() : Localizer(Params{}) {}
  explicit Localizer(const Params& params);

  const Output& update(const Input& input, double dt_s);
  /// Start from a known pose (the beam), with the initial uncertainty.
  void reset(const Pose2& pose);
  const Output& output() const { return out_; }

 private:
  void predict(const Input& in, double dt_s);
  void correct(const Sightings& s);
  bool update_landmark(const LandmarkSighting& l);
  int update_line(const LineSighting& l);
  bool update_line_point(const Eigen::Vector2d& a_world, const Eigen::Vector2d& b_world,
                         const Eigen::Vector2d& point_level, double range_m);
  bool relocalise(const Sightings& s);
  void publish();

  /// A field line on the ground: start, unit direction, unit normal, length.
  struct GroundLine {
    Eigen::Vector2d a, u, n;
    double length_m;
  };

  Params params_;
  std::vector<GroundLine> lines_;  ///< nao::field_lines() in 2D
  using Vector4 = Eigen::Matrix<double, 4, 1>;
  using Matrix4 = Eigen::Matrix<double, 4, 4>;
  /// One measurement row (or two) into the state: the EKF update in Joseph form.
  template <int M>
  void apply(const Eigen::Matrix<double, M, 4>& H, const Eigen::Matrix<double, M, 1>& nu,
             const Eigen::Matrix<double, M, M>& R, const Eigen::Matrix<double, M, M>& S_inv);

  Vector4 mu_ = Vector4::Zero();  ///< x, y, yaw, odometry scale
  Matrix4 P_ = Matrix4::Zero();
  std::optional<Pose2> last_odometry_;
  std::optional<double> last_imu_yaw_;
  int all_rejected_frames_ = 0;
  Output out_;
};

/// See's named landmarks and field lines as level-frame sightings, using the
/// camera pose of the same percept. The ball and players are not used; points
/// closer than 0.1 m or farther than max_range_m are dropped. Landmark names are
/// absolute (protocol.md §5.8): for the right team their positions are turned
/// into its own frame (x and y negated); the field lines are the same either way.
Sightings sightings_of(const parser::Vision& vision, const CameraPose& camera,
                       double max_range_m, parser::TeamSide side = parser::TeamSide::kLeft);

}  // namespace rc3d::agent
