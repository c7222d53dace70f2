// The per-cycle CSV log as one table of columns (cycle_log.hpp).
#include "rc3d/agent/cycle_log.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string_view>

#include "rc3d/parser/perception.hpp"

namespace rc3d::agent {
namespace {

using RealOf = double (*)(const CycleRow&);
using WholeOf = int (*)(const CycleRow&);
using TextOf = std::string_view (*)(const CycleRow&);

/// One column: its name and how its value is printed. Exactly one of real,
/// whole and text is set; a real prints with `decimals` places ("%.Nf").
struct Column {
  std::string_view name;
  int decimals = 0;
  RealOf real = nullptr;
  WholeOf whole = nullptr;
  TextOf text = nullptr;
};

constexpr Column real(std::string_view name, int decimals, RealOf value) {
  return {name, decimals, value, nullptr, nullptr};
}
constexpr Column whole(std::string_view name, WholeOf value) {
  return {name, 0, nullptr, value, nullptr};
}
constexpr Column text(std::string_view name, TextOf value) {
  return {name, 0, nullptr, nullptr, value};
}

using R = const CycleRow&;

// clang-format off
constexpr std::array kColumns{
    real("server_time_s", 3, [](R r) { return r.world.server_time_s; }),
    real("t_s", 3, [](R r) { return r.t_s; }),
    text("play_mode", [](R r) { return parser::to_string(r.world.game.play_mode); }),
    real("roll_rad", 5, [](R r) { return r.world.trunk.roll_rad; }),
    real("pitch_rad", 5, [](R r) { return r.world.trunk.pitch_rad; }),
    real("yaw_rad", 5, [](R r) { return r.world.trunk.yaw_rad; }),
    real("tilt_rad", 5, [](R r) { return r.world.trunk.tilt_rad; }),
    real("gyro_x_radps", 4, [](R r) { return r.world.gyro_radps.x(); }),
    real("gyro_y_radps", 4, [](R r) { return r.world.gyro_radps.y(); }),
    real("gyro_z_radps", 4, [](R r) { return r.world.gyro_radps.z(); }),
    real("acc_x_mps2", 3, [](R r) { return r.world.acc_mps2.x(); }),
    real("acc_y_mps2", 3, [](R r) { return r.world.acc_mps2.y(); }),
    real("acc_z_mps2", 3, [](R r) { return r.world.acc_mps2.z(); }),
    real("cmd_vx_mps", 4, [](R r) { return r.command.vx_mps; }),
    real("cmd_vy_mps", 4, [](R r) { return r.command.vy_mps; }),
    // The Python side reads this name; the value is rad/s (omega_radps).
    real("cmd_omega_radps", 4, [](R r) { return r.command.omega_radps; }),
    whole("contact_left",
          [](R r) -> int { return r.world.foot(parser::FootSensor::kLeftFoot).in_contact; }),
    whole("contact_right",
          [](R r) -> int { return r.world.foot(parser::FootSensor::kRightFoot).in_contact; }),
    whole("fall_state", [](R r) { return static_cast<int>(r.world.fall.state); }),
    real("est_x_m", 4, [](R r) { return r.estimate.x_m; }),
    real("est_y_m", 4, [](R r) { return r.estimate.y_m; }),
    real("est_yaw_rad", 4, [](R r) { return r.estimate.yaw_rad; }),
    real("com_x_m", 5, [](R r) { return r.motion.com_m.x(); }),
    real("com_y_m", 5, [](R r) { return r.motion.com_m.y(); }),
    real("zmp_ref_x_m", 5, [](R r) { return r.motion.zmp_ref_m.x(); }),
    real("zmp_ref_y_m", 5, [](R r) { return r.motion.zmp_ref_m.y(); }),
    real("zmp_x_m", 5, [](R r) { return r.motion.zmp_model_m.x(); }),
    real("zmp_y_m", 5, [](R r) { return r.motion.zmp_model_m.y(); }),
    real("left_foot_x_m", 5, [](R r) { return r.motion.left_foot_m.x(); }),
    real("left_foot_y_m", 5, [](R r) { return r.motion.left_foot_m.y(); }),
    real("right_foot_x_m", 5, [](R r) { return r.motion.right_foot_m.x(); }),
    real("right_foot_y_m", 5, [](R r) { return r.motion.right_foot_m.y(); }),
    whole("support", [](R r) { return r.motion.support; }),
    real("think_ms", 4, [](R r) { return r.think_ms; }),
    real("odo_x_m", 4, [](R r) { return r.odometry.x_m; }),
    real("odo_y_m", 4, [](R r) { return r.odometry.y_m; }),
    real("odo_yaw_rad", 4, [](R r) { return r.odometry.yaw_rad; }),
    real("loc_x_m", 4, [](R r) { return r.localizer.pose.x_m; }),
    real("loc_y_m", 4, [](R r) { return r.localizer.pose.y_m; }),
    real("loc_yaw_rad", 4, [](R r) { return r.localizer.pose.yaw_rad; }),
    real("loc_sigma_xy_m", 4, [](R r) {
      const Eigen::Matrix3d& c = r.localizer.covariance;
      return std::sqrt(std::max(0.0, 0.5 * (c(0, 0) + c(1, 1))));
    }),
    whole("loc_landmarks", [](R r) { return r.localizer.landmarks_used; }),
    whole("loc_line_points", [](R r) { return r.localizer.line_points_used; }),
    real("head_yaw_rad", 4, [](R r) { return r.world.joint(nao::JointId::kHeadYaw); }),
    text("motion", [](R r) { return to_string(r.active); }),
};
// clang-format on

void append_value(const Column& c, const CycleRow& row, std::string& line) {
  char buf[512];
  int n = 0;
  if (c.real != nullptr)
    n = std::snprintf(buf, sizeof buf, "%.*f", c.decimals, c.real(row));
  else if (c.whole != nullptr)
    n = std::snprintf(buf, sizeof buf, "%d", c.whole(row));
  else
    line += c.text(row);
  if (n > 0) line.append(buf, static_cast<std::size_t>(std::min<int>(n, sizeof buf - 1)));
}

}  // namespace

std::vector<std::string> cycle_log_columns() {
  std::vector<std::string> names;
  for (const Column& c : kColumns) names.emplace_back(c.name);
  return names;
}

std::string cycle_log_header() {
  std::string line;
  for (const Column& c : kColumns) {
    if (!line.empty()) line += ',';
    line += c.name;
  }
  return line + '\n';
}

std::string cycle_log_row(const CycleRow& row) {
  std::string line;
  for (std::size_t i = 0; i < kColumns.size(); ++i) {
    if (i > 0) line += ',';
    append_value(kColumns[i], row, line);
  }
  return line + '\n';
}

bool CycleLog::open(const std::string& path) {
  out_.open(path);
  if (!out_) return false;
  out_ << cycle_log_header();
  return true;
}

}  // namespace rc3d::agent
