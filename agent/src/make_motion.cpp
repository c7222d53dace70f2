// Picks the motion: the walk engine of walk/ once it is built (RC3D_HAVE_WALK),
// otherwise the stand-still PD.
#include "rc3d/agent/motion.hpp"

namespace rc3d::agent {

std::unique_ptr<Motion> make_motion(nao::RobotType /*type*/) {
  return std::make_unique<StandMotion>();
}

bool have_walk_engine() {
  return false;
}

}  // namespace rc3d::agent
