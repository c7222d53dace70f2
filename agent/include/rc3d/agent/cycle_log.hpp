#pragma once
// The agent's per-cycle CSV log (rc3d-agent --log): one row per cycle with the
// trunk, the IMU, the walk command, contacts, the pose estimates, the walk's
// CoM, ZMP and feet, the think time and the active motion. Every column is one
// entry of one table (name, format, value), so the header and the rows cannot
// drift apart. The column names are read by the Python runner and plots.

#include <fstream>
#include <string>
#include <vector>

#include "rc3d/agent/field_pose.hpp"
#include "rc3d/agent/localizer.hpp"
#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/world_model.hpp"
#include "rc3d/nao/walk_command.hpp"

namespace rc3d::agent {

/// Everything one row is made from.
struct CycleRow {
  const WorldState& world;
  double t_s;  ///< scenario time (0 before PlayOn), s
  const nao::WalkCommand& command;
  const Pose2& estimate;  ///< the pose the behaviour uses, field F
  const Pose2& odometry;  ///< walk odometry from the beam pose, field F
  const Localizer::Output& localizer;
  const MotionDebug& motion;
  double think_ms;
  ActiveMotion active;
};

/// The column names in order.
std::vector<std::string> cycle_log_columns();
/// The header line, with its newline.
std::string cycle_log_header();
/// One row, with its newline.
std::string cycle_log_row(const CycleRow& row);

class CycleLog {
 public:
  /// Opens `path` and writes the header; false if the file cannot be written.
  bool open(const std::string& path);
  bool is_open() const { return out_.is_open(); }
  void row(const CycleRow& row) { out_ << cycle_log_row(row); }

 private:
  std::ofstream out_;
};

}  // namespace rc3d::agent
