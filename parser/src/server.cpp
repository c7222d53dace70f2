// Server side: effector messages in (protocol.md §6, §11), percept messages out (§4, §5).

#include "rc3d/parser/server.hpp"

#include <array>
#include <cmath>
#include <numbers>

#include "format.hpp"
#include "rc3d/parser/effectors.hpp"
#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;
constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::string_view kNaoScene = "rsg/agent/nao/nao.rsg";
constexpr std::string_view kNaoHeteroScene = "rsg/agent/nao/nao_hetero.rsg";

/// The atoms of one command's argument list, read from a tokenizer positioned
/// just after the command name. Nested lists are counted, not stored.
struct Arguments {
  static constexpr std::size_t kMax = 8;
  std::array<Token, kMax> atoms;
  std::size_t count = 0;  ///< atoms (may exceed kMax; only kMax are stored)
  std::size_t lists = 0;  ///< nested lists at the first level
};

/// Reads the arguments up to the command's ')' (already known to be balanced).
Arguments read_arguments(Tokenizer& tokens) {
  Arguments args;
  const std::size_t depth = tokens.depth();
  for (;;) {
    const Token t = tokens.next();
    if (t.kind == TokenKind::kClose || t.kind == TokenKind::kEnd || t.kind == TokenKind::kError)
      return args;
    if (t.kind == TokenKind::kOpen) {
      ++args.lists;
      tokens.skip_to_depth(depth);
      continue;
    }
    if (args.count < Arguments::kMax) args.atoms[args.count] = t;
    ++args.count;
  }
}

/// `(init (unum N)(teamname T))` from a tokenizer after "init".
command::Init read_init(Tokenizer& tokens) {
  command::Init init;
  const std::size_t depth = tokens.depth();
  for (;;) {
    const Token t = tokens.next();
    if (t.kind != TokenKind::kOpen) {
      if (t.kind == TokenKind::kAtom) continue;  // stray atoms are ignored
      return init;
    }
    const Token head = tokens.next();
    if (head.kind != TokenKind::kAtom) {
      if (head.kind != TokenKind::kClose) tokens.skip_to_depth(depth);
      continue;
    }
    const Token value = tokens.next();
    if (value.kind == TokenKind::kAtom) {
      if (head.text == "unum") {
        const double v = atof_prefix(value.text);  // atof semantics: "abc" -> 0 -> auto
        init.unum = std::isfinite(v) && std::abs(v) < 2147483647.0 ? static_cast<int>(v) : 0;
      } else if (head.text == "teamname") {
        init.team.assign(value.text);
      }
    }
    if (value.kind != TokenKind::kClose) tokens.skip_to_depth(depth);
  }
}

void add_error(EffectorMessage& out, std::size_t offset, std::string reason) {
  out.errors.push_back(ParseError{offset, std::move(reason)});
}

/// `(<effector> v)`: a hinge velocity, deg/s as the wire has it.
void read_hinge_command(std::string_view name, nao::JointId joint, const Token& open,
                        Tokenizer& tokens, EffectorMessage& out) {
  const Arguments args = read_arguments(tokens);
  if (args.count != 1 || args.lists != 0) {
    add_error(out, open.offset, std::string(name) + " takes exactly one value");
    return;
  }
  const double v = atof_prefix(args.atoms[0].text);
  if (!std::isfinite(v)) {
    add_error(out, args.atoms[0].offset, std::string(name) + " velocity is not finite");
    return;
  }
  out.commands.emplace_back(command::Hinge{joint, v});
}

/// `(beam x y rot)`, rot in degrees on the wire.
void read_beam(const Token& open, Tokenizer& tokens, EffectorMessage& out) {
  const Arguments args = read_arguments(tokens);
  if (args.count != 3 || args.lists != 0) {
    add_error(out, open.offset, "beam takes exactly three values (x y rot)");
    return;
  }
  double v[3];
  for (std::size_t i = 0; i < 3; ++i) {
    v[i] = atof_prefix(args.atoms[i].text);
    if (!std::isfinite(v[i])) {
      add_error(out, args.atoms[i].offset, "beam value is not finite");
      return;
    }
  }
  out.commands.emplace_back(command::Beam{v[0], v[1], v[2] * kDegToRad});
}

