#include "rc3d/scenario/scenario.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <numbers>
#include <set>
#include <sstream>

#ifndef RC3D_SCENARIO_DIR
#define RC3D_SCENARIO_DIR ""
#endif

namespace rc3d::scenario {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kMaxDurationS = 3600.0;
constexpr double kMaxSpeedMps = 2.0;  // far above any NAO walk: catches unit mistakes
constexpr double kMaxTurnDps = 720.0;
// Beam is clamped to the own half by the server (protocol.md §6.2).
constexpr double kBeamMinX = -15.0, kBeamMaxX = 0.0, kBeamMaxAbsY = 10.0;

/// Thrown inside this file only, turned into a ScenarioError at the boundary.
struct Invalid {
  int line;
  std::string reason;
};

int line_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  return mark.line >= 0 ? mark.line + 1 : 0;
}

[[noreturn]] void fail(const YAML::Node& node, std::string reason) {
  throw Invalid{line_of(node), std::move(reason)};
}

void check_keys(const YAML::Node& map, const std::string& where,
                const std::set<std::string>& allowed) {
  if (!map.IsMap()) fail(map, where + " must be a mapping");
  for (const auto& kv : map) {
    const auto key = kv.first.as<std::string>();
    if (!allowed.contains(key)) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      fail(kv.first, "unknown key '" + key + "' in " + where + " (allowed: " + list + ")");
    }
  }
}

double number(const YAML::Node& node, const std::string& key, double lo, double hi) {
  if (!node.IsScalar()) fail(node, "'" + key + "' must be a number");
  double value = 0.0;
  try {
    value = node.as<double>();
  } catch (const YAML::Exception&) {
    fail(node, "'" + key + "' must be a number, got '" + node.Scalar() + "'");
  }
  if (!std::isfinite(value)) fail(node, "'" + key + "' must be finite");
  if (value < lo || value > hi) {
    std::ostringstream os;
    os << "'" << key << "' = " << value << " is outside [" << lo << ", " << hi << "]";
    fail(node, os.str());
  }
  return value;
}

double optional_number(const YAML::Node& map, const std::string& key, double fallback, double lo,
                       double hi) {
  const YAML::Node node = map[key];
  return node ? number(node, key, lo, hi) : fallback;
}

double required_number(const YAML::Node& map, const std::string& key, double lo, double hi,
                       const std::string& where) {
  const YAML::Node node = map[key];
  if (!node) fail(map, "missing '" + key + "' in " + where);
  return number(node, key, lo, hi);
}

std::string text(const YAML::Node& node, const std::string& key) {
  if (!node.IsScalar()) fail(node, "'" + key + "' must be text");
  return node.Scalar();
}

/// `direction: front | back` of a fall entry (required).
FallDirection parse_fall_direction(const YAML::Node& entry) {
  const YAML::Node d = entry["direction"];
  if (!d) fail(entry, "action 'fall' needs 'direction' (front or back)");
  const std::string name = text(d, "direction");
  if (name == "front") return FallDirection::kFront;
  if (name == "back") return FallDirection::kBack;
  fail(d, "unknown fall direction '" + name + "' (allowed: front, back)");
}

/// `kick: {foot: left|right, distance_m, direction_deg}` of a kick entry (required).
KickSpec parse_kick(const YAML::Node& entry) {
  const YAML::Node k = entry["kick"];
  if (!k) fail(entry, "action 'kick' needs 'kick: {foot: left|right}'");
  check_keys(k, "kick", {"foot", "distance_m", "direction_deg"});
  KickSpec spec;
  if (!k["foot"]) fail(k, "missing 'foot' (left or right) in kick");
  const std::string foot = text(k["foot"], "foot");
  if (foot != "left" && foot != "right")
    fail(k["foot"], "unknown foot '" + foot + "' (allowed: left, right)");
  spec.right_foot = foot == "right";
  if (const YAML::Node d = k["distance_m"]) spec.distance_m = number(d, "distance_m", 0.5, 40.0);
  spec.direction_rad = optional_number(k, "direction_deg", 0.0, -90.0, 90.0) * kDegToRad;
  return spec;
}

OnFall parse_on_fall(const YAML::Node& node) {
  const std::string name = text(node, "on_fall");
  if (name == "get_up") return OnFall::kGetUp;
  if (name == "stop") return OnFall::kStop;
  fail(node, "unknown on_fall '" + name + "' (allowed: get_up, stop)");
}

