#include "rc3d/sim/server/trainer.hpp"

#include "rc3d/parser/sexp.hpp"

#include <cmath>
#include <cstdint>

namespace rc3d::sim::server {

namespace {

using parser::SexpNode;
using parser::SexpTree;
using Index = std::uint32_t;

std::vector<Index> children(const SexpTree& tree, Index list) {
  std::vector<Index> out;
  for (Index c = tree.node(list).first_child; c != SexpNode::kNoNode; c = tree.node(c).next_sibling)
    out.push_back(c);
  return out;
}

bool is_atom(const SexpTree& tree, Index i) {
  return tree.node(i).kind == SexpNode::Kind::kAtom;
}

std::optional<double> number_at(const SexpTree& tree, Index i) {
  if (!is_atom(tree, i)) return std::nullopt;
  return parser::parse_finite_number(tree.node(i).text);
}

/// The numbers after the head of a list `(name n1 n2 ...)`, exactly `count` of them.
std::optional<std::vector<double>> numbers_of(const SexpTree& tree, Index list, std::size_t count) {
  const auto kids = children(tree, list);
  if (kids.size() != count + 1) return std::nullopt;
  std::vector<double> values;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    const auto v = number_at(tree, kids[i]);
    if (!v) return std::nullopt;
    values.push_back(*v);
  }
  return values;
}

std::optional<int> integer_of(const SexpTree& tree, Index list) {
  const auto v = numbers_of(tree, list, 1);
  if (!v || std::floor((*v)[0]) != (*v)[0] || std::abs((*v)[0]) > 1e6) return std::nullopt;
  return static_cast<int>((*v)[0]);
}

std::optional<std::string_view> atom_arg(const SexpTree& tree, Index list) {
  const auto kids = children(tree, list);
  if (kids.size() != 2 || !is_atom(tree, kids[1])) return std::nullopt;
  return tree.node(kids[1]).text;
}

/// Reads (unum N) and (team Left|Right) among the sub-lists; error text if bad.
std::string read_player(const SexpTree& tree, Index sub, trainer::PlayerRef& ref) {
  const auto head = tree.head(sub);
  if (head == "unum") {
    const auto n = integer_of(tree, sub);
    if (!n) return "bad (unum ..)";
    ref.unum = *n;
    return {};
  }
  if (head == "team") {
    const auto name = atom_arg(tree, sub);
    const auto team = name ? team_from_trainer(*name) : std::nullopt;
    if (!team) return "bad (team ..): expected Left or Right";
    ref.team = *team;
    return {};
  }
  return "unknown sub-list '" + std::string(head) + "'";
}

std::string to_text(std::string_view v) {
  return std::string(v);
}

/// Bound on a push: far above what knocks a NAO over (1.5-3.3 N·s, ./run experiment
/// push-recovery), catches unit mistakes.
constexpr double kMaxPushImpulse_ns = 100.0;

/// (rc3dPush (team T) (unum N) (impulse x y z)): both player fields required.
std::string parse_push(const SexpTree& tree, const std::vector<Index>& kids,
                       const std::string& where, std::optional<TrainerCommand>& out) {
  trainer::Push push;
  bool have_impulse = false;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    if (tree.head(kids[i]) == "impulse") {
      const auto v = numbers_of(tree, kids[i], 3);
      if (!v) return where + "bad (impulse x y z)";
      push.impulse_world_ns = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
      have_impulse = true;
    } else if (auto err = read_player(tree, kids[i], push.player); !err.empty()) {
      return where + err;
    }
  }
  if (!push.player.complete() || !have_impulse)
    return where + "needs (team Left|Right), (unum N) and (impulse x y z)";
  if (push.impulse_world_ns.norm() > kMaxPushImpulse_ns)
    return where + "impulse above " + std::to_string(static_cast<int>(kMaxPushImpulse_ns)) +
           " N*s";
  out = push;
  return {};
}

