// Picks the walk parameters and builds the walk engine of walk/.
#include <filesystem>
#include <optional>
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

const BuiltinWalkSet* find_builtin(int type, std::string_view motion) {
  for (const auto& s : builtin_walk_sets())
    if (s.robot_type == type && s.motion == motion) return &s;
  return nullptr;
}

/// One set, unchecked: DIR/<motion>.yaml from a folder, else built in for `type`
/// (type 0's for a sprint set the type has none of). The base set, when neither
/// has one, is the tuned set (tuned for type 0). Empty with `error` set when a
/// sprint set is missing.
std::optional<walk::LoadedParams> load_set(std::string_view motion, const std::string& dir,
                                           int type, std::string& error) {
  const bool base = motion == "base";
  if (!dir.empty()) {
    const std::string path = std::filesystem::path(dir) / (std::string(motion) + ".yaml");
    if (std::filesystem::exists(path)) return walk::load_walk_params(path);
    if (!base) {
      error = "walk parameter folder " + dir + ": " + std::string(motion) + ".yaml is missing";
      return std::nullopt;
    }
  } else {
    const BuiltinWalkSet* s = find_builtin(type, motion);
    if (!s && !base) s = find_builtin(0, motion);
    if (s) return walk::parse_walk_params(s->yaml, s->file);
    if (!base) {
      error = "no built-in walk set walk/config/type0/" + std::string(motion) + ".yaml";
      return std::nullopt;
    }
  }
  return walk::parse_walk_params(tuned_walk_params_yaml(), kTunedWalkParamsFile);
}

/// The per-motion sets of `type` (rc3d::walk::Motion order), from the folder `dir`
/// or built in (empty dir). False with `error` set when a file is missing or bad;
/// false with `error` empty when nothing is built in.
bool load_sets(const std::string& dir, nao::RobotType type,
               std::array<walk::WalkParams, walk::kMotionCount>& sets, std::string& error) {
  if (dir.empty() && builtin_walk_sets().empty()) return false;
  const int wanted = static_cast<int>(type);
  for (std::size_t i = 0; i < walk::kMotionCount; ++i) {
    const std::string_view motion =
        i == static_cast<std::size_t>(walk::Motion::kBase) ? "base" : kWalkSetMotions[i];
    const std::optional<walk::LoadedParams> loaded = load_set(motion, dir, wanted, error);
    if (!loaded) return false;
    if (!loaded->ok()) {
      error = describe(loaded->errors);
      return false;
    }
    sets[i] = loaded->params;
    sets[i].engine.robot_type = wanted;
    if (auto errors = walk::validate(sets[i]); !errors.empty()) {
      error = describe(errors);
      return false;
    }
  }
  // The engine retunes between the sets while walking: these must agree.
  for (const auto& s : sets) {
    if (s.preview.dt_s != sets[0].preview.dt_s || s.preview.horizon_s != sets[0].preview.horizon_s) {
      error = "walk sets: preview.dt_s and preview.horizon_s must be the same in every set";
      return false;
    }
  }
  return true;
}

std::unique_ptr<Motion> make_engine(const walk::WalkParams& params, nao::RobotType type,
                                    std::optional<walk::MotionSets> sets, std::string& error) {
  auto created = walk::WalkEngine::create(params);
  if (auto* errors = std::get_if<walk::ParamErrors>(&created)) {
    error = describe(*errors);
    return nullptr;
  }
  error.clear();
  return std::make_unique<WalkMotion>(std::move(std::get<walk::WalkEngine>(created)), type,
                                      std::move(sets));
}

}  // namespace

std::unique_ptr<Motion> make_motion(nao::RobotType type, const std::string& walk_params,
                                    std::string& error) {
  const bool tuned = walk_params.empty() || walk_params == kTunedWalkParams;
  std::error_code ec;
  const bool folder = !tuned && std::filesystem::is_directory(walk_params, ec);
  if (tuned || folder) {
    std::array<walk::WalkParams, walk::kMotionCount> sets;
    if (load_sets(folder ? walk_params : "", type, sets, error))
      return make_engine(sets[static_cast<std::size_t>(walk::Motion::kBase)], type,
                         walk::MotionSets(sets, {}), error);
    if (!error.empty()) return nullptr;
  }
  walk::LoadedParams loaded;
  if (tuned) {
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
  return make_engine(params, type, std::nullopt, error);
}

}  // namespace rc3d::agent
