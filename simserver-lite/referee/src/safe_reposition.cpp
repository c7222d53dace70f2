// GetSafeReposition (docs/referee.md §3.4): where the referee really puts a robot it
// moves. Not into its own penalty area when that is full, not in or behind a goal, not
// within 1 m of the ball (when asked) and not onto another robot: the target is walked
// in 0.4 m steps, nearest candidate to the robot first, up to 100 times.
#include "referee_impl.hpp"

#include <algorithm>
#include <cmath>
#include <list>

namespace rc3d::sim::referee {
namespace {

using salt::Vec2f;
using salt::Vec3f;

float distance(Vec2f a, Vec2f b) {
  return std::sqrt((a.x - b.x) * (a.x - b.x) + (a.y - b.y) * (a.y - b.y));
}

/// The two stock helpers of GetSafeReposition, over one robot's situation.
struct Reposition {
  const salt::Box2f& area;  ///< the robot's own penalty area
  Vec2f agent;           ///< the robot's torso (body) now
  Team team;
  float radius;          ///< AgentRadius
  float field_length;
  bool area_full;        ///< counted outside, and the area holds its maximum already

  /// Helper_AdjustPositionForPenaltyArea: a point inside the own area widened by the
  /// radius is pushed out of it (beyond its front, or to the side away from the
  /// robot). True if the point was inside.
  bool adjust(Vec2f& c) const {
    if (!area_full) return false;
    if (!(c.x > area.min.x - radius && c.x < area.max.x + radius && c.y > area.min.y - radius &&
          c.y < area.max.y + radius))
      return false;
    const bool front = team == Team::kLeft ? c.x > agent.x : c.x < agent.x;
    if (front) {
      c.x = team == Team::kLeft ? area.max.x + radius : area.min.x - radius;
    } else if (c.y > agent.y || (c.y == agent.y && c.y < 0)) {
      c.y = area.max.y + radius;
    } else {
      c.y = area.min.y - radius;
    }
    return true;
  }

  /// Helper_SamplePositions: up to four neighbours of `c` one radius away, each
  /// inserted into `candidates` (kept sorted by distance to the robot, equal ones in
  /// arrival order) unless it lies within half a radius of a candidate met first.
  void sample(Vec2f c, std::list<Vec2f>& candidates) const {
    std::vector<Vec2f> fresh;
    Vec2f x_move = c;
    x_move.x = team == Team::kLeft ? c.x + radius * (agent.x < c.x ? 1 : -1)
                                   : c.x + radius * (agent.x > c.x ? -1 : 1);
    if (std::fabs(x_move.x) <= field_length / 2.0) {
      adjust(x_move);
      fresh.push_back(x_move);
    }
    if (c.x == agent.x) {
      Vec2f x_move2 = c;
      x_move2.x = team == Team::kLeft ? c.x + radius : c.x - radius;
      if (std::fabs(x_move2.x) <= field_length / 2.0) {
        adjust(x_move2);
        fresh.push_back(x_move2);
      }
    }
    Vec2f y_move = c;
    if (c.y == agent.y) {
      y_move.y = c.y + radius * (agent.y < 0 ? 1 : -1);  // towards the centre line
      adjust(y_move);
      fresh.push_back(y_move);
      Vec2f y_move2 = c;
      y_move2.y = c.y + radius * (agent.y < 0 ? -1 : 1);
      adjust(y_move2);
      fresh.push_back(y_move2);
    } else {
      y_move.y = c.y + radius * (agent.y < c.y ? 1 : -1);
      adjust(y_move);
      fresh.push_back(y_move);
    }
    for (const Vec2f& n : fresh) insert(n, candidates);
  }

  void insert(Vec2f n, std::list<Vec2f>& candidates) const {
    const float to_agent = distance(n, agent);
    auto at = candidates.end();
    while (at != candidates.begin()) {
      const auto prev = std::prev(at);
      if (distance(*prev, n) < radius / 2.0) return;
      if (to_agent >= distance(*prev, agent)) break;
      at = prev;
    }
    candidates.insert(at, n);
  }
};

}  // namespace

Vec3f Referee::Impl::safe_reposition(Pitch& p, Vec3f target, int unum, Team team,
                                     bool avoid_ball) {
  const float r = params.agent_radius_m;
  if (params.max_num_safe_reposition_attempts == 0 || team == Team::kNone || r <= 0)
    return target;
  const Agent* self = p.find(team, unum);
  if (self == nullptr) return target;
  const PlayerRecord& rec = player(unum, team);
  const TeamRecord& t = teams[slot(team)];
  const Reposition helper{own_area(team), p.torso_body(*self).xy(), team, r,
                          params.field_length_m,
                          rec.inside_own_area == 0 && t.inside_own_area + t.repos_inside_own_area >=
                                                          params.max_players_inside_own_area};
  std::list<Vec2f> candidates;
  Vec3f pos = target;
  Vec2f initial = target.xy();
  bool unsafe = helper.adjust(initial);
  if (unsafe) {
    // Into the full own area: the nearest point around the target instead.
    helper.sample(target.xy(), candidates);
    if (candidates.empty()) {
      p.log("referee: failed to safely reposition player " + std::to_string(unum));
      return target;
    }
    pos.x = candidates.front().x;
    pos.y = candidates.front().y;
    candidates.pop_front();
  }
  const float ball_clearance = std::max(r * 2, params.pass_mode_min_opp_ball_dist_m);
  for (int attempt = 0; attempt < params.max_num_safe_reposition_attempts; ++attempt) {
    unsafe = std::fabs(pos.x) > params.field_length_m / 2.0 &&
             std::fabs(pos.y) < params.goal_width_m / 2.0 + r;  // in or behind a goal
    if (!unsafe && avoid_ball) unsafe = salt::distance_xy(p.ball_body(), pos) < ball_clearance;
    for (const Team side : {team, opponent(team)}) {
      for (const Agent& other : p.team(side)) {
        if (unsafe) break;
        if (side == team && other.unum == unum) continue;
        unsafe = salt::sphere_intersects(pos, r, p.bounding_box(other));
      }
    }
    if (unsafe) helper.sample(pos.xy(), candidates);
    if (!unsafe || candidates.empty()) break;
    pos.x = candidates.front().x;
    pos.y = candidates.front().y;
    candidates.pop_front();
  }
  if (unsafe) {
    p.log("referee: failed to safely reposition player " + std::to_string(unum));
    pos = target;
  }
  // The repositioned count of the own area, as the stock keeps it.
  TeamRecord& counts = teams[slot(team)];
  const bool into_area = own_area(team).contains(pos.xy());
  if (rec.inside_own_area == 0 && into_area) ++counts.repos_inside_own_area;
  else if (rec.inside_own_area == 1 && !into_area) --counts.repos_inside_own_area;
  return pos;
}

}  // namespace rc3d::sim::referee