/// (playMode MODE).
std::string parse_play_mode(const SexpTree& tree, Index cmd, const std::string& where,
                            std::optional<TrainerCommand>& out) {
  const auto arg = atom_arg(tree, cmd);
  if (!arg) return where + "expected one play mode";
  const auto mode = parser::play_mode_from_string(*arg);
  if (mode == PlayMode::kUnknown) return where + "unknown play mode '" + to_text(*arg) + "'";
  out = trainer::SetPlayMode{mode};
  return {};
}

/// (kickOff Left|Right|None).
std::string parse_kick_off(const SexpTree& tree, Index cmd, const std::string& where,
                           std::optional<TrainerCommand>& out) {
  const auto arg = atom_arg(tree, cmd);
  if (!arg) return where + "expected Left, Right or None";
  if (*arg == "None") {
    out = trainer::KickOff{Team::kNone};
  } else if (const auto team = team_from_trainer(*arg)) {
    out = trainer::KickOff{*team};
  } else {
    return where + "expected Left, Right or None, got '" + to_text(*arg) + "'";
  }
  return {};
}

/// (ball (pos x y z) (vel x y z)), either or both.
std::string parse_ball(const SexpTree& tree, const std::vector<Index>& kids,
                       const std::string& where, std::optional<TrainerCommand>& out) {
  trainer::Ball ball;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    const auto sub = tree.head(kids[i]);
    const auto v = numbers_of(tree, kids[i], 3);
    if (!v) return where + "expected (pos x y z) and/or (vel x y z)";
    const Eigen::Vector3d vec((*v)[0], (*v)[1], (*v)[2]);
    if (sub == "pos") {
      ball.p_world_m = vec;
    } else if (sub == "vel") {
      ball.v_world_mps = vec;
    } else {
      return where + "unknown sub-list '" + to_text(sub) + "'";
    }
  }
  if (!ball.p_world_m && !ball.v_world_mps) return where + "needs (pos ..) or (vel ..)";
  out = ball;
  return {};
}

/// (agent (unum N) (team T) (pos x y z) | (move x y z rot) | (battery v) | (temperature v)).
std::string parse_agent(const SexpTree& tree, const std::vector<Index>& kids,
                        const std::string& where, std::optional<TrainerCommand>& out) {
  trainer::Agent agent;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    const auto sub = tree.head(kids[i]);
    if (sub == "pos") {
      const auto v = numbers_of(tree, kids[i], 3);
      if (!v) return where + "bad (pos x y z)";
      agent.p_world_m = Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
    } else if (sub == "move") {
      const auto v = numbers_of(tree, kids[i], 4);
      if (!v) return where + "bad (move x y z rot)";
      agent.move = Eigen::Vector4d((*v)[0], (*v)[1], (*v)[2], (*v)[3]);
    } else if (sub == "battery" || sub == "temperature") {
      // Upstream bug kept: temperature sets the battery. Neither is perceived.
      const auto v = numbers_of(tree, kids[i], 1);
      if (!v) return where + "bad (" + to_text(sub) + " v)";
      agent.battery = (*v)[0];
    } else if (auto err = read_player(tree, kids[i], agent.player); !err.empty()) {
      return where + err;
    }
  }
  out = agent;
  return {};
}

/// (select ..), (kill ..), (repos ..) with optional (unum N) and (team T).
std::string parse_player_command(const SexpTree& tree, std::string_view name,
                                 const std::vector<Index>& kids, const std::string& where,
                                 std::optional<TrainerCommand>& out) {
  trainer::PlayerRef ref;
  for (std::size_t i = 1; i < kids.size(); ++i)
    if (auto err = read_player(tree, kids[i], ref); !err.empty()) return where + err;
  if (name == "select") {
    out = trainer::Select{ref, kids.size() > 1};
  } else if (name == "kill") {
    out = trainer::Kill{ref};
  } else {
    out = trainer::Repos{ref};
  }
  return {};
}

