// parse_perception: one percept message into a typed Perception (protocol.md §4, §5).

#include "rc3d/parser/perception.hpp"

#include "perception_reader.hpp"

namespace rc3d::parser {

using namespace detail;  // the reader and the perceptors (perception_reader.hpp)

PlayMode play_mode_from_string(std::string_view name) noexcept {
  return lookup<PlayMode>(kPlayModeNames, name).value_or(PlayMode::kUnknown);
}

std::string_view to_string(PlayMode mode) noexcept {
  const auto i = static_cast<std::size_t>(mode);
  return i < kPlayModeNames.size() ? kPlayModeNames[i] : std::string_view{};
}

std::optional<FootSensor> foot_sensor_from_string(std::string_view name) noexcept {
  return lookup<FootSensor>(kFootSensorNames, name);
}

std::optional<Landmark> landmark_from_string(std::string_view name) noexcept {
  return lookup<Landmark>(kLandmarkNames, name);
}

std::optional<BodyPart> body_part_from_string(std::string_view name) noexcept {
  return lookup<BodyPart>(kBodyPartNames, name);
}

void Vision::clear() noexcept {
  landmarks.fill(std::nullopt);
  players.clear();
  lines.clear();
  dropped_lines = 0;
  players_before_landmarks = 0;
  my_pos_m.reset();
  my_orien_rad.reset();
  ball_pos_m.reset();
}

int Perception::joint_count() const noexcept {
  int count = 0;
  for (const auto& angle : joint_angle_rad) count += angle.has_value() ? 1 : 0;
  return count;
}

void Perception::clear() noexcept {
  time_s.reset();
  game_state.reset();
  hear.clear();
  gyro_radps.reset();
  acc_mps2.reset();
  joint_angle_rad.fill(std::nullopt);
  foot_pressure.fill(std::nullopt);
  touch.clear();
  has_vision = false;
  vision.clear();
  agent_state.reset();
  unknown_perceptors = 0;
}

Status parse_perception(std::string_view msg, Perception& out) {
  out.clear();
  Reader r(msg);
  for (std::size_t predicates = 0;; ++predicates) {
    const Token t = r.next();
    if (t.kind == TokenKind::kEnd) {
      if (predicates == 0) return ParseError{t.offset, "message without predicates"};
      return {};
    }
    if (t.kind != TokenKind::kOpen) {
      r.fail_token(t, "expected '(' to start a predicate");
      return r.error();
    }
    const std::size_t start = t.offset;
    std::string_view name;
    if (!r.atom(name, "expected a predicate name")) return r.error();
    bool ok = true;
    if (is(name, "HJ")) {
      ok = read_hinge(r, start, out);
    } else if (is(name, "FRP")) {
      ok = read_frp(r, start, out);
    } else if (is(name, "time")) {
      ok = read_time(r, start, out);
    } else if (is(name, "GS")) {
      ok = read_game_state(r, start, out);
    } else if (is(name, "GYR")) {
      ok = read_vector_sensor(r, start, "rt", out.gyro_radps, true);
    } else if (is(name, "ACC")) {
      ok = read_vector_sensor(r, start, "a", out.acc_mps2, false);
    } else if (is(name, "See")) {
      ok = read_see(r, out);
    } else if (is(name, "hear")) {
      ok = read_hear(r, start, out);
    } else if (is(name, "TCH")) {
      ok = read_touch(r, start, out);
    } else if (is(name, "AgentState")) {
      ok = read_agent_state(r, out);
    } else {
      ++out.unknown_perceptors;
      ok = r.skip_rest();
    }
    if (!ok) return r.error();
  }
}

}  // namespace rc3d::parser
