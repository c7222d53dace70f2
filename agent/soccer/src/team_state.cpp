#include "rc3d/soccer/team_state.hpp"

namespace rc3d::soccer {

void TeamState::hear(std::span<const parser::Hear> heard, std::string_view team, int own_unum,
                     double t_s) {
  for (const parser::Hear& h : heard) {
    if (h.self) continue;
    if (h.team != team) {
      ++foreign_;
      continue;
    }
    const std::optional<TeamMessage> m = radio::decode(h.message, team);
    if (!m || m->unum == own_unum) {
      ++garbled_;
      continue;
    }
    Mate& mate = mates_[static_cast<std::size_t>(m->unum)];
    mate.heard = true;
    mate.last = *m;
    mate.heard_at_s = t_s;
    ++accepted_;
  }
}

bool TeamState::alive(int unum, double t_s) const {
  const Mate& m = mate(unum);
  return m.heard && t_s - m.heard_at_s <= params_.alive_s;
}

std::optional<std::pair<Vec2, double>> TeamState::heard_ball() const {
  std::optional<std::pair<Vec2, double>> best;
  for (const Mate& m : mates_) {
    if (!m.heard || !m.last.ball_m) continue;
    const double seen_at = m.heard_at_s - params_.cycle_s - m.last.ball_age_s;
    if (!best || seen_at > best->second) best = std::make_pair(*m.last.ball_m, seen_at);
  }
  return best;
}

}  // namespace rc3d::soccer