TimelineEntry parse_entry(const YAML::Node& node, double duration_s) {
  check_keys(node, "a timeline entry",
             {"t_s", "vx_mps", "vy_mps", "omega_dps", "action", "direction", "kick"});
  TimelineEntry entry;
  entry.line = line_of(node);
  entry.t_s = required_number(node, "t_s", 0.0, duration_s, "a timeline entry");
  if (const YAML::Node action = node["action"]) {
    const std::string name = text(action, "action");
    if (name == "walk") {
      entry.action = Action::kWalk;
    } else if (name == "stop") {
      entry.action = Action::kWalk;
    } else if (name == "go_to_start") {
      entry.action = Action::kGoToStart;
    } else if (name == "fall") {
      entry.action = Action::kFall;
      entry.fall_direction = parse_fall_direction(node);
    } else if (name == "kick") {
      entry.action = Action::kKick;
      entry.kick = parse_kick(node);
    } else {
      fail(action, "unknown action '" + name + "' (allowed: walk, stop, go_to_start, fall, kick)");
    }
    if (name != "walk" && name != "fall" && (node["vx_mps"] || node["vy_mps"] || node["omega_dps"]))
      fail(node, "action '" + name + "' takes no vx_mps/vy_mps/omega_dps");
  }
  if (entry.action != Action::kFall && node["direction"])
    fail(node["direction"], "'direction' belongs to action 'fall' only");
  if (entry.action != Action::kKick && node["kick"])
    fail(node["kick"], "'kick' belongs to action 'kick' only");
  entry.command.vx_mps = optional_number(node, "vx_mps", 0.0, -kMaxSpeedMps, kMaxSpeedMps);
  entry.command.vy_mps = optional_number(node, "vy_mps", 0.0, -kMaxSpeedMps, kMaxSpeedMps);
  entry.command.omega_radps =
      optional_number(node, "omega_dps", 0.0, -kMaxTurnDps, kMaxTurnDps) * kDegToRad;
  return entry;
}

constexpr double kMaxPushImpulseNs = 100.0;  // far above a NAO's limit: catches unit mistakes

bool is_push(const YAML::Node& node) {
  return node.IsMap() && node["action"] && node["action"].IsScalar() &&
         node["action"].Scalar() == "push";
}

/// `{t_s, action: push, push: {dir_deg, impulse_ns, frame: robot|world}}`.
Push parse_push(const YAML::Node& node, double duration_s) {
  check_keys(node, "a push entry", {"t_s", "action", "push"});
  Push p;
  p.line = line_of(node);
  p.t_s = required_number(node, "t_s", 0.0, duration_s, "a push entry");
  const YAML::Node push = node["push"];
  if (!push) fail(node, "action 'push' needs 'push: {dir_deg, impulse_ns}'");
  check_keys(push, "push", {"dir_deg", "impulse_ns", "frame"});
  p.dir_rad = required_number(push, "dir_deg", -360.0, 360.0, "push") * kDegToRad;
  p.impulse_ns = required_number(push, "impulse_ns", 0.0, kMaxPushImpulseNs, "push");
  if (p.impulse_ns <= 0.0) fail(push["impulse_ns"], "'impulse_ns' must be positive");
  if (const YAML::Node frame = push["frame"]) {
    const std::string name = text(frame, "frame");
    if (name != "robot" && name != "world")
      fail(frame, "unknown push frame '" + name + "' (allowed: robot, world)");
    p.robot_frame = name == "robot";
  }
  return p;
}

Measure parse_measure(const YAML::Node& node, double duration_s) {
  check_keys(node, "measure",
             {"speed", "turn", "return_to_start", "min_distance_m", "stand_at_end"});
  Measure m;
  if (const YAML::Node speed = node["speed"]) {
    check_keys(speed, "measure.speed", {"from_s", "to_s"});
    const double from = required_number(speed, "from_s", 0.0, duration_s, "measure.speed");
    const double to = required_number(speed, "to_s", 0.0, duration_s, "measure.speed");
    if (to <= from) fail(speed, "measure.speed: to_s must be after from_s");
    m.speed_window_s = {from, to};
  }
  if (const YAML::Node turn = node["turn"]) {
    check_keys(turn, "measure.turn", {"turns", "from_s"});
    m.turns = static_cast<int>(required_number(turn, "turns", 1, 100, "measure.turn"));
    if (turn["turns"].as<double>() != *m.turns) fail(turn["turns"], "'turns' must be whole");
    m.turn_from_s = optional_number(turn, "from_s", 0.0, 0.0, duration_s);
  }
  if (const YAML::Node back = node["return_to_start"]) {
    check_keys(back, "measure.return_to_start", {"max_error_m"});
    m.return_to_start_max_error_m =
        required_number(back, "max_error_m", 0.0, 30.0, "measure.return_to_start");
  }
  if (const YAML::Node d = node["min_distance_m"])
    m.min_distance_m = number(d, "min_distance_m", 0, 100);
  if (const YAML::Node s = node["stand_at_end"]) {
    try {
      m.stand_at_end = s.as<bool>();
    } catch (const YAML::Exception&) {
      fail(s, "'stand_at_end' must be true or false");
    }
  }
  return m;
}