/// `(say message)`: only the first token is used (§6.3).
void read_say(const Token& open, Tokenizer& tokens, EffectorMessage& out) {
  const Arguments args = read_arguments(tokens);
  if (args.count == 0 || args.lists != 0) {
    add_error(out, open.offset, "say takes one message token");
    return;
  }
  const Token& message = args.atoms[0];
  if (Status valid = validate_say_message(message.text); !valid) {
    add_error(out, message.offset + valid.error().offset, valid.error().reason);
    return;
  }
  out.commands.emplace_back(command::Say{std::string(message.text)});
}

/// The robot type of `(scene nao.rsg)` / `(scene nao_hetero.rsg N)`, or why not.
Expected<nao::RobotType> scene_robot_type(const Arguments& args) {
  const Token& file = args.atoms[0];
  if (file.text == kNaoScene) return nao::RobotType::kType0;
  if (file.text != kNaoHeteroScene) return ParseError{file.offset, "unknown scene file"};
  const auto type = args.count >= 2 ? parse_integer(args.atoms[1].text) : std::nullopt;
  const auto robot = type && *type >= 0 && *type < nao::kRobotTypeCount
                         ? nao::robot_type_from_int(static_cast<int>(*type))
                         : std::nullopt;
  if (robot) return *robot;
  if (args.count < 2) return ParseError{file.offset, "nao_hetero.rsg needs a robot type"};
  return ParseError{args.atoms[1].offset, "robot type must be an integer 0-4"};
}

/// `(scene file [params])`
void read_scene(const Token& open, Tokenizer& tokens, EffectorMessage& out) {
  const Arguments args = read_arguments(tokens);
  if (args.count == 0 || args.lists != 0) {
    add_error(out, open.offset, "scene takes a file name and optional parameters");
    return;
  }
  command::Scene scene;
  scene.path.assign(args.atoms[0].text);
  scene.robot_type = scene_robot_type(args);
  out.commands.emplace_back(std::move(scene));
}

void parse_command(std::string_view name, const Token& open, Tokenizer tokens,
                   EffectorMessage& out) {
  if (const auto joint = nao::joint_from_effector(name)) {
    read_hinge_command(name, *joint, open, tokens, out);
  } else if (name == "syn") {
    out.commands.emplace_back(command::Syn{});
  } else if (name == "beam") {
    read_beam(open, tokens, out);
  } else if (name == "say") {
    read_say(open, tokens, out);
  } else if (name == "init") {
    out.commands.emplace_back(read_init(tokens));
  } else if (name == "scene") {
    read_scene(open, tokens, out);
  } else if (name == "pass") {
    out.commands.emplace_back(command::Pass{});
  } else {
    out.commands.emplace_back(command::Unknown{std::string(name), open.offset});
  }
}

// ---- writing percepts -------------------------------------------------------

class PerceptWriter {
 public:
  PerceptWriter(std::string& out, int decimals) : out_(out), decimals_(decimals) {}

  void text(std::string_view s) { out_.append(s); }
  void ch(char c) { out_.push_back(c); }
  /// Every number of a stock percept is a float (the perceptors' Vector3f, HingeJoint's
  /// float GetAngle = float(rad · 180/π), ...) printed with the decimals: a double
  /// within a float ulp of a rounding midpoint prints the other way (HJ in stock
  /// recordings type1_walk 353, ut_ball 585). The volatile keeps GCC from folding
  /// the round trip away (see as_float in simserver-lite's world.cpp).
  void real(double v) {
    const volatile float f = static_cast<float>(v);
    // Beyond float range (never from a perceptor) the double is printed.
    detail::append_fixed(out_, std::isfinite(f) || !std::isfinite(v) ? f : v, decimals_);
  }
  void integer(long long v) { detail::append_int(out_, v); }
  void vec3(const Vec3& v) {
    real(v.x);
    ch(' ');
    real(v.y);
    ch(' ');
    real(v.z);
  }
  void polar(const Polar& p) {
    text("(pol ");
    real(p.distance_m);
    ch(' ');
    real(p.theta_rad * kRadToDeg);
    ch(' ');
    real(p.phi_rad * kRadToDeg);
    ch(')');
  }

