// Picks the walk parameters and builds the walk engine of walk/.
#include <variant>

#include "rc3d/agent/motion.hpp"
#include "rc3d/agent/walk_motion.hpp"
#include "rc3d/walk/params_file.hpp"

namespace rc3d::agent {
namespace {

std::string describe(const walk::ParamErrors& errors) {
  std::string text = "walk parameters:";
  for (const auto& e : errors) text += " " + walk::to_string(e) + ";";
  return text;
}

}  // namespace

std::unique_ptr<Motion> make_motion(nao::RobotType type, const std::string& walk_params,
                                    std::string& error) {
  walk::LoadedParams loaded;
  if (walk_params.empty() || walk_params == kTunedWalkParams) {
    loaded = walk::parse_walk_params(tuned_walk_params_yaml(), kTunedWalkParamsFile);
  } else if (walk_params != kPaperWalkParams) {
    loaded = walk::load_walk_params(walk_params);
  }  // else: the engine's built-in defaults, the paper's Table 1
  if (!loaded.ok()) {
    error = describe(loaded.errors);
    return nullptr;
  }
  walk::WalkParams params = loaded.params;
  params.engine.robot_type = static_cast<int>(type);
  auto created = walk::WalkEngine::create(params);
  if (auto* errors = std::get_if<walk::ParamErrors>(&created)) {
    error = describe(*errors);
    return nullptr;
  }
  error.clear();
  return std::make_unique<WalkMotion>(std::move(std::get<walk::WalkEngine>(created)), type);
}

}  // namespace rc3d::agent
