// The body's sensors and the game's state in a percept: time, GS, hear, GYR, ACC, HJ,
// FRP, TCH, AgentState (protocol.md §5).

#include "perception_reader.hpp"

namespace rc3d::parser::detail {
namespace {

/// HJ names are <group><digit>: hj1-2, raj1-4, laj1-4, rlj1-7, llj1-7. This table,
/// derived from nao::kJointNames at compile time, maps (group, digit) to a joint.
constexpr int hinge_group(std::string_view name) {
  if (name.size() == 3 && name[0] == 'h' && name[1] == 'j') return 0;
  if (name.size() != 4 || name[2] != 'j') return -1;
  if (name[0] == 'r' && name[1] == 'a') return 1;
  if (name[0] == 'l' && name[1] == 'a') return 2;
  if (name[0] == 'r' && name[1] == 'l') return 3;
  if (name[0] == 'l' && name[1] == 'l') return 4;
  return -1;
}
using HingeTable = std::array<std::array<std::int8_t, 10>, 5>;
constexpr HingeTable make_hinge_table() {
  HingeTable table{};
  for (auto& row : table) row.fill(-1);
  for (const auto& joint : nao::kJointNames) {
    const int group = hinge_group(joint.perceptor);
    const int digit = joint.perceptor.back() - '0';
    if (group < 0 || digit < 0 || digit > 9) return HingeTable{};  // fails the check below
    table[static_cast<std::size_t>(group)][static_cast<std::size_t>(digit)] =
        static_cast<std::int8_t>(nao::index(joint.id));
  }
  return table;
}
constexpr HingeTable kHingeTable = make_hinge_table();
constexpr bool hinge_table_complete() {
  for (const auto& joint : nao::kJointNames) {
    const auto& row = kHingeTable[static_cast<std::size_t>(hinge_group(joint.perceptor))];
    if (row[static_cast<std::size_t>(joint.perceptor.back() - '0')] != nao::index(joint.id))
      return false;
  }
  return true;
}
static_assert(hinge_table_complete(), "every HJ name must be <group><digit>");

constexpr std::optional<nao::JointId> joint_from_hj_name(std::string_view name) {
  const int group = hinge_group(name);
  if (group < 0) return std::nullopt;
  const int digit = name.back() - '0';
  if (digit < 0 || digit > 9) return std::nullopt;
  const int id = kHingeTable[static_cast<std::size_t>(group)][static_cast<std::size_t>(digit)];
  if (id < 0) return std::nullopt;
  return nao::joint_at(id);
}
static_assert(joint_from_hj_name("llj7") == nao::JointId::kLToePitch);
static_assert(!joint_from_hj_name("llj8") && !joint_from_hj_name("hj3") &&
              !joint_from_hj_name("xyz1"));

/// `(n name)` value, shared by HJ, FRP and TCH.
bool read_name(Reader& r, std::string_view& name, std::size_t& offset) {
  return r.atom(name, offset) && r.close();
}

void store_hinge(std::string_view name, double angle_deg, Perception& out) {
  const auto joint = joint_from_hj_name(name);
  if (!joint) {
    ++out.unknown_perceptors;
  } else {
    out.joint_angle_rad[static_cast<std::size_t>(nao::index(*joint))] = angle_deg * kDegToRad;
  }
}

}  // namespace

/// `(time (now t))`
bool read_time(Reader& r, std::size_t start, Perception& out) {
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (!is(field, "now")) return r.skip_rest();
    double t = 0.0;
    if (!r.number(t) || !r.close()) return false;
    out.time_s = t;
    return true;
  });
  return ok && (out.time_s.has_value() || r.fail(start, "time without 'now'"));
}

/// `(GS [(unum n) (team left|right)] (sl a) (sr b) (t s) (pm mode) ...)`
bool read_game_state(Reader& r, std::size_t start, Perception& out) {
  GameState& gs = out.game_state.emplace();
  bool have_t = false;
  bool have_pm = false;
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "unum")) {
      int unum = 0;
      if (!r.integer(unum) || !r.close()) return false;
      gs.unum = unum;
      return true;
    }
    if (is(field, "team")) {
      std::string_view side;
      std::size_t side_offset = 0;
      if (!r.atom(side, side_offset, "expected left or right")) return false;
      if (is(side, "left")) {
        gs.team = TeamSide::kLeft;
      } else if (is(side, "right")) {
        gs.team = TeamSide::kRight;
      } else {
        return r.fail(side_offset, "team must be 'left' or 'right'");
      }
      return r.close();
    }
    if (is(field, "sl")) return r.integer(gs.score_left) && r.close();
    if (is(field, "sr")) return r.integer(gs.score_right) && r.close();
    if (is(field, "t")) {
      have_t = true;
      return r.number(gs.game_time_s) && r.close();
    }
    if (is(field, "pm")) {
      std::string_view mode;
      if (!r.atom(mode, "expected a play mode") || !r.close()) return false;
      gs.play_mode = play_mode_from_string(mode);
      if (gs.play_mode == PlayMode::kUnknown) gs.unknown_play_mode.assign(mode);
      have_pm = true;
      return true;
    }
    return r.skip_rest();  // e.g. the SPL fork's (k ...) and (ti ...)
  });
  if (!ok) return false;
  if (!have_t) return r.fail(start, "GS without 't'");
  if (!have_pm) return r.fail(start, "GS without 'pm'");
  return true;
}

