// Charging (docs/referee.md §4.3): for every contact between a left and a right robot,
// each of the two is judged from its mean velocity of the last three updates, where it
// heads (the ball, the other robot) and how fast it runs into the contact; one that
// charges the other, with its immunity after a ball touch spent, commits a foul. Every
// pair is judged with the counters as they were at the start; the new values are
// committed at the end, as the stock's copies are.
#include "referee_impl.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace rc3d::sim::referee {
namespace {

using salt::Vec3f;

/// |gRadToDeg(gNormalizeRad(angle))|: normalised in float, converted in double.
float abs_deg(float angle_rad) {
  constexpr double kPi = std::numbers::pi;
  while (angle_rad > kPi) angle_rad = static_cast<float>(angle_rad - 2 * kPi);
  while (angle_rad < -kPi) angle_rad = static_cast<float>(angle_rad + 2 * kPi);
  return static_cast<float>(std::abs(static_cast<double>(angle_rad) * (180.0 / kPi)));
}

/// sqrt(pow(dx, 2) + pow(dy, 2)): pow promotes to double.
float hypot_double(float dx, float dy) {
  return static_cast<float>(std::sqrt(std::pow(dx, 2) + std::pow(dy, 2)));
}

}  // namespace

void Referee::Impl::analyse_charging_fouls(Pitch& p) {
  if (!params.use_charging) return;
  auto fresh = players;  // the stock's *_new copies
  const Vec3f ball_pos = p.ball_body();
  const auto side_of = [&](const Agent& a) {
    ChargingSide s;
    s.agent = &a;
    s.pos = p.torso_body(a);
    s.to_ball = hypot_double(s.pos.x - ball_pos.x, s.pos.y - ball_pos.y);
    for (const Vec3f& v : player(a).velocities) s.velocity = s.velocity + v;
    s.velocity = s.velocity / static_cast<float>(kVelocityHistory);
    s.speed = hypot_double(s.velocity.x, s.velocity.y);
    s.heading_to_ball_deg = abs_deg(std::atan2(s.velocity.y, s.velocity.x) -
                                    std::atan2(ball_pos.y - s.pos.y, ball_pos.x - s.pos.x));
    return s;
  };
  const std::vector<Agent> left = p.team(Team::kLeft);
  for (const Agent& a : left) {
    const auto& contacts = robot(a.robot).opponent_contacts;
    if (contacts.empty()) continue;
    const ChargingSide first = side_of(a);
    for (const auto& contact : contacts) {
      const Agent* b = p.find(opponent(a.team), contact.unum);
      if (b == nullptr) continue;
      std::array<ChargingSide, 2> pair{first, side_of(*b)};
      judge_charging_pair(pair[0], pair[1], contact.mean, ball_pos, fresh);
    }
  }
  for (std::size_t u = 0; u < players.size(); ++u) {
    for (std::size_t t = 0; t < players[u].size(); ++t) {
      players[u][t].time_since_ball_touch = fresh[u][t].time_since_ball_touch;
      players[u][t].charging_time = fresh[u][t].charging_time;
      players[u][t].foul_time = fresh[u][t].foul_time;
      players[u][t].last_foul = fresh[u][t].last_foul;
    }
  }
}

