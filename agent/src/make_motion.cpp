// Picks the motion: the walk engine of walk/ once it is built (RC3D_HAVE_WALK),
// otherwise the stand-still PD.
#include "rc3d/agent/motion.hpp"

#ifdef RC3D_HAVE_WALK
#include <variant>

#include "rc3d/agent/walk_motion.hpp"
#include "rc3d/walk/params_file.hpp"
#endif

namespace rc3d::agent {

std::unique_ptr<Motion> make_motion(nao::RobotType type, const std::string& walk_params_path,
                                    std::string& error) {
#ifdef RC3D_HAVE_WALK
  walk::WalkParams params;
  if (!walk_params_path.empty()) {
    walk::LoadedParams loaded = walk::load_walk_params(walk_params_path);
    if (!loaded.ok()) {
      error = "walk parameters:";
      for (const auto& e : loaded.errors)
        error += " " + (e.file.empty() ? walk_params_path : e.file) + ": " + e.key + ": " +
                 e.message + ";";
      return nullptr;
    }
    params = loaded.params;
  }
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
  if (!walk_params_path.empty()) {
    error = "--walk-params " + walk_params_path + ": this build has no walk engine";
    return nullptr;
  }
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
