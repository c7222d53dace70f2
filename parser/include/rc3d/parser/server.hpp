#pragma once
// Server side, for simserver-lite: effector messages in, percept messages out.
// Behaviour follows the real rcssserver3d (protocol.md §6, §11).

#include <cstddef>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/result.hpp"

namespace rc3d::parser {

namespace command {

/// `(scene <path> [params])`. robot_type: 0 for rsg/agent/nao/nao.rsg, the
/// parameter for rsg/agent/nao/nao_hetero.rsg (must be an integer 0-4), else an
/// error (unknown scene file, missing or bad type) with its offset in the message.
/// A bad robot type is carried here, not repeated in EffectorMessage::errors.
struct Scene {
  std::string path;
  Expected<nao::RobotType> robot_type = nao::RobotType::kType0;
};
/// `(init (unum N)(teamname T))`, either sub-list may be missing or in any order.
struct Init {
  int unum = 0;      ///< 0 = let the server choose (also for a missing or non-numeric unum)
  std::string team;  ///< "" if missing
};
/// `(beam x y rot)`, own team frame.
struct Beam {
  double x_m = 0.0;
  double y_m = 0.0;
  double rot_rad = 0.0;  ///< wire: degrees
};
/// `(<hinge effector> v)`. The parser does not know the robot type: lle7/rle7
/// are returned for any robot, the server ignores them on types 0-3.
struct Hinge {
  nao::JointId joint = nao::JointId::kHeadYaw;
  double velocity_radps = 0.0;  ///< target velocity before the server's clamp, rad/s
};
/// `(say msg)`: only the first token is used; already validated (§5.9).
struct Say {
  std::string message;
};
/// `(syn)`.
struct Syn {};
/// `(pass)`.
struct Pass {};
/// Any other predicate (the server logs "No effector registered" and skips it).
struct Unknown {
  std::string name;    ///< the predicate name ("" if the list did not start with an atom)
  std::size_t offset;  ///< offset of its '(' in the message
};

}  // namespace command

using Command = std::variant<command::Scene, command::Init, command::Beam, command::Hinge,
                             command::Say, command::Syn, command::Pass, command::Unknown>;

/// Result of reading one effector message (one frame).
struct EffectorMessage {
  std::vector<Command> commands;   ///< valid commands, in message order
  std::vector<ParseError> errors;  ///< one per dropped command or syntax error

  void clear() noexcept {
    commands.clear();
    errors.clear();
  }
};

/// Reads one effector message into `out` (cleared first, capacity kept).
///
/// As the real server: a bad command (missing or extra arguments, non-finite
/// beam or hinge value, illegal `say`) is reported in `errors` and skipped, the
/// rest still executes; a non-numeric number becomes 0 as with atof, without an
/// error; a syntax error (unbalanced parentheses, invalid byte, top-level atom)
/// ends the message — commands completed before it are kept. Deviation, for
/// safety: the real server passes nan/inf hinge values to ODE; here they are
/// errors.
void parse_effector_message(std::string_view msg, EffectorMessage& out);
/// Convenience overload returning a fresh EffectorMessage.
EffectorMessage parse_effector_message(std::string_view msg);

/// Appends the percept message of `perception` to `out`, in the exact text form
/// and predicate order of the real server (protocol.md §4, §5): time, GS, hear,
/// GYR, ACC, HJ hj1, hj2, See, arms, right leg (FRP rf before rlj6, FRP rf1 and
/// rlj7 after), left leg likewise, then TCH and AgentState. Units are converted
/// back to degrees. `decimals`: 2 as the release server, 3 as the captures.
void write_perception(const Perception& perception, std::string& out, int decimals = 2);
/// Convenience overload returning the message.
std::string write_perception(const Perception& perception, int decimals = 2);

}  // namespace rc3d::parser