  void hinge(const Perception& p, nao::JointId id) {
    const auto& angle = p.joint_angle_rad[static_cast<std::size_t>(nao::index(id))];
    if (!angle) return;
    text("(HJ (n ");
    text(nao::joint_names(id).perceptor);
    text(") (ax ");
    real(*angle * kRadToDeg);
    text("))");
  }
  void hinges(const Perception& p, nao::JointId first, nao::JointId last) {
    for (int i = nao::index(first); i <= nao::index(last); ++i) hinge(p, nao::joint_at(i));
  }
  void frp(const Perception& p, FootSensor sensor) {
    const auto& f = p.foot_pressure[static_cast<std::size_t>(sensor)];
    if (!f) return;
    text("(FRP (n ");
    text(kFootSensorNames[static_cast<std::size_t>(sensor)]);
    text(") (c ");
    vec3(f->point_m);
    text(") (f ");
    vec3(f->force_n);
    text("))");
  }

  void see(const Vision& v) {
    text("(See ");
    bool first = true;
    auto separate = [&] {
      if (!first) ch(' ');
      first = false;
    };
    auto landmarks = [&] {
      for (const Landmark id : kServerLandmarkOrder) {
        const auto& polar = v.landmarks[static_cast<std::size_t>(id)];
        if (!polar) continue;
        separate();
        ch('(');
        text(kLandmarkNames[static_cast<std::size_t>(id)]);
        ch(' ');
        this->polar(*polar);
        ch(')');
      }
    };
    const std::size_t before = v.players_before_landmarks < v.players.size()
                                   ? v.players_before_landmarks
                                   : v.players.size();
    for (std::size_t i = 0; i <= v.players.size(); ++i) {
      if (i == before) landmarks();
      if (i == v.players.size()) break;
      const SeenPlayer& player = v.players[i];
      separate();
      text("(P (team ");
      text(player.team);
      text(") (id ");
      integer(player.id);
      ch(')');
      for (std::size_t part = 0; part < kBodyPartCount; ++part) {
        if (!player.parts[part]) continue;
        text(" (");
        text(kBodyPartNames[part]);
        ch(' ');
        polar(*player.parts[part]);
        ch(')');
      }
      ch(')');
    }
    // The stock server's order (every See of tests/data/rcssserver3d-0.7.3): objects
    // and players, then mypos, myorien, ballpos, then the lines.
    if (v.my_pos_m) {
      separate();
      text("(mypos ");
      vec3(*v.my_pos_m);
      ch(')');
    }
    if (v.my_orien_rad) {
      separate();
      text("(myorien ");
      real(*v.my_orien_rad * kRadToDeg);
      ch(')');
    }
    if (v.ball_pos_m) {
      separate();
      text("(ballpos ");
      vec3(*v.ball_pos_m);
      ch(')');
    }
    for (const SeenLine& line : v.lines) {
      separate();
      text("(L ");
      polar(line.begin);
      ch(' ');
      polar(line.end);
      ch(')');
    }
    ch(')');
  }

  /// `(GS ...)`, the unum and team only when the game state has them
  void game_state(const GameState& gs) {
    text("(GS ");
    if (gs.unum) {
      text("(unum ");
      integer(*gs.unum);
      text(") ");
    }
    if (gs.team) {
      text(*gs.team == TeamSide::kLeft ? "(team left) " : "(team right) ");
    }
    text("(sl ");
    integer(gs.score_left);
    text(") (sr ");
    integer(gs.score_right);
    text(") (t ");
    real(gs.game_time_s);
    text(") (pm ");
    text(gs.play_mode_name());
    text("))");
  }

  /// `(hear [team] time self|direction message)`
  void hear(const Hear& h) {
    text("(hear ");
    if (!h.team.empty()) {
      text(h.team);
      ch(' ');
    }
    real(h.game_time_s);
    ch(' ');
    if (h.self) {
      text("self");
    } else {
      real(h.direction_rad * kRadToDeg);
    }
    ch(' ');
    text(h.message);
    ch(')');
  }

  /// `(TCH (n name) (val 0|1))`
  void touch(const Touch& t) {
    text("(TCH (n ");
    text(t.name);
    text(") (val ");
    integer(t.value);
    text("))");
  }

