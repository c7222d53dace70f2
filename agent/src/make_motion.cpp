// Picks the motion: the walk engine of walk/ once it is built (RC3D_HAVE_WALK),
// otherwise the stand-still PD.
#include "rc3d/agent/motion.hpp"

#ifdef RC3D_HAVE_WALK
#include <variant>

#include "rc3d/agent/walk_motion.hpp"
#endif

namespace rc3d::agent {

std::unique_ptr<Motion> make_motion(nao::RobotType type, std::string& error) {
#ifdef RC3D_HAVE_WALK
  walk::WalkParams params;
  params.engine.robot_type = static_cast<int>(type);
  auto created = walk::WalkEngine::create(params);
  if (auto* errors = std::get_if<walk::ParamErrors>(&created)) {
    error = "walk parameters:";
    for (const auto& e : *errors) error += " " + e.key + ": " + e.message + ";";
    return nullptr;
  }
  return std::make_unique<WalkMotion>(std::move(std::get<walk::WalkEngine>(created)), type);
#else
  (void)type;
  error.clear();
  return std::make_unique<StandMotion>();
#endif
}

bool have_walk_engine() {
#ifdef RC3D_HAVE_WALK
  return true;
#else
  return false;
#endif
}

}  // namespace rc3d::agent
