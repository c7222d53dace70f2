#pragma once
// What the team knows of itself from the radio: every teammate's last message
// (position, fallen, on-ball claim, its ball), when it was heard, and whether it is
// still alive (a teammate that has been silent for Params::alive_s is taken as
// gone: its role goes to another). Foreign and garbled messages are counted and
// ignored.

#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "rc3d/parser/perception.hpp"
#include "rc3d/soccer/radio.hpp"

namespace rc3d::soccer {

class TeamState {
 public:
  struct Params {
    double alive_s = 2.0;  ///< silent this long = gone (a player speaks every 0.44 s)
    double cycle_s = 0.02;  ///< a message heard now was said one cycle ago
  };
  struct Mate {
    bool heard = false;
    TeamMessage last;
    double heard_at_s = -1e9;  ///< server time it was heard
  };

  TeamState() : TeamState(Params{}) {}
  explicit TeamState(const Params& params) : params_(params) {}

  /// This cycle's hear entries, at server time `t_s`, for player `own_unum` of `team`.
  void hear(std::span<const parser::Hear> heard, std::string_view team, int own_unum, double t_s);
  void reset() { *this = TeamState(params_); }

  /// Indexed by unum (0 unused).
  const Mate& mate(int unum) const { return mates_[static_cast<std::size_t>(unum)]; }
  bool alive(int unum, double t_s) const;
  /// The ball of the freshest teammate report: field position and the server time
  /// the teammate saw it at.
  std::optional<std::pair<Vec2, double>> heard_ball() const;

  long foreign() const { return foreign_; }  ///< messages of another team
  long garbled() const { return garbled_; }  ///< ours by name, but not a valid message
  long accepted() const { return accepted_; }

 private:
  Params params_;
  std::array<Mate, radio::kMaxUnum + 1> mates_{};
  long foreign_ = 0, garbled_ = 0, accepted_ = 0;
};

}  // namespace rc3d::soccer
