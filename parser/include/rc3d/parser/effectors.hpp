#pragma once
// Agent side: effector commands written as one message per cycle (protocol.md §6).
//
//   CommandWriter w;                 // one per connection, reused every cycle
//   w.clear();
//   (void)w.hinge(JointId::kHeadYaw, 0.5);
//   w.syn();
//   socket.send(encode_frame(w.message()));

#include <cstddef>
#include <string>
#include <string_view>

#include "rc3d/nao/joints.hpp"
#include "rc3d/parser/result.hpp"

namespace rc3d::parser {

/// Longest `say` message the server delivers (§5.9).
inline constexpr std::size_t kMaxSayLength = 20;

/// Checks a `say` message against §5.9/§6.3: 1 to 20 bytes, each in 0x21-0x7E
/// except '(' and ')'. The error offset is the index of the first bad byte (or
/// the length for a too-long/empty message).
Status validate_say_message(std::string_view message) noexcept;

/// Checks a team name for `init`: 1 to 64 bytes, each in 0x21-0x7E except '(' ')'
/// (it must stay one token on the wire).
Status validate_team_name(std::string_view team) noexcept;

/// Appends effector predicates to one message string. Numbers are printed in
/// fixed notation with `decimals` digits (default 4); the server reads them with
/// atof. Nothing is appended when a call returns an error.
class CommandWriter {
 public:
  /// @param decimals fraction digits of every printed real number (0-9).
  explicit CommandWriter(int decimals = 4);

  /// `(scene rsg/agent/nao/nao.rsg)` for type 0, else
  /// `(scene rsg/agent/nao/nao_hetero.rsg N)`.
  void scene(nao::RobotType type);
  /// `(init (unum N)(teamname T))`; unum 0 lets the server choose (§3). Errors:
  /// unum outside 0-11, invalid team name.
  Status init(int unum, std::string_view team);
  /// `(beam x y rot)`; x, y in m in the own team frame, rot in rad (written in
  /// degrees, 0 = facing the opponent goal, counter-clockwise). Error if not finite.
  Status beam(double x_m, double y_m, double rot_rad);
  /// `(<effector> v)`, hinge target velocity in rad/s. Error if not finite.
  Status hinge(nao::JointId joint, double velocity_radps);
  /// `(say msg)`, validated by validate_say_message.
  Status say(std::string_view message);
  /// `(pass)`, request pass mode (§6.7).
  void pass();
  /// `(syn)`, end of this cycle's commands in sync mode (§2.3).
  void syn();

  /// The message built so far (unframed).
  std::string_view message() const noexcept { return message_; }
  bool empty() const noexcept { return message_.empty(); }
  /// Starts a new message, keeping the capacity.
  void clear() noexcept { message_.clear(); }
  /// Appends the framed message to `out` (see framing.hpp).
  void append_frame_to(std::string& out) const;

 private:
  void append_number(double value);

  std::string message_;
  int decimals_;
};

}  // namespace rc3d::parser
