#pragma once
// Motion backed by rc3d::walk::WalkEngine, with one parameter set or the
// per-motion sets of rc3d/walk/motion_sets.hpp blended by the walk vector.

#include <optional>
#include <string>

#include "rc3d/agent/motion.hpp"
#include "rc3d/walk/motion_sets.hpp"
#include "rc3d/walk/walk_engine.hpp"

namespace rc3d::agent {

class WalkMotion final : public Motion {
 public:
  /// `sets`: per-motion sets to blend (the engine starts with the base one);
  /// nullopt = the engine's own parameters throughout.
  WalkMotion(walk::WalkEngine engine, nao::RobotType type,
             std::optional<walk::MotionSets> sets = std::nullopt);
  MotionOutput update(const MotionInput& input, double dt_s) override;
  void reset() override;
  std::string name() const override;
  bool write_preview_gains(const std::string& path) const override;

 private:
  walk::WalkEngine engine_;
  int joint_count_;
  std::optional<walk::MotionSets> sets_;
  bool standing_ = true;  ///< the engine stood at the last update
  walk::WalkCommand walking_vector_;  ///< the planner's walk vector at the last update
};

}  // namespace rc3d::agent