/// `(hear [team] time self|direction message)`; the team is absent before 2014.
bool read_hear(Reader& r, std::size_t start, Perception& out) {
  std::array<Token, 4> atoms;
  std::size_t count = 0;
  for (;;) {
    const Token t = r.next();
    if (t.kind == TokenKind::kClose) break;
    if (t.kind != TokenKind::kAtom) return r.fail_token(t, "hear takes atoms only");
    if (count == atoms.size()) return r.fail(t.offset, "too many fields in hear");
    atoms[count++] = t;
  }
  if (count < 3) return r.fail(start, "too few fields in hear");
  Hear& hear = out.hear.emplace_back();
  std::size_t i = 0;
  if (count == 4) hear.team.assign(atoms[i++].text);
  const auto time = parse_finite_number(atoms[i].text);
  if (!time) return r.fail(atoms[i].offset, "hear time is not a finite number");
  hear.game_time_s = *time;
  ++i;
  if (is(atoms[i].text, "self")) {
    hear.self = true;
  } else {
    const auto direction = parse_finite_number(atoms[i].text);
    if (!direction)
      return r.fail(atoms[i].offset, "hear direction is not 'self' or a finite number");
    hear.direction_rad = *direction * kDegToRad;
  }
  ++i;
  hear.message.assign(atoms[i].text);
  return true;
}

/// `(GYR (n torso) (rt x y z))` and `(ACC (n torso) (a x y z))`: the vector field.
bool read_vector_sensor(Reader& r, std::size_t start, std::string_view vector_field,
                        std::optional<Vec3>& out, bool to_radians) {
  Vec3 v;
  bool have = false;
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (field != vector_field) return r.skip_rest();
    have = true;
    return r.vec3(v) && r.close();
  });
  if (!ok) return false;
  if (!have) return r.fail(start, "sensor without its vector");
  if (to_radians) v = Vec3{v.x * kDegToRad, v.y * kDegToRad, v.z * kDegToRad};
  out = v;
  return true;
}

/// `(HJ (n name) (ax deg))`
bool read_hinge(Reader& r, std::size_t start, Perception& out) {
  {
    // Fast path: the server's exact layout, ` (n <name>) (ax <deg>))`.
    const Tokenizer saved = r.save();
    if (r.literal(" (n ")) {
      const Token name = r.next();
      if (name.kind == TokenKind::kAtom && r.literal(") (ax ")) {
        const Token angle = r.next();
        if (angle.kind == TokenKind::kAtom && r.literal("))")) {
          if (const auto deg = parse_finite_number(angle.text)) {
            store_hinge(name.text, *deg, out);
            return true;
          }
        }
      }
    }
    r.restore(saved);  // anything else: the general reader below gives the error
  }
  std::string_view name;
  std::size_t name_offset = 0;
  double angle_deg = 0.0;
  bool have_name = false;
  bool have_angle = false;
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "n")) {
      have_name = true;
      return read_name(r, name, name_offset);
    }
    if (is(field, "ax")) {
      have_angle = true;
      return r.number(angle_deg) && r.close();
    }
    return r.skip_rest();
  });
  if (!ok) return false;
  if (!have_name) return r.fail(start, "HJ without 'n'");
  if (!have_angle) return r.fail(start, "HJ without 'ax'");
  store_hinge(name, angle_deg, out);
  return true;
}

/// `(FRP (n name) (c x y z) (f x y z))`
bool read_frp(Reader& r, std::size_t start, Perception& out) {
  std::string_view name;
  std::size_t name_offset = 0;
  ForceResistance frp;
  unsigned have = 0;  // bits: 1 name, 2 c, 4 f
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "n")) {
      have |= 1u;
      return read_name(r, name, name_offset);
    }
    if (is(field, "c")) {
      have |= 2u;
      return r.vec3(frp.point_m) && r.close();
    }
    if (is(field, "f")) {
      have |= 4u;
      return r.vec3(frp.force_n) && r.close();
    }
    return r.skip_rest();
  });
  if (!ok) return false;
  if (have != 7u) return r.fail(start, "FRP needs 'n', 'c' and 'f'");
  const auto sensor = foot_sensor_from_string(name);
  if (!sensor) {
    ++out.unknown_perceptors;
  } else {
    out.foot_pressure[static_cast<std::size_t>(*sensor)] = frp;
  }
  return true;
}

/// `(TCH (n name) (val 0|1))`
bool read_touch(Reader& r, std::size_t start, Perception& out) {
  std::string_view name;
  std::size_t name_offset = 0;
  int value = 0;
  unsigned have = 0;  // bits: 1 name, 2 val
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "n")) {
      have |= 1u;
      return read_name(r, name, name_offset);
    }
    if (is(field, "val")) {
      have |= 2u;
      return r.integer(value) && r.close();
    }
    return r.skip_rest();
  });
  if (!ok) return false;
  if (have != 3u) return r.fail(start, "TCH needs 'n' and 'val'");
  Touch& touch = out.touch.emplace_back();
  touch.name.assign(name);
  touch.value = value;
  return true;
}

/// `(AgentState [(pan_tilt p t)] (battery b) (temp c))`
bool read_agent_state(Reader& r, Perception& out) {
  AgentState& state = out.agent_state.emplace();
  return r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "pan_tilt")) {
      int pan = 0;
      int tilt = 0;
      if (!r.integer(pan) || !r.integer(tilt) || !r.close()) return false;
      state.pan_rad = pan * kDegToRad;
      state.tilt_rad = tilt * kDegToRad;
      return true;
    }
    if (is(field, "battery")) {
      double battery = 0.0;
      if (!r.number(battery) || !r.close()) return false;
      state.battery = battery;
      return true;
    }
    if (is(field, "temp")) {
      double temp = 0.0;
      if (!r.number(temp) || !r.close()) return false;
      state.temperature_degc = temp;
      return true;
    }
    return r.skip_rest();
  });
}

}  // namespace rc3d::parser::detail
