// The pose EKF (localizer.hpp). State mu = (x, y, yaw), world frame.
#include "rc3d/agent/localizer.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "rc3d/agent/camera.hpp"
#include "rc3d/nao/world.hpp"

namespace rc3d::agent {
namespace {

double wrap(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

Eigen::Matrix2d rotation(double yaw) {
  return Eigen::Rotation2Dd(yaw).toRotationMatrix();
}

/// d(R(yaw) e)/d yaw.
Eigen::Vector2d rotation_derivative(double yaw, const Eigen::Vector2d& e) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return {-s * e.x() - c * e.y(), c * e.x() - s * e.y()};
}

}  // namespace

Localizer::Localizer(const Params& params) : params_(params) {
  for (const nao::FieldLine& l : nao::field_lines()) {
    const Eigen::Vector2d a(l.a_m.x, l.a_m.y), b(l.b_m.x, l.b_m.y);
    const Eigen::Vector2d u = (b - a).normalized();
    lines_.push_back({a, u, Eigen::Vector2d(-u.y(), u.x()), (b - a).norm()});
  }
  reset({});
}

void Localizer::reset(const Pose2& pose) {
  mu_ << pose.x_m, pose.y_m, wrap(pose.yaw_rad), 1.0;
  const double sxy = params_.init_sigma_xy_m, syaw = params_.init_sigma_yaw_rad;
  const double ss = params_.init_sigma_scale;
  P_ = Vector4(sxy * sxy, sxy * sxy, syaw * syaw, ss * ss).asDiagonal();
  last_odometry_.reset();
  last_imu_yaw_.reset();
  all_rejected_frames_ = 0;
  out_ = Output{};
  publish();
}

const Localizer::Output& Localizer::update(const Input& in, double dt_s) {
  out_.landmarks_used = out_.line_points_used = out_.rejected = 0;
  out_.relocalised = false;
  if (dt_s > 0.0 && dt_s <= 1.0) predict(in, dt_s);
  if (in.sightings && in.upright) correct(*in.sightings);
  publish();
  return out_;
}

void Localizer::predict(const Input& in, double dt_s) {
  // Turn: the gyro heading's change (else the odometry's).
  // While down the last upright heading is kept, so the turn of the whole
  // episode comes in once the robot stands again.
  std::optional<double> dyaw;
  if (in.upright) {
    if (in.imu_yaw_rad && last_imu_yaw_) dyaw = wrap(*in.imu_yaw_rad - *last_imu_yaw_);
    last_imu_yaw_ = in.imu_yaw_rad;
  }
  // Step: the odometry's change, in the robot frame of the previous cycle.
  Eigen::Vector2d step = Eigen::Vector2d::Zero();
  if (in.odometry && last_odometry_) {
    const Eigen::Vector2d now(in.odometry->x_m, in.odometry->y_m);
    const Eigen::Vector2d before(last_odometry_->x_m, last_odometry_->y_m);
    if ((now - before).norm() <= 0.1) {
      step = rotation(-last_odometry_->yaw_rad) * (now - before);
      if (!dyaw) dyaw = wrap(in.odometry->yaw_rad - last_odometry_->yaw_rad);
    }
  }
  last_odometry_ = in.odometry;
  const double turn = dyaw.value_or(0.0);

  const double mid = mu_(2) + 0.5 * turn;
  const double scale = mu_(3);
  Matrix4 F = Matrix4::Identity();
  F.block<2, 1>(0, 2) = rotation_derivative(mid, scale * step);
  F.block<2, 1>(0, 3) = rotation(mid) * step;
  mu_.head<2>() += scale * rotation(mid) * step;
  mu_(2) = wrap(mu_(2) + turn);

  const Params& p = params_;
  double var_xy = std::pow(p.odo_sigma_per_m * step.norm(), 2);
  double var_yaw = std::pow(p.yaw_sigma_per_rad * turn, 2);
  double var_scale = 0.0;
  if (in.walking) {
    var_xy += p.walk_sigma_xy_mps * p.walk_sigma_xy_mps * dt_s;
    var_yaw += p.walk_sigma_yaw_radps * p.walk_sigma_yaw_radps * dt_s;
    var_scale = p.scale_sigma_per_sqrt_s * p.scale_sigma_per_sqrt_s * dt_s;
  }
  if (in.fell_now) {
    var_xy += p.fall_sigma_xy_m * p.fall_sigma_xy_m;
    var_yaw += p.fall_sigma_yaw_rad * p.fall_sigma_yaw_rad;
  }
  if (!in.upright) var_xy += p.down_sigma_xy_m_per_sqrt_s * p.down_sigma_xy_m_per_sqrt_s * dt_s;
  P_ = F * P_ * F.transpose();
  P_ += Vector4(var_xy, var_xy, var_yaw, var_scale).asDiagonal();
}

template <int M>
void Localizer::apply(const Eigen::Matrix<double, M, 4>& H, const Eigen::Matrix<double, M, 1>& nu,
                      const Eigen::Matrix<double, M, M>& R,
                      const Eigen::Matrix<double, M, M>& S_inv) {
  const Eigen::Matrix<double, 4, M> K = P_ * H.transpose() * S_inv;
  mu_ += K * nu;
  mu_(2) = wrap(mu_(2));
  mu_(3) = std::clamp(mu_(3), params_.min_scale, params_.max_scale);
  const Matrix4 I_KH = Matrix4::Identity() - K * H;
  P_ = I_KH * P_ * I_KH.transpose() + K * R * K.transpose();  // Joseph form
}

void Localizer::correct(const Sightings& s) {
  int seen = 0, accepted = 0;
  for (const LandmarkSighting& l : s.landmarks) {
    const double r = l.level_m.head<2>().norm();
    if (r < 0.1 || r > params_.max_range_m) continue;
    ++seen;
    if (update_landmark(l))
      ++accepted;
    else
      ++out_.rejected;
  }
  for (const LineSighting& l : s.lines) out_.line_points_used += update_line(l);
  out_.landmarks_used = accepted;
  if (seen >= 2 && accepted == 0)
    ++all_rejected_frames_;
  else if (accepted > 0)
    all_rejected_frames_ = 0;
  if (all_rejected_frames_ >= params_.relocalise_after_frames && relocalise(s)) {
    all_rejected_frames_ = 0;
    out_.relocalised = true;
  }
}

bool Localizer::update_landmark(const LandmarkSighting& l) {
  const Eigen::Vector2d seen = l.level_m.head<2>();
  const Eigen::Vector2d d = l.world_m.head<2>() - mu_.head<2>();
  const double q = d.squaredNorm();
  if (q < 1e-4) return false;
  const double r = std::sqrt(q);
  const Eigen::Vector2d nu(seen.norm() - r,
                           wrap(std::atan2(seen.y(), seen.x()) -
                                (std::atan2(d.y(), d.x()) - mu_(2))));
  Eigen::Matrix<double, 2, 4> H;
  H << -d.x() / r, -d.y() / r, 0.0, 0.0, d.y() / q, -d.x() / q, -1.0, 0.0;
  const double sr = params_.landmark_range_sigma_m + params_.landmark_range_sigma_frac * r;
  const double sb = params_.landmark_bearing_sigma_rad;
  const Eigen::Matrix2d R = Eigen::Vector2d(sr * sr, sb * sb).asDiagonal();
  const Eigen::Matrix2d S = H * P_ * H.transpose() + R;
  const Eigen::Matrix2d S_inv = S.inverse();
  if (nu.dot(S_inv * nu) > params_.landmark_gate_chi2) return false;
  apply<2>(H, nu, R, S_inv);
  return true;
}

int Localizer::update_line(const LineSighting& l) {
  const Eigen::Vector2d a = l.a_level_m.head<2>(), b = l.b_level_m.head<2>();
  if ((b - a).norm() < params_.line_min_length_m) return 0;
  if (std::max(a.norm(), b.norm()) > params_.max_range_m) return 0;
  const Eigen::Matrix2d R = rotation(mu_(2));
  const Eigen::Vector2d wa = mu_.head<2>() + R * a, wb = mu_.head<2>() + R * b;
  const Eigen::Vector2d dir = (wb - wa).normalized();
  // The field line it lies on: direction and both end points gated, nearest wins.
  const GroundLine* best = nullptr;
  double best_cost = std::numeric_limits<double>::infinity();
  for (const GroundLine& f : lines_) {
    if (std::abs(dir.dot(f.n)) > std::sin(params_.line_max_angle_rad)) continue;
    const double da = std::abs(f.n.dot(wa - f.a)), db = std::abs(f.n.dot(wb - f.a));
    if (da > params_.line_gate_m || db > params_.line_gate_m) continue;
    const double m = params_.line_extent_margin_m;
    const double ta = f.u.dot(wa - f.a), tb = f.u.dot(wb - f.a);
    if (std::min(ta, tb) < -m || std::max(ta, tb) > f.length_m + m) continue;
    if (da + db < best_cost) {
      best_cost = da + db;
      best = &f;
    }
  }
  if (best == nullptr) return 0;
  int used = 0;
  for (const Eigen::Vector2d& e : {a, b})
    used += update_line_point(best->a, best->n, e, e.norm()) ? 1 : 0;
  return used;
}

bool Localizer::update_line_point(const Eigen::Vector2d& line_a, const Eigen::Vector2d& normal,
                                  const Eigen::Vector2d& point_level, double range_m) {
  const Eigen::Vector2d w = mu_.head<2>() + rotation(mu_(2)) * point_level;
  const Eigen::Matrix<double, 1, 1> nu(-normal.dot(w - line_a));  // the point lies on the line
  Eigen::Matrix<double, 1, 4> H;
  H << normal.x(), normal.y(), normal.dot(rotation_derivative(mu_(2), point_level)), 0.0;
  const double sigma = params_.line_sigma_m + params_.line_sigma_frac * range_m;
  const Eigen::Matrix<double, 1, 1> R(sigma * sigma);
  const Eigen::Matrix<double, 1, 1> S = H * P_ * H.transpose() + R;
  if (nu(0) * nu(0) / S(0) > params_.line_gate_chi2) {
    ++out_.rejected;
    return false;
  }
  apply<1>(H, nu, R, S.inverse());
  return true;
}

bool Localizer::relocalise(const Sightings& s) {
  // The pair of landmarks farthest apart fixes the heading; both fix the position.
  const LandmarkSighting* p1 = nullptr;
  const LandmarkSighting* p2 = nullptr;
  double widest = 0.0;
  for (std::size_t i = 0; i < s.landmarks.size(); ++i)
    for (std::size_t j = i + 1; j < s.landmarks.size(); ++j) {
      const double w = (s.landmarks[i].world_m - s.landmarks[j].world_m).head<2>().norm();
      if (w > widest) {
        widest = w;
        p1 = &s.landmarks[i];
        p2 = &s.landmarks[j];
      }
    }
  if (p1 == nullptr || widest < 1.0) return false;
  const Eigen::Vector2d world = p2->world_m.head<2>() - p1->world_m.head<2>();
  const Eigen::Vector2d seen = p2->level_m.head<2>() - p1->level_m.head<2>();
  const double yaw = wrap(std::atan2(world.y(), world.x()) - std::atan2(seen.y(), seen.x()));
  const Eigen::Matrix2d R = rotation(yaw);
  const Eigen::Vector2d xy = 0.5 * (p1->world_m.head<2>() - R * p1->level_m.head<2>() +
                                    p2->world_m.head<2>() - R * p2->level_m.head<2>());
  mu_.head<3>() << xy.x(), xy.y(), yaw;
  Matrix4 P = Matrix4::Zero();
  P.topLeftCorner<3, 3>() = Eigen::Vector3d(0.04, 0.04, 0.01).asDiagonal();
  P(3, 3) = P_(3, 3);
  P_ = P;
  return true;
}

void Localizer::publish() {
  out_.pose = {mu_(0), mu_(1), mu_(2)};
  out_.covariance = P_.topLeftCorner<3, 3>();
  out_.odometry_scale = mu_(3);
}

Sightings sightings_of(const parser::Vision& vision, const CameraPose& camera,
                       double max_range_m, parser::TeamSide side) {
  const double own = side == parser::TeamSide::kRight ? -1.0 : 1.0;
  Sightings s;
  for (const nao::Landmark& lm : nao::kLandmarks) {
    const auto id = parser::landmark_from_string(lm.name);
    if (!id) continue;
    const auto& polar = vision.landmarks[static_cast<std::size_t>(*id)];
    if (!polar || polar->distance_m < 0.1 || polar->distance_m > max_range_m) continue;
    s.landmarks.push_back({Eigen::Vector3d(own * lm.p_world_m.x, own * lm.p_world_m.y,
                                           lm.p_world_m.z),
                           camera.level_point(*polar)});
  }
  for (const parser::SeenLine& l : vision.lines) {
    if (std::max(l.begin.distance_m, l.end.distance_m) > max_range_m) continue;
    s.lines.push_back({camera.level_point(l.begin), camera.level_point(l.end)});
  }
  return s;
}

}  // namespace rc3d::agent
