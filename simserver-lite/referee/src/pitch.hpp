#pragma once
// Private to rc3d_sim_referee: the world as the stock referee reads and moves it in one
// update or command. The agent lists of SoccerBase::GetAgentStates (connection order),
// the torso as ODE body and as scene-graph transform, the two robot extents the rules
// test, SoccerBase::MoveAgent and the ball; float values as salt holds them. The log
// lines of the update are collected here too.

#include "rc3d/sim/referee/referee.hpp"
#include "salt.hpp"

#include <string>
#include <vector>

namespace rc3d::sim::referee {

/// An agent whose robot exists (the stock: an AgentState in the scene).
struct Agent {
  RobotId robot;
  Team team = Team::kNone;
  int unum = 0;
  nao::RobotType type = nao::RobotType::kType0;
};

class Pitch {
 public:
  Pitch(World& world, const std::vector<AgentEntry>& entries, std::vector<std::string>& log);

  /// GameControlServer::GetAgentCount(): every connected agent, with a body or not.
  int agent_count() const { return connected_; }
  /// Every agent with a robot, team-less ones included, in connection order.
  const std::vector<Agent>& all() const { return all_; }
  /// The team list of `team` in connection order (a copy: the rules shuffle it).
  std::vector<Agent> team(Team team) const;
  /// SoccerBase::GetAgentState(team, unum): the first such agent, or nullptr.
  const Agent* find(Team team, int unum) const;
  const Agent* find(RobotId robot) const;

  /// The torso's ODE body position: current, includes moves made in this update.
  salt::Vec3f torso_body(const Agent& a) const;
  /// The torso's scene-graph position: as the last step left it (docs/referee.md §7.1).
  salt::Vec3f torso_transform(const Agent& a) const;
  salt::Vec3f torso_velocity(const Agent& a) const;
  /// SoccerBase::GetAgentBoundingRect, translated by (body − transform): the box of
  /// the robot's collider centres (docs/referee.md §3.3).
  salt::Box2f collider_rect(const Agent& a) const;
  /// SoccerBase::GetAgentBoundingBox, translated by (body − transform): the robot's
  /// 3-D extent for the circle clearings and the safe reposition (§3.3).
  salt::Box3f bounding_box(const Agent& a) const;
  /// SoccerBase::MoveAgent: every body to pos + (body − torso transform), at rest,
  /// bodies not woken.
  void move(const Agent& a, salt::Vec3f pos);

  salt::Vec3f ball_body() const;
  salt::Vec3f ball_velocity() const;
  /// MoveBall's physics: the ball at `pos`, at rest, woken; the scene graph (and so
  /// vision) sees it from the next step on.
  void move_ball(salt::Vec3f pos);

  World& world() { return world_; }
  void log(std::string line) { log_.push_back(std::move(line)); }

 private:
  World& world_;
  std::vector<Agent> all_;
  int connected_ = 0;
  std::vector<std::string>& log_;
};

/// A double vector as salt's Vector3f.
inline salt::Vec3f to_float(const Eigen::Vector3d& v) {
  return {static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z())};
}

}  // namespace rc3d::sim::referee