/// (score (left a) (right b)), both required.
std::string parse_score(const SexpTree& tree, const std::vector<Index>& kids,
                        const std::string& where, std::optional<TrainerCommand>& out) {
  std::optional<int> left;
  std::optional<int> right;
  for (std::size_t i = 1; i < kids.size(); ++i) {
    const auto sub = tree.head(kids[i]);
    const auto n = integer_of(tree, kids[i]);
    if (!n || *n < 0) return where + "bad (" + to_text(sub) + " n)";
    if (sub == "left") {
      left = *n;
    } else if (sub == "right") {
      right = *n;
    } else {
      return where + "unknown sub-list '" + to_text(sub) + "'";
    }
  }
  if (!left || !right) return where + "needs both (left a) and (right b)";
  out = trainer::Score{*left, *right};
  return {};
}

/// (rc3dGroundTruth on|off|once).
std::string parse_ground_truth(const SexpTree& tree, Index cmd, const std::string& where,
                               std::optional<TrainerCommand>& out) {
  using Mode = trainer::GroundTruthStream::Mode;
  const auto arg = atom_arg(tree, cmd);
  if (arg && *arg == "on") {
    out = trainer::GroundTruthStream{Mode::kOn};
  } else if (arg && *arg == "off") {
    out = trainer::GroundTruthStream{Mode::kOff};
  } else if (arg && *arg == "once") {
    out = trainer::GroundTruthStream{Mode::kOnce};
  } else {
    return where + "expected on, off or once";
  }
  return {};
}

/// One command; returns an error text or fills `out`.
std::string parse_command(const SexpTree& tree, Index cmd, std::optional<TrainerCommand>& out) {
  if (tree.node(cmd).kind != SexpNode::Kind::kList) return "top-level atom";
  const auto name = tree.head(cmd);
  const auto kids = children(tree, cmd);
  const std::string where = "(" + to_text(name) + " ..): ";
  if (name == "playMode") return parse_play_mode(tree, cmd, where, out);
  if (name == "kickOff") return parse_kick_off(tree, cmd, where, out);
  if (name == "ball") return parse_ball(tree, kids, where, out);
  if (name == "agent") return parse_agent(tree, kids, where, out);
  if (name == "select" || name == "kill" || name == "repos")
    return parse_player_command(tree, name, kids, where, out);
  if (name == "score") return parse_score(tree, kids, where, out);
  if (name == "rc3dPush") return parse_push(tree, kids, where, out);
  if (name == "rc3dGroundTruth") return parse_ground_truth(tree, cmd, where, out);
  if (name == "time") {
    const auto v = numbers_of(tree, cmd, 1);
    if (!v || (*v)[0] < 0) return where + "expected a time >= 0";
    out = trainer::Time{(*v)[0]};
  } else if (name == "dropBall") {
    out = trainer::DropBall{};
  } else if (name == "reqfullstate") {
    out = trainer::ReqFullState{};
  } else if (name == "killsim") {
    out = trainer::KillSim{};
  } else if (name == "getAck") {
    out = trainer::GetAck{};
  } else if (name == "init") {
    out = trainer::Ignored{"init"};
  } else {
    return "unknown trainer command '" + to_text(name) + "' ignored";
  }
  return {};
}

}  // namespace

TrainerMessage parse_trainer_message(std::string_view message) {
  TrainerMessage result;
  SexpTree tree;
  const auto status = tree.parse(message);
  if (!status) {
    result.errors.push_back("syntax error at byte " + std::to_string(status.error().offset) + ": " +
                            status.error().reason);
    return result;
  }
  for (const Index cmd : children(tree, 0)) {
    std::optional<TrainerCommand> command;
    auto error = parse_command(tree, cmd, command);
    if (!error.empty()) {
      result.errors.push_back(std::move(error));
    } else if (command) {
      result.commands.push_back(std::move(*command));
    }
  }
  return result;
}

}  // namespace rc3d::sim::server
