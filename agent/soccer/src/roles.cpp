#include "rc3d/soccer/roles.hpp"

#include <limits>

namespace rc3d::soccer {

const char* to_string(Role role) {
  switch (role) {
    case Role::kGoalie: return "goalie";
    case Role::kOnBall: return "on-ball";
    case Role::kSupporter: return "supporter";
    case Role::kFormation: return "formation";
  }
  return "?";
}

double RoleAssigner::cost(const Candidate& c, const Vec2& ball_m, const Params& p) {
  double t = (c.position_m - ball_m).norm() / p.speed_mps;
  // Coming from the wrong side: the player has to walk round the ball.
  if (c.position_m.x() > ball_m.x()) t += 0.5 * (c.position_m.x() - ball_m.x()) / p.speed_mps;
  if (c.fallen) t += p.fallen_penalty_s;
  if (c.on_ball) t -= p.keep_bonus_s;
  return t;
}

RoleAssigner::Output RoleAssigner::assign(const std::array<Candidate, 12>& team,
                                          const Vec2& ball_m, const Params& p) {
  Output out;
  double best = std::numeric_limits<double>::infinity(), second = best;
  for (int u = 1; u < static_cast<int>(team.size()); ++u) {
    const Candidate& c = team[static_cast<std::size_t>(u)];
    if (!c.alive || u == p.goalie_unum) continue;
    const double k = cost(c, ball_m, p);
    // Ties go to the lower number, so that every player picks the same one.
    if (k < best) {
      second = best;
      out.supporter = out.on_ball;
      best = k;
      out.on_ball = u;
    } else if (k < second) {
      second = k;
      out.supporter = u;
    }
  }
  return out;
}

Role RoleAssigner::role_of(int unum, const Output& roles, const Params& p) {
  if (unum == p.goalie_unum) return Role::kGoalie;
  if (roles.on_ball == unum) return Role::kOnBall;
  if (roles.supporter == unum) return Role::kSupporter;
  return Role::kFormation;
}

}  // namespace rc3d::soccer