Scenario parse_root(const YAML::Node& root, const std::string& file) {
  if (!root || root.IsNull()) throw Invalid{1, "empty scenario file"};
  check_keys(root, "the scenario",
             {"name", "description", "robot_type", "start", "duration_s", "timeline", "measure",
              "on_fall", "ball"});
  Scenario s;
  s.source_path = file;
  s.name = root["name"] ? text(root["name"], "name") : std::filesystem::path(file).stem().string();
  if (root["description"]) s.description = text(root["description"], "description");
  if (const YAML::Node type = root["robot_type"]) {
    const double t = number(type, "robot_type", 0, nao::kRobotTypeCount - 1);
    if (t != std::floor(t)) fail(type, "'robot_type' must be a whole number 0-4");
    s.robot_type = *nao::robot_type_from_int(static_cast<int>(t));
  }
  s.duration_s = required_number(root, "duration_s", 0.0, kMaxDurationS, "the scenario");
  if (s.duration_s <= 0.0) fail(root["duration_s"], "'duration_s' must be positive");
  if (const YAML::Node start = root["start"]) {
    check_keys(start, "start", {"x_m", "y_m", "rot_deg"});
    s.start.x_m = optional_number(start, "x_m", s.start.x_m, kBeamMinX, kBeamMaxX);
    s.start.y_m = optional_number(start, "y_m", s.start.y_m, -kBeamMaxAbsY, kBeamMaxAbsY);
    s.start.rot_rad = optional_number(start, "rot_deg", 0.0, -180.0, 180.0) * kDegToRad;
  }
  const YAML::Node timeline = root["timeline"];
  if (!timeline) fail(root, "missing 'timeline'");
  if (!timeline.IsSequence() || timeline.size() == 0)
    fail(timeline, "'timeline' must be a non-empty list of entries");
  for (const auto& node : timeline) {
    if (is_push(node)) {
      Push push = parse_push(node, s.duration_s);
      if (!s.pushes.empty() && push.t_s <= s.pushes.back().t_s)
        fail(node, "push times must increase (t_s after the previous push's)");
      s.pushes.push_back(push);
      continue;
    }
    TimelineEntry entry = parse_entry(node, s.duration_s);
    if (!s.timeline.empty() && entry.t_s <= s.timeline.back().t_s)
      fail(node, "timeline times must increase (t_s after the previous entry's)");
    s.timeline.push_back(entry);
  }
  if (s.timeline.empty()) fail(timeline, "'timeline' needs an entry that is not a push");
  if (const YAML::Node measure = root["measure"]) s.measure = parse_measure(measure, s.duration_s);
  if (const YAML::Node on_fall = root["on_fall"]) s.on_fall = parse_on_fall(on_fall);
  if (const YAML::Node ball = root["ball"]) {
    check_keys(ball, "ball", {"forward_m", "left_m"});
    s.ball = BallPlacement{optional_number(ball, "forward_m", 0.0, -5.0, 5.0),
                           optional_number(ball, "left_m", 0.0, -5.0, 5.0)};
  }
  return s;
}

void json_string(std::ostringstream& os, std::string_view v) {
  os << '"';
  for (const char c : v) {
    if (c == '"' || c == '\\') {
      os << '\\' << c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      os << "\\u" << std::hex << std::setw(4) << std::setfill('0') << static_cast<int>(c)
         << std::dec << std::setfill(' ');
    } else {
      os << c;
    }
  }
  os << '"';
}

}  // namespace

std::string ScenarioError::message() const {
  std::ostringstream os;
  os << file;
  if (line > 0) os << ':' << line;
  os << ": " << reason;
  return os.str();
}

LoadResult parse_scenario(std::string_view text_in, const std::string& file) {
  try {
    const YAML::Node root = YAML::Load(std::string(text_in));
    return parse_root(root, file);
  } catch (const Invalid& e) {
    return ScenarioError{file, e.line, e.reason};
  } catch (const YAML::ParserException& e) {
    return ScenarioError{file, e.mark.line + 1, "YAML syntax: " + e.msg};
  } catch (const YAML::Exception& e) {
    return ScenarioError{file, e.mark.line >= 0 ? e.mark.line + 1 : 0, e.msg};
  }
}

LoadResult load_scenario_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return ScenarioError{path, 0, "cannot open the scenario file"};
  std::ostringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path);
}

std::string bundled_scenario_dir() {
  if (const char* env = std::getenv("RC3D_SCENARIO_DIR"); env != nullptr && *env != '\0')
    return env;
  return RC3D_SCENARIO_DIR;
}

std::string resolve_scenario_path(const std::string& name_or_path) {
  namespace fs = std::filesystem;
  const bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                               name_or_path.ends_with(".yaml") || name_or_path.ends_with(".yml");
  if (looks_like_path || fs::exists(name_or_path)) return name_or_path;
  return (fs::path(bundled_scenario_dir()) / (name_or_path + ".yaml")).string();
}

