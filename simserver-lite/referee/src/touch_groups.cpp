// Touching groups (docs/referee.md §4.2): robots that touch each other form a group
// (AgentCollisionHandler merges their groups in the collision pass); a group of more
// than MaxTouchGroupSize robots costs the robot that joined it last a 0.4 m push away
// from the group's centre (or, if its team is outnumbered, an opponent of the group).
// The same contacts feed the charging records, kept under the left-team robot.
#include "referee_impl.hpp"

#include <algorithm>

namespace rc3d::sim::referee {

void Referee::Impl::handle_robot_contact(const Agent& self, const Agent& other,
                                         const Eigen::Vector3d& p_world_m) {
  if (self.team != other.team) {
    // The running mean of the contact points, per opponent unum, under the left robot
    // (or, with a team-less robot involved, under whichever the stock picks).
    const Agent& recorder = self.team == Team::kLeft ? self : other;
    const Agent& opponent_agent = self.team == Team::kLeft ? other : self;
    auto& list = robot(recorder.robot).opponent_contacts;
    const salt::Vec3f point = to_float(p_world_m);
    auto it = std::find_if(list.begin(), list.end(),
                           [&](const auto& c) { return c.unum == opponent_agent.unum; });
    if (it == list.end()) {
      list.push_back({opponent_agent.unum, point, 1});
    } else {
      it->mean = (it->mean * static_cast<float>(it->count) + point) /
                 static_cast<float>(it->count + 1);
      ++it->count;
    }
  }
  // One group for both, the older one keeping its identity.
  std::shared_ptr<TouchGroup> mine = robot(self.robot).group;
  std::shared_ptr<TouchGroup> theirs = robot(other.robot).group;
  if (mine == theirs) return;
  std::shared_ptr<TouchGroup> kept = mine->serial < theirs->serial ? mine : theirs;
  std::shared_ptr<TouchGroup> emptied = kept == mine ? theirs : mine;
  kept->members.insert(emptied->members.begin(), emptied->members.end());
  emptied->members.clear();
  for (const RobotId member : kept->members) robot(member).group = kept;
}

void Referee::Impl::record_robot_contacts(Pitch& p) {
  // Each contact point calls the handler of the pair's first collider, then the second's
  // (AgentCollisionHandler is symmetric); feet and toes have none.
  for (const RobotContact& c : p.world().robot_contacts()) {
    const Agent* a = p.find(c.a);
    const Agent* b = p.find(c.b);
    if (a == nullptr || b == nullptr) continue;
    if (c.a_has_handler) handle_robot_contact(*a, *b, c.p_world_m);
    if (c.b_has_handler) handle_robot_contact(*b, *a, c.p_world_m);
  }
}

void Referee::Impl::penalise_touching(Pitch& p, const Agent& a, salt::Vec3f centre) {
  PlayerRecord& rec = player(a);
  ++rec.foul_time;
  rec.last_foul = FoulType::kTouching;
  // One robot radius away from the group's centre, from where the scene graph has it.
  salt::Vec3f pos = p.torso_transform(a);
  const salt::Vec2f at = pos.xy();
  const salt::Vec2f away = salt::Vec2f{at.x - centre.x, at.y - centre.y}.normalized();
  const salt::Vec2f moved = at + away * params.agent_radius_m;
  pos.x = moved.x;
  pos.y = moved.y;
  move_agent(p, a, pos);
}

void Referee::Impl::judge_touch_group(Pitch& p, Team team, const Agent& joined,
                                      TouchGroup& group) {
  // The group in a shuffled order: robots with a foul are counted and skipped; the
  // others add to the centre, to their team's count and (goalies excepted) become the
  // "last" teammate or opponent.
  std::vector<RobotId> members(group.members.begin(), group.members.end());
  random_shuffle(members, rand);
  std::array<int, kTeamSlots> per_team{};
  int fouled = 0;
  salt::Vec3f sum{0, 0, 0};
  const Agent* last_opponent = nullptr;
  const Agent* last_teammate = nullptr;
  for (const RobotId id : members) {
    const Agent* m = p.find(id);
    if (m == nullptr) continue;
    if (has_enforceable_foul(m->unum, m->team)) {
      ++fouled;
      continue;
    }
    sum = sum + p.torso_transform(*m);
    ++per_team[slot(m->team)];
    if (m->unum != 1 || params.max_touch_group_size < 2)
      (m->team != team ? last_opponent : last_teammate) = m;
  }
  const int size = static_cast<int>(group.members.size());
  if (size - fouled <= params.max_touch_group_size) return;
  const salt::Vec3f centre = sum / static_cast<float>(size - fouled);
  // Not outnumbered: the one who joined last (a goalie sends a teammate instead);
  // outnumbered: an opponent. Without such a robot (only goalies) the stock's iterator
  // is undefined: nobody is penalised.
  const Agent* penalised = nullptr;
  if (per_team[slot(team)] >= size - per_team[slot(team)])
    penalised = joined.unum == 1 && params.max_touch_group_size > 1 ? last_teammate : &joined;
  else
    penalised = last_opponent;
  if (penalised == nullptr) return;
  const RobotId out = penalised->robot;
  penalise_touching(p, *penalised, centre);
  group.members.erase(out);
}

void Referee::Impl::analyse_touch_groups(Pitch& p, Team team, bool only_newly_joined) {
  if (team == Team::kNone) return;
  std::vector<Agent> list = p.team(team);
  random_shuffle(list, rand);
  for (const Agent& a : list) {
    RobotRecord& rec = robot(a.robot);
    const std::shared_ptr<TouchGroup> group = rec.group;
    if (has_enforceable_foul(a.unum, team)) {
      // Fouled already: out of its group, so nobody else is pushed for it.
      if (group->members.size() > 1) group->members.erase(a.robot);
      continue;
    }
    // Alone in the last update and now in a group that is too large: it joined.
    const bool joined = rec.old_group->members.size() == 1 || !only_newly_joined;
    if (joined && static_cast<int>(group->members.size()) > params.max_touch_group_size)
      judge_touch_group(p, team, a, *group);
  }
  if (!only_newly_joined) return;
  // A group still too large: once more, whoever joined it.
  for (const Agent& a : list) {
    if (static_cast<int>(robot(a.robot).group->members.size()) > params.max_touch_group_size) {
      analyse_touch_groups(p, team, false);
      return;
    }
  }
}

void Referee::Impl::reset_touch_groups(Pitch& p, Team team) {
  for (const Agent& a : p.team(team)) {
    RobotRecord& rec = robot(a.robot);
    rec.opponent_contacts.clear();
    rec.old_group = rec.group;
    rec.group = std::make_shared<TouchGroup>(TouchGroup{next_group_serial++, {a.robot}});
  }
}

}  // namespace rc3d::sim::referee
