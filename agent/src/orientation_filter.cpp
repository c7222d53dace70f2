#include "rc3d/agent/orientation_filter.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "rc3d/nao/frames.hpp"

namespace rc3d::agent {
namespace {

/// Rotation taking the robot's forward axis (torso +y) to world +x when yaw = 0.
Eigen::Quaterniond heading(double yaw_rad) {
  return Eigen::Quaterniond(
      Eigen::AngleAxisd(yaw_rad - std::numbers::pi / 2.0, Eigen::Vector3d::UnitZ()));
}

/// exp map: rotation by the angle-axis vector `w`.
Eigen::Quaterniond exp_map(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

}  // namespace

AccelerometerTilt tilt_from_accelerometer(const Eigen::Vector3d& acc) {
  const double n = acc.norm();
  if (n < 1e-9) return {0.0, 0.0, 0.0};
  const Eigen::Vector3d u = acc / n;
  const nao::TrunkTilt tilt = nao::tilt_from_up_in_torso(u);
  return {tilt.pitch_rad, tilt.roll_rad, std::acos(std::clamp(u.z(), -1.0, 1.0))};
}

OrientationFilter::OrientationFilter(const Params& params) : params_(params) {
  reset();
}

void OrientationFilter::reset(double yaw_rad) {
  initial_yaw_rad_ = yaw_rad;
  q_ = heading(yaw_rad);
  bias_.setZero();
  elapsed_s_ = 0.0;
  out_ = Output{};
  refresh_output();
}

void OrientationFilter::set_yaw(double yaw_rad) {
  const double delta = yaw_rad - out_.yaw_rad;
  q_ = Eigen::Quaterniond(Eigen::AngleAxisd(delta, Eigen::Vector3d::UnitZ())) * q_;
  q_.normalize();
  refresh_output();
}

const OrientationFilter::Output& OrientationFilter::update(const Input& in, double dt_s) {
  if (!(dt_s > 0.0 && dt_s <= 1.0)) return out_;

  Eigen::Vector3d error = Eigen::Vector3d::Zero();
  double weight = 0.0;
  if (in.acc_mps2 && in.acc_mps2->allFinite()) {
    const double norm = in.acc_mps2->norm();
    const Eigen::Vector3d measured_up = *in.acc_mps2 / std::max(norm, 1e-9);
    if (!out_.initialised && norm > 0.5 * params_.gravity_mps2) {
      // First reading: take the tilt from the accelerometer, keep the heading.
      q_ = heading(initial_yaw_rad_) *
           Eigen::Quaterniond::FromTwoVectors(measured_up, Eigen::Vector3d::UnitZ());
      q_.normalize();
      out_.initialised = true;
    }
    const double rel = std::abs(norm - params_.gravity_mps2) / params_.gravity_mps2;
    weight = std::clamp(1.0 - rel / params_.acc_norm_tolerance, 0.0, 1.0);
    // ACC is one physics step older than GYR (protocol.md §5.5): it describes the
    // orientation before this cycle's rotation, i.e. the estimate before integrating GYR.
    const Eigen::Vector3d estimated_up = q_.conjugate() * Eigen::Vector3d::UnitZ();
    error = measured_up.cross(estimated_up);
  }

  const double kp = elapsed_s_ < params_.startup_s ? params_.kp_startup_radps : params_.kp_radps;
  // Learn the bias only near convergence, so a large transient (start-up, a
  // push) does not wind the integrator up.
  if (weight > 0.0 && error.norm() < params_.bias_learning_max_error) {
    bias_ -= params_.ki_radps2 * weight * error * dt_s;
    const double max_bias = params_.max_bias_radps;
    if (bias_.norm() > max_bias) bias_ *= max_bias / bias_.norm();
  }
  Eigen::Vector3d omega =
      in.gyro_radps && in.gyro_radps->allFinite() ? *in.gyro_radps : Eigen::Vector3d::Zero();
  omega = omega - bias_ + kp * weight * error;

  q_ = (q_ * exp_map(omega * dt_s)).normalized();  // body-frame rate: right multiplication
  elapsed_s_ += dt_s;
  refresh_output();
  return out_;
}

void OrientationFilter::refresh_output() {
  out_.q_world_torso = q_;
  out_.up_torso = q_.conjugate() * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d& u = out_.up_torso;
  const nao::TrunkTilt tilt = nao::tilt_from_up_in_torso(u);
  out_.pitch_rad = tilt.pitch_rad;
  out_.roll_rad = tilt.roll_rad;
  out_.tilt_rad = std::acos(std::clamp(u.z(), -1.0, 1.0));
  out_.yaw_rad = nao::heading_of(q_);
  out_.gyro_bias_radps = bias_;
}

}  // namespace rc3d::agent
