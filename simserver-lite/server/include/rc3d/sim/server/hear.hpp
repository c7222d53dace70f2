#pragma once
// Say/hear rules of the real server (protocol.md §5.9): range, per-listener
// capacity for teammates and opponents, direction in the listener's team frame.

#include <Eigen/Core>

#include "rc3d/sim/server/game_state.hpp"

#include <algorithm>
#include <cmath>

namespace rc3d::sim::server {

/// Hearing range around the speaker's torso, m.
inline constexpr double kHearRange_m = 50.0;

/// One listener's hearing capacity (upstream AgentState: max 2, +1 per hear
/// perceptor call, -2 per accepted message), one budget for teammates and one for
/// opponents: at most one message of each kind every 2 cycles.
class HearBudget {
 public:
  static constexpr int kMax = 2;
  static constexpr int kCost = 2;

  /// A message arrives; true (and the budget is spent) if it can be heard.
  bool try_accept(bool teammate) {
    int& cap = teammate ? mate_ : opponent_;
    if (cap < kCost) return false;
    cap -= kCost;
    return true;
  }
  /// The hear perceptor ran (once per cycle, at EndCycle).
  void tick() {
    mate_ = std::min(kMax, mate_ + 1);
    opponent_ = std::min(kMax, opponent_ + 1);
  }

 private:
  int mate_ = kMax;
  int opponent_ = kMax;
};

/// Direction of the speaker as the listener hears it (§5.9): atan2 of (speaker
/// torso - listener torso) in the listener team's field frame (x and y negated
/// for the right team), rad. Not relative to the listener's body or head.
inline double hear_direction_rad(Team listener_team, const Eigen::Vector3d& p_speaker_world_m,
                                 const Eigen::Vector3d& p_listener_world_m) {
  Eigen::Vector3d d = p_speaker_world_m - p_listener_world_m;
  if (listener_team == Team::kRight) d = -d;
  return std::atan2(d.y(), d.x());
}

/// True if the listener is within kHearRange_m of the speaker (3-D distance).
inline bool in_hear_range(const Eigen::Vector3d& p_speaker_world_m,
                          const Eigen::Vector3d& p_listener_world_m) {
  return (p_speaker_world_m - p_listener_world_m).norm() <= kHearRange_m;
}

}  // namespace rc3d::sim::server
