#pragma once
// The team's radio: what a player says (its position, the ball and how old that
// sighting is, whether it is down or on the ball) in one `say` message of 12
// characters of the allowed alphabet (protocol.md §5.9, §6.3: 0x21-0x7E without
// '(' and ')', at most 20), checked by a sum salted with the team name, so that a
// garbled message or one of another team is not taken; and the speaking schedule
// that fits the hear capacity (a listener hears one teammate every two cycles:
// rc3d/sim/server/hear.hpp), one speaker a slot, each player in turn.

#include <optional>
#include <string>
#include <string_view>

#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer {

/// What one player tells its team.
struct TeamMessage {
  int unum = 0;  ///< 1-11
  Vec2 position_m = Vec2::Zero();  ///< own team field frame
  bool fallen = false;
  bool on_ball = false;  ///< it is going for the ball (the role's claim)
  /// The ball as the speaker has it, field frame, and how old its sighting is.
  std::optional<Vec2> ball_m;
  double ball_age_s = 0.0;
};

namespace radio {

inline constexpr std::size_t kMessageLength = 12;
/// Position range the codec covers, m (beyond: clamped).
inline constexpr double kMaxAbsX_m = 16.0;
inline constexpr double kMaxAbsY_m = 11.0;
/// Ball age resolution and the largest age sent (older: this), s.
inline constexpr double kAgeStep_s = 0.05;
inline constexpr int kMaxUnum = 11;

/// The message as `say` text (always kMessageLength characters of the alphabet).
std::string encode(const TeamMessage& message, std::string_view team);
/// The message, or nullopt when the text is not one of ours (length, alphabet,
/// fields or the team's check sum wrong).
std::optional<TeamMessage> decode(std::string_view text, std::string_view team);

/// The cycle number of a server time (the 20 ms cycle).
long cycle_of(double server_time_s);
/// True if player `unum` speaks in the cycle of `server_time_s`: every second cycle
/// is a slot and the slots go round the team (`team_size` players).
bool my_turn(double server_time_s, int unum, int team_size);

}  // namespace radio
}  // namespace rc3d::soccer