  /// `(AgentState [(pan_tilt p t)] [(battery b)] [(temp c)])`
  void agent_state(const AgentState& s) {
    text("(AgentState");
    if (s.pan_rad || s.tilt_rad) {
      text(" (pan_tilt ");
      integer(std::lround(s.pan_rad.value_or(0.0) * kRadToDeg));
      ch(' ');
      integer(std::lround(s.tilt_rad.value_or(0.0) * kRadToDeg));
      ch(')');
    }
    if (s.battery) {
      text(" (battery ");
      real(*s.battery);
      ch(')');
    }
    if (s.temperature_degc) {
      text(" (temp ");
      real(*s.temperature_degc);
      ch(')');
    }
    ch(')');
  }

 private:
  std::string& out_;
  int decimals_;
};

}  // namespace

void parse_effector_message(std::string_view msg, EffectorMessage& out) {
  out.clear();
  Tokenizer tokens(msg);
  for (;;) {
    const Token open = tokens.next();
    if (open.kind == TokenKind::kEnd) return;
    if (open.kind == TokenKind::kError) {
      out.errors.push_back(tokens.error());
      return;
    }
    if (open.kind != TokenKind::kOpen) {
      out.errors.push_back(ParseError{open.offset, "expected '(' to start a command"});
      return;
    }
    // Check that the whole command is well formed before executing any of it:
    // a syntax error ends the message (§11), commands before it stand.
    const Token head = tokens.next();
    Tokenizer arguments = tokens;
    if (head.kind != TokenKind::kClose && !tokens.skip_to_depth(0)) {
      out.errors.push_back(tokens.error());
      return;
    }
    if (head.kind != TokenKind::kAtom) {
      out.commands.emplace_back(command::Unknown{std::string(), open.offset});
      continue;
    }
    parse_command(head.text, open, arguments, out);
  }
}

EffectorMessage parse_effector_message(std::string_view msg) {
  EffectorMessage out;
  parse_effector_message(msg, out);
  return out;
}

void write_perception(const Perception& p, std::string& out, int decimals) {
  using nao::JointId;
  PerceptWriter w(out, decimals);
  if (p.time_s) {
    w.text("(time (now ");
    w.real(*p.time_s);
    w.text("))");
  }
  if (p.game_state) w.game_state(*p.game_state);
  for (const Hear& h : p.hear) w.hear(h);
  if (p.gyro_radps) {
    w.text("(GYR (n torso) (rt ");
    w.vec3(Vec3{p.gyro_radps->x * kRadToDeg, p.gyro_radps->y * kRadToDeg,
                p.gyro_radps->z * kRadToDeg});
    w.text("))");
  }
  if (p.acc_mps2) {
    w.text("(ACC (n torso) (a ");
    w.vec3(*p.acc_mps2);
    w.text("))");
  }
  w.hinges(p, JointId::kHeadYaw, JointId::kHeadPitch);
  if (p.has_vision) w.see(p.vision);
  w.hinges(p, JointId::kRShoulderPitch, JointId::kRElbowRoll);
  w.hinges(p, JointId::kLShoulderPitch, JointId::kLElbowRoll);
  w.hinges(p, JointId::kRHipYawPitch, JointId::kRAnklePitch);
  w.frp(p, FootSensor::kRightFoot);
  w.hinge(p, JointId::kRAnkleRoll);
  w.frp(p, FootSensor::kRightToe);
  w.hinge(p, JointId::kRToePitch);
  w.hinges(p, JointId::kLHipYawPitch, JointId::kLAnklePitch);
  w.frp(p, FootSensor::kLeftFoot);
  w.hinge(p, JointId::kLAnkleRoll);
  w.frp(p, FootSensor::kLeftToe);
  w.hinge(p, JointId::kLToePitch);
  for (const Touch& t : p.touch) w.touch(t);
  if (p.agent_state) w.agent_state(*p.agent_state);
}

std::string write_perception(const Perception& perception, int decimals) {
  std::string out;
  out.reserve(perception.has_vision ? 4096 : 1024);
  write_perception(perception, out, decimals);
  return out;
}

}  // namespace rc3d::parser
