#pragma once
// Motion backed by rc3d::walk::WalkEngine (only built when walk/ provides it).

#include <string>

#include "rc3d/agent/motion.hpp"
#include "rc3d/walk/walk_engine.hpp"

namespace rc3d::agent {

class WalkMotion final : public Motion {
 public:
  WalkMotion(walk::WalkEngine engine, nao::RobotType type);
  MotionOutput update(const MotionInput& input, double dt_s) override;
  void reset() override { engine_.reset(); }
  std::string name() const override { return "walk engine (Shafii et al., walk/)"; }
  bool write_preview_gains(const std::string& path) const override;

 private:
  walk::WalkEngine engine_;
  int joint_count_;
};

}  // namespace rc3d::agent
