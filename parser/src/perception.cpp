// parse_perception: one percept message into a typed Perception (protocol.md §4, §5).

#include "rc3d/parser/perception.hpp"

#include <numbers>

#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// Equality with a string literal, compiled inline (these names are 1-10 bytes).
template <std::size_t N>
constexpr bool is(std::string_view s, const char (&literal)[N]) noexcept {
  if (s.size() != N - 1) return false;
  for (std::size_t i = 0; i + 1 < N; ++i)
    if (s[i] != literal[i]) return false;
  return true;
}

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

template <typename Enum, std::size_t N>
std::optional<Enum> lookup(const std::array<std::string_view, N>& names, std::string_view name) {
  for (std::size_t i = 0; i < N; ++i)
    if (names[i] == name) return static_cast<Enum>(i);
  return std::nullopt;
}

/// Recursive-descent reader over the tokenizer with a fixed grammar depth (no
/// recursion on input). The first error wins; its reason is a static string.
class Reader {
 public:
  explicit Reader(std::string_view msg) : tokens_(msg, kDefaultMaxDepth) {}

  bool failed() const { return reason_ != nullptr; }
  ParseError error() const { return ParseError{offset_, reason_}; }

  bool fail(std::size_t offset, const char* reason) {
    if (reason_ == nullptr) {
      reason_ = reason;
      offset_ = offset;
    }
    return false;
  }
  bool fail_token(const Token& token, const char* reason) {
    if (token.kind == TokenKind::kError)
      return fail(tokens_.error_offset(), tokens_.error_reason());
    return fail(token.offset, reason);
  }

  Token next() { return tokens_.next(); }
  bool literal(std::string_view text) { return tokens_.consume_literal(text); }
  std::size_t position() const { return tokens_.offset(); }
  /// Saves / restores the reading position (for fast paths that may not match).
  Tokenizer save() const { return tokens_; }
  void restore(const Tokenizer& saved) { tokens_ = saved; }

  bool open(const char* reason = "expected '('") {
    const Token t = tokens_.next();
    return t.kind == TokenKind::kOpen || fail_token(t, reason);
  }
  bool close(const char* reason = "expected ')'") {
    const Token t = tokens_.next();
    return t.kind == TokenKind::kClose || fail_token(t, reason);
  }
  bool atom(std::string_view& text, std::size_t& offset, const char* reason = "expected a name") {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, reason);
    text = t.text;
    offset = t.offset;
    return true;
  }
  bool atom(std::string_view& text, const char* reason = "expected a name") {
    std::size_t offset = 0;
    return atom(text, offset, reason);
  }

  /// A finite number. With `nonfinite` given, nan/inf are accepted and flagged.
  bool number(double& value, bool* nonfinite = nullptr) {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, "expected a number");
    if (const auto v = parse_finite_number(t.text)) {
      value = *v;
      return true;
    }
    if (is_non_finite_literal(t.text)) {
      if (nonfinite != nullptr) {
        *nonfinite = true;
        value = 0.0;
        return true;
      }
      return fail(t.offset, "nan or inf where a finite number is required");
    }
    return fail(t.offset, "malformed or out-of-range number");
  }
  bool integer(int& value) {
    const Token t = tokens_.next();
    if (t.kind != TokenKind::kAtom) return fail_token(t, "expected an integer");
    const auto v = parse_integer(t.text);
    if (!v || *v < -2147483647 || *v > 2147483647)
      return fail(t.offset, "malformed or out-of-range integer");
    value = static_cast<int>(*v);
    return true;
  }
  bool vec3(Vec3& v) { return number(v.x) && number(v.y) && number(v.z); }

  enum class Item : std::uint8_t { kList, kEnd, kError };
  /// Inside a list: the next sub-list's head atom (kList; `offset` = its '('),
  /// or the list's ')' (kEnd).
  Item item(std::string_view& name, std::size_t& offset) {
    const Token t = tokens_.next();
    if (t.kind == TokenKind::kClose) return Item::kEnd;
    if (t.kind != TokenKind::kOpen) {
      fail_token(t, "expected '(' or ')'");
      return Item::kError;
    }
    offset = t.offset;
    return atom(name) ? Item::kList : Item::kError;
  }
  /// Skips the rest of the list whose head was just read.
  bool skip_rest() {
    if (tokens_.skip_to_depth(tokens_.depth() - 1)) return true;
    return fail(tokens_.error_offset(), tokens_.error_reason());
  }
  std::size_t depth() const { return tokens_.depth(); }

 private:
  Tokenizer tokens_;
  const char* reason_ = nullptr;
  std::size_t offset_ = 0;
};

