#include "rc3d/soccer/ball_model.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

namespace rc3d::soccer {

void BallModel::predict(double dt_s) {
  if (!(dt_s > 0.0)) return;
  dt_s = std::min(dt_s, 5.0);
  const double k = params_.decay_per_s;
  const double a = std::exp(-k * dt_s);
  const double g = k > 0.0 ? (1.0 - a) / k : dt_s;  // distance per unit speed
  Eigen::Matrix4d f = Eigen::Matrix4d::Identity();
  f(0, 2) = f(1, 3) = g;
  f(2, 2) = f(3, 3) = a;
  x_ = f * x_;
  p_ = f * p_ * f.transpose();
  const double q = params_.accel_sigma_mps2 * params_.accel_sigma_mps2 * dt_s;
  p_(2, 2) += q;
  p_(3, 3) += q;
  p_(0, 0) += q * dt_s * dt_s / 3.0;
  p_(1, 1) += q * dt_s * dt_s / 3.0;
}

void BallModel::restart(const Vec2& p_field, const Eigen::Matrix2d& r) {
  x_ << p_field.x(), p_field.y(), 0.0, 0.0;
  p_.setZero();
  p_.topLeftCorner<2, 2>() = r;
  p_(2, 2) = p_(3, 3) = params_.init_sigma_v_mps * params_.init_sigma_v_mps;
  out_.known = true;
  out_.rejected = 0;
}

void BallModel::correct(const Vec2& z, const Eigen::Matrix2d& r) {
  const Vec2 innovation = z - x_.head<2>();
  const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
  const Eigen::Matrix<double, 4, 2> k = p_.leftCols<2>() * s.inverse();
  x_ += k * innovation;
  p_ -= k * p_.topRows<2>();
  p_ = 0.5 * (p_ + p_.transpose());
}

const BallModel::Output& BallModel::update(const Input& in) {
  predict(in.t_s - t_s_);
  t_s_ = in.t_s;
  if (in.seen_robot_m && in.pose) {
    const Vec2 z = to_field(*in.pose, *in.seen_robot_m);
    const double d = in.seen_robot_m->norm();
    const double sigma = params_.sight_sigma_m + params_.sight_sigma_frac * d;
    // The pose's uncertainty moves the sighting too: position directly, the
    // heading across the line of sight by d * sigma_yaw.
    Eigen::Matrix2d r = Eigen::Matrix2d::Identity() * sigma * sigma;
    r += in.pose_covariance.topLeftCorner<2, 2>();
    const Vec2 across = Vec2(-(z.y() - in.pose->y_m), z.x() - in.pose->x_m);
    r += in.pose_covariance(2, 2) * across * across.transpose();
    if (!out_.known || out_.from_teammate) {
      restart(z, r);
    } else {
      const Vec2 innovation = z - x_.head<2>();
      const Eigen::Matrix2d s = p_.topLeftCorner<2, 2>() + r;
      const double chi2 = innovation.dot(s.inverse() * innovation);
      if (chi2 <= params_.gate_chi2) {
        correct(z, r);
        out_.rejected = 0;
      } else if (++out_.rejected >= params_.restart_after_rejects) {
        restart(z, r);
      }
    }
    if (out_.rejected == 0) {
      out_.seen_at_s = last_evidence_s_ = in.t_s;
      out_.from_teammate = false;
    }
  }
  const bool own_stale = in.t_s - out_.seen_at_s > params_.stale_s;
  if (in.heard_field_m && own_stale && in.heard_seen_at_s > last_evidence_s_) {
    restart(*in.heard_field_m,
            Eigen::Matrix2d::Identity() * params_.heard_sigma_m * params_.heard_sigma_m);
    predict(in.t_s - in.heard_seen_at_s);
    last_evidence_s_ = in.heard_seen_at_s;
    out_.from_teammate = true;
  }
  out_.position_m = x_.head<2>();
  out_.velocity_mps = x_.tail<2>();
  out_.position_covariance = p_.topLeftCorner<2, 2>();
  out_.age_s = in.t_s - last_evidence_s_;
  return out_;
}

Vec2 BallModel::predict_position(double dt_s) const {
  const double k = params_.decay_per_s;
  const double g = k > 0.0 ? (1.0 - std::exp(-k * dt_s)) / k : dt_s;
  return x_.head<2>() + g * x_.tail<2>();
}

Vec2 BallModel::rest_position() const {
  const double k = params_.decay_per_s;
  if (!(k > 0.0)) return x_.head<2>();
  return x_.head<2>() + x_.tail<2>() / k;
}

}  // namespace rc3d::soccer