LoadResult load_scenario(const std::string& name_or_path) {
  const std::string path = resolve_scenario_path(name_or_path);
  if (!std::filesystem::exists(path)) {
    if (path != name_or_path)
      return ScenarioError{name_or_path, 0,
                           "no such scenario (looked for " + path + "; bundled ones are in " +
                               bundled_scenario_dir() + ")"};
    return ScenarioError{path, 0, "no such file"};
  }
  return load_scenario_file(path);
}

const TimelineEntry* entry_at(const Scenario& scenario, double t_s) {
  const TimelineEntry* active = nullptr;
  for (const auto& entry : scenario.timeline) {
    if (entry.t_s > t_s) break;
    active = &entry;
  }
  return active;
}

std::string to_json(const Scenario& s) {
  std::ostringstream os;
  os << std::setprecision(10);
  os << "{\"name\": ";
  json_string(os, s.name);
  os << ", \"description\": ";
  json_string(os, s.description);
  os << ", \"source_path\": ";
  json_string(os, s.source_path);
  os << ", \"robot_type\": " << static_cast<int>(s.robot_type)
     << ", \"duration_s\": " << s.duration_s << ", \"start\": {\"x_m\": " << s.start.x_m
     << ", \"y_m\": " << s.start.y_m << ", \"rot_rad\": " << s.start.rot_rad
     << ", \"rot_deg\": " << s.start.rot_rad / kDegToRad << "}, \"on_fall\": \""
     << (s.on_fall == OnFall::kStop ? "stop" : "get_up") << "\", \"timeline\": [";
  for (std::size_t i = 0; i < s.timeline.size(); ++i) {
    const auto& e = s.timeline[i];
    os << (i ? ", " : "") << "{\"t_s\": " << e.t_s << ", \"action\": \""
       << (e.action == Action::kGoToStart ? "go_to_start"
           : e.action == Action::kFall    ? "fall"
           : e.action == Action::kKick    ? "kick"
                                          : "walk")
       << "\", ";
    if (e.action == Action::kKick) {
      os << "\"kick\": {\"foot\": \"" << (e.kick.right_foot ? "right" : "left")
         << "\", \"direction_rad\": " << e.kick.direction_rad;
      if (e.kick.distance_m) os << ", \"distance_m\": " << *e.kick.distance_m;
      os << "}, ";
    }
    if (e.action == Action::kFall)
      os << "\"direction\": \"" << (e.fall_direction == FallDirection::kBack ? "back" : "front")
         << "\", ";
    os << "\"vx_mps\": " << e.command.vx_mps << ", \"vy_mps\": " << e.command.vy_mps
       << ", \"omega_radps\": " << e.command.omega_radps
       << ", \"omega_dps\": " << e.command.omega_radps / kDegToRad << "}";
  }
  os << "], \"kickoff\": {\"at_start_radius_m\": " << KickoffRule::kAtStartRadius_m
     << ", \"settle_s\": " << KickoffRule::kSettle_s << "}, ";
  if (s.ball)
    os << "\"ball\": {\"forward_m\": " << s.ball->forward_m << ", \"left_m\": " << s.ball->left_m
       << "}, ";
  os << "\"pushes\": [";
  for (std::size_t i = 0; i < s.pushes.size(); ++i) {
    const auto& p = s.pushes[i];
    os << (i ? ", " : "") << "{\"t_s\": " << p.t_s << ", \"dir_rad\": " << p.dir_rad
       << ", \"dir_deg\": " << p.dir_rad / kDegToRad << ", \"impulse_ns\": " << p.impulse_ns
       << ", \"frame\": \"" << (p.robot_frame ? "robot" : "world") << "\", \"line\": " << p.line
       << "}";
  }
  os << "], \"measure\": {";
  const Measure& m = s.measure;
  bool first = true;
  const auto key = [&](const char* k) {
    os << (first ? "" : ", ") << '"' << k << "\": ";
    first = false;
  };
  if (m.speed_window_s) {
    key("speed");
    os << "{\"from_s\": " << m.speed_window_s->first << ", \"to_s\": " << m.speed_window_s->second
       << "}";
  }
  if (m.turns) {
    key("turn");
    os << "{\"turns\": " << *m.turns << ", \"from_s\": " << m.turn_from_s << "}";
  }
  if (m.return_to_start_max_error_m) {
    key("return_to_start");
    os << "{\"max_error_m\": " << *m.return_to_start_max_error_m << "}";
  }
  if (m.min_distance_m) {
    key("min_distance_m");
    os << *m.min_distance_m;
  }
  key("stand_at_end");
  os << (m.stand_at_end ? "true" : "false");
  os << "}}";
  return os.str();
}

}  // namespace rc3d::scenario