/// Reads a whole `(pol d theta phi)` list (degrees on the wire).
bool read_polar(Reader& r, Polar& polar, bool* nonfinite = nullptr) {
  if (!r.literal(" (pol ")) {  // the server's layout in one step, else token by token
    std::string_view head;
    std::size_t offset = 0;
    if (!r.open("expected '(pol'") || !r.atom(head, offset, "expected 'pol'")) return false;
    if (!is(head, "pol")) return r.fail(offset, "expected 'pol'");
  }
  double theta_deg = 0.0;
  double phi_deg = 0.0;
  if (!r.number(polar.distance_m, nonfinite) || !r.number(theta_deg, nonfinite) ||
      !r.number(phi_deg, nonfinite) || !r.close())
    return false;
  polar.theta_rad = theta_deg * kDegToRad;
  polar.phi_rad = phi_deg * kDegToRad;
  return true;
}

/// `(time (now t))`
bool read_time(Reader& r, std::size_t start, Perception& out) {
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        return out.time_s.has_value() || r.fail(start, "time without 'now'");
      case Reader::Item::kList:
        if (is(field, "now")) {
          double t = 0.0;
          if (!r.number(t) || !r.close()) return false;
          out.time_s = t;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(GS [(unum n) (team left|right)] (sl a) (sr b) (t s) (pm mode) ...)`
bool read_game_state(Reader& r, std::size_t start, Perception& out) {
  GameState& gs = out.game_state.emplace();
  bool have_t = false;
  bool have_pm = false;
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        if (!have_t) return r.fail(start, "GS without 't'");
        if (!have_pm) return r.fail(start, "GS without 'pm'");
        return true;
      case Reader::Item::kList:
        if (is(field, "unum")) {
          int unum = 0;
          if (!r.integer(unum) || !r.close()) return false;
          gs.unum = unum;
        } else if (is(field, "team")) {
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
          if (!r.close()) return false;
        } else if (is(field, "sl")) {
          if (!r.integer(gs.score_left) || !r.close()) return false;
        } else if (is(field, "sr")) {
          if (!r.integer(gs.score_right) || !r.close()) return false;
        } else if (is(field, "t")) {
          if (!r.number(gs.game_time_s) || !r.close()) return false;
          have_t = true;
        } else if (is(field, "pm")) {
          std::string_view mode;
          if (!r.atom(mode, "expected a play mode") || !r.close()) return false;
          gs.play_mode = play_mode_from_string(mode);
          if (gs.play_mode == PlayMode::kUnknown) gs.unknown_play_mode.assign(mode);
          have_pm = true;
        } else if (!r.skip_rest()) {  // e.g. the SPL fork's (k ...) and (ti ...)
          return false;
        }
    }
  }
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
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        if (!have) return r.fail(start, "sensor without its vector");
        if (to_radians) v = Vec3{v.x * kDegToRad, v.y * kDegToRad, v.z * kDegToRad};
        out = v;
        return true;
      case Reader::Item::kList:
        if (field == vector_field) {
          if (!r.vec3(v) || !r.close()) return false;
          have = true;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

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
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd: {
        if (!have_name) return r.fail(start, "HJ without 'n'");
        if (!have_angle) return r.fail(start, "HJ without 'ax'");
        store_hinge(name, angle_deg, out);
        return true;
      }
      case Reader::Item::kList:
        if (is(field, "n")) {
          if (!read_name(r, name, name_offset)) return false;
          have_name = true;
        } else if (is(field, "ax")) {
          if (!r.number(angle_deg) || !r.close()) return false;
          have_angle = true;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(FRP (n name) (c x y z) (f x y z))`
bool read_frp(Reader& r, std::size_t start, Perception& out) {
  std::string_view name;
  std::size_t name_offset = 0;
  ForceResistance frp;
  unsigned have = 0;  // bits: 1 name, 2 c, 4 f
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd: {
        if (have != 7u) return r.fail(start, "FRP needs 'n', 'c' and 'f'");
        const auto sensor = foot_sensor_from_string(name);
        if (!sensor) {
          ++out.unknown_perceptors;
        } else {
          out.foot_pressure[static_cast<std::size_t>(*sensor)] = frp;
        }
        return true;
      }
      case Reader::Item::kList:
        if (is(field, "n")) {
          if (!read_name(r, name, name_offset)) return false;
          have |= 1u;
        } else if (is(field, "c")) {
          if (!r.vec3(frp.point_m) || !r.close()) return false;
          have |= 2u;
        } else if (is(field, "f")) {
          if (!r.vec3(frp.force_n) || !r.close()) return false;
          have |= 4u;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(TCH (n name) (val 0|1))`
bool read_touch(Reader& r, std::size_t start, Perception& out) {
  std::string_view name;
  std::size_t name_offset = 0;
  int value = 0;
  unsigned have = 0;
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd: {
        if (have != 3u) return r.fail(start, "TCH needs 'n' and 'val'");
        Touch& touch = out.touch.emplace_back();
        touch.name.assign(name);
        touch.value = value;
        return true;
      }
      case Reader::Item::kList:
        if (is(field, "n")) {
          if (!read_name(r, name, name_offset)) return false;
          have |= 1u;
        } else if (is(field, "val")) {
          if (!r.integer(value) || !r.close()) return false;
          have |= 2u;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(AgentState [(pan_tilt p t)] (battery b) (temp c))`
bool read_agent_state(Reader& r, Perception& out) {
  AgentState& state = out.agent_state.emplace();
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        return true;
      case Reader::Item::kList:
        if (is(field, "pan_tilt")) {
          int pan = 0;
          int tilt = 0;
          if (!r.integer(pan) || !r.integer(tilt) || !r.close()) return false;
          state.pan_rad = pan * kDegToRad;
          state.tilt_rad = tilt * kDegToRad;
        } else if (is(field, "battery")) {
          double battery = 0.0;
          if (!r.number(battery) || !r.close()) return false;
          state.battery = battery;
        } else if (is(field, "temp")) {
          double temp = 0.0;
          if (!r.number(temp) || !r.close()) return false;
          state.temperature_degc = temp;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(P (team T) (id N) (<part> (pol ...))+)`
bool read_player(Reader& r, std::size_t start, Perception& out) {
  SeenPlayer& player = out.vision.players.emplace_back();
  bool have_id = false;
  bool have_team = false;
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        if (!have_team) return r.fail(start, "player without 'team'");
        return have_id || r.fail(start, "player without 'id'");
      case Reader::Item::kList:
        if (is(field, "team")) {
          // `(team )` is what the server writes for the empty name an init
          // without teamname registers (protocol.md §6.4).
          const Token t = r.next();
          if (t.kind == TokenKind::kAtom) {
            player.team.assign(t.text);
            if (!r.close()) return false;
          } else if (t.kind != TokenKind::kClose) {
            return r.fail_token(t, "expected a team name");
          }
          have_team = true;
        } else if (is(field, "id")) {
          if (!r.integer(player.id) || !r.close()) return false;
          have_id = true;
        } else if (const auto part = body_part_from_string(field)) {
          Polar polar;
          if (!read_polar(r, polar) || !r.close()) return false;
          player.parts[static_cast<std::size_t>(*part)] = polar;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
}

/// `(L (pol ...) (pol ...) [(n name)])`; a line with nan/inf is dropped and counted.
bool read_line(Reader& r, std::size_t start, Perception& out) {
  SeenLine line;
  bool nonfinite = false;
  int polars = 0;
  for (;;) {
    std::string_view head;
    std::size_t offset = 0;
    const std::size_t before = r.position();
    if (r.literal(" (pol ")) {  // the server's layout
      head = "pol";
      offset = before + 2;
    } else {
      const Token t = r.next();
      if (t.kind == TokenKind::kClose) break;
      if (t.kind != TokenKind::kOpen) return r.fail_token(t, "expected '(' or ')'");
      if (!r.atom(head, offset)) return false;
    }
    if (is(head, "pol")) {
      if (polars == 2) return r.fail(offset, "line with more than two end points");
      Polar& polar = polars == 0 ? line.begin : line.end;
      double theta_deg = 0.0;
      double phi_deg = 0.0;
      if (!r.number(polar.distance_m, &nonfinite) || !r.number(theta_deg, &nonfinite) ||
          !r.number(phi_deg, &nonfinite) || !r.close())
        return false;
      polar.theta_rad = theta_deg * kDegToRad;
      polar.phi_rad = phi_deg * kDegToRad;
      ++polars;
    } else if (!r.skip_rest()) {  // e.g. the SPL fork's (n name)
      return false;
    }
  }
  if (polars != 2) return r.fail(start, "line needs two end points");
  if (nonfinite) {
    ++out.vision.dropped_lines;
  } else {
    out.vision.lines.push_back(line);
  }
  return true;
}

/// `(See <object>* <player>* [(mypos ..)] [(myorien ..)] [(ballpos ..)] <line>*)`, the items
/// in any order
bool read_see(Reader& r, Perception& out) {
  out.has_vision = true;
  Vision& vision = out.vision;
  bool landmark_seen = false;
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        return true;
      case Reader::Item::kList: {
        const std::size_t start = offset;
        if (is(field, "L")) {
          if (!read_line(r, start, out)) return false;
        } else if (is(field, "P")) {
          if (!read_player(r, start, out)) return false;
        } else if (const auto landmark = landmark_from_string(field)) {
          if (!landmark_seen) {
            vision.players_before_landmarks = vision.players.size();
            landmark_seen = true;
          }
          Polar polar;
          if (!read_polar(r, polar) || !r.close()) return false;
          vision.landmarks[static_cast<std::size_t>(*landmark)] = polar;
        } else if (is(field, "mypos")) {
          Vec3 p;
          if (!r.vec3(p) || !r.close()) return false;
          vision.my_pos_m = p;
        } else if (is(field, "myorien")) {
          double a = 0.0;
          if (!r.number(a) || !r.close()) return false;
          vision.my_orien_rad = a * kDegToRad;
        } else if (is(field, "ballpos")) {
          Vec3 p;
          if (!r.vec3(p) || !r.close()) return false;
          vision.ball_pos_m = p;
        } else {
          ++out.unknown_perceptors;
          if (!r.skip_rest()) return false;
        }
      }
    }
  }
}

}  // namespace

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