void Referee::Impl::judge_charging_pair(ChargingSide& a, ChargingSide& b, Vec3f contact, Vec3f ball_pos,
                                        PlayerTable& fresh) {
  std::array<ChargingSide*, 2> s{&a, &b};
  std::array<PlayerRecord*, 2> rec{&player(*a.agent), &player(*b.agent)};
  std::array<PlayerRecord*, 2> out{&fresh[a.agent->unum][slot(a.agent->team)],
                                   &fresh[b.agent->unum][slot(b.agent->team)]};
  // Robots down, just moved by the referee or already fouled take no part.
  for (int i = 0; i < 2; ++i) {
    if (rec[i]->not_standing != 0 || rec[i]->time_since_moved < 1 / .02 ||
        has_enforceable_foul(s[i]->agent->unum, s[i]->agent->team))
      return;
  }
  // A goalie in its own area (stretched behind the goal line); the stock's loop stops
  // after the first robot found so, leaving the second's flag unset: false.
  for (int i = 0; i < 2; ++i) {
    const ChargingSide& x = *s[i];
    if (x.agent->unum != 1) continue;
    const bool in_area =
        x.agent->team == Team::kLeft
            ? x.pos.x <= left_area.max.x && x.pos.y >= left_area.min.y && x.pos.y <= left_area.max.y
            : x.pos.x >= right_area.min.x && x.pos.y >= right_area.min.y &&
                  x.pos.y <= right_area.max.y;
    if (in_area) {
      s[i]->goalie_in_area = true;
      break;
    }
  }
  for (int i = 0; i < 2; ++i) {
    const ChargingSide& x = *s[i];
    const ChargingSide& o = *s[1 - i];
    s[i]->heading_to_other_deg = abs_deg(std::atan2(x.velocity.y, x.velocity.x) -
                                         std::atan2(o.pos.y - x.pos.y, o.pos.x - x.pos.x));
  }
  std::array<bool, 2> charging = charging_by_heading(a, b);
  // Only a robot that runs into the contact point charges.
  for (int i = 0; i < 2; ++i) {
    const ChargingSide& x = *s[i];
    const ChargingSide& o = *s[1 - i];
    const Vec3f towards = Vec3f{static_cast<float>((contact.x + o.pos.x) / 2.0 - x.pos.x),
                                static_cast<float>((contact.y + o.pos.y) / 2.0 - x.pos.y), 0.0f}
                              .normalized();
    const float collision_speed = x.velocity.x * towards.x + x.velocity.y * towards.y;
    charging[static_cast<std::size_t>(i)] = charging[static_cast<std::size_t>(i)] &&
                                            x.speed >= params.charging_min_speed_mps &&
                                            collision_speed >= params.charging_min_collision_speed_mps;
  }
  // A charged robot passes its ball-touch immunity and charging time on.
  for (int i = 0; i < 2; ++i) {
    if (!charging[static_cast<std::size_t>(i)]) continue;
    PlayerRecord& other_out = *out[1 - i];
    if (s[i]->goalie_in_area)
      other_out.time_since_ball_touch = 0;
    else if (rec[i]->time_since_ball_touch < params.charging_immunity_time_s / 0.02)
      other_out.time_since_ball_touch =
          std::min(other_out.time_since_ball_touch, rec[i]->time_since_ball_touch);
    other_out.charging_time = std::min(other_out.charging_time, rec[i]->charging_time);
  }
  // Both charging, or the contact at the ball: nobody did.
  if ((charging[0] && charging[1]) ||
      hypot_double(contact.x - ball_pos.x, contact.y - ball_pos.y) <
          params.charging_min_coll_ball_dist_m)
    charging = {false, false};
  for (int i = 0; i < 2; ++i) {
    if (charging[static_cast<std::size_t>(i)] && !s[i]->goalie_in_area &&
        rec[i]->charging_time >= params.charging_collision_min_time_s / 0.02 &&
        rec[i]->time_since_ball_touch >= params.charging_immunity_time_s / 0.02) {
      out[i]->foul_time = rec[i]->foul_time + 1;
      out[i]->last_foul = FoulType::kCharging;
    }
  }
  if (!charging[0] && !charging[1]) {
    out[0]->charging_time = 0;
    out[1]->charging_time = 0;
  }
}

std::array<bool, 2> Referee::Impl::charging_by_heading(const ChargingSide& a,
                                                       const ChargingSide& b) const {
  std::array<bool, 2> charging{true, true};
  // Near the ball, a robot heading for the ball rather than for the other one does not
  // charge; if neither charges by that, the one farther from the ball does when it comes
  // from another direction or the other stands.
  if (!(a.to_ball < params.charging_max_ball_rules_dist_m ||
        b.to_ball < params.charging_max_ball_rules_dist_m))
    return charging;
  const std::array<const ChargingSide*, 2> s{&a, &b};
  for (std::size_t i = 0; i < 2; ++i)
    charging[i] = s[i]->heading_to_ball_deg >= s[i]->heading_to_other_deg &&
                  s[i]->heading_to_ball_deg >= params.charging_min_ball_speed_angle_deg &&
                  s[i]->speed >= params.charging_min_speed_mps;
  if (charging[0] || charging[1]) return charging;
  const float delta_dist = std::abs(a.to_ball - b.to_ball);
  const float delta_angle = std::abs(a.heading_to_other_deg - b.heading_to_other_deg);
  if (delta_dist > params.charging_min_delta_dist_m) {
    charging[0] = a.to_ball > b.to_ball && (delta_angle > params.charging_min_delta_ang_deg ||
                                            b.speed < params.charging_min_speed_mps);
    charging[1] = b.to_ball > a.to_ball && (delta_angle > params.charging_min_delta_ang_deg ||
                                            a.speed < params.charging_min_speed_mps);
  }
  return charging;
}

}  // namespace rc3d::sim::referee
