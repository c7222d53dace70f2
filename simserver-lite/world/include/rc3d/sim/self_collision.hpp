#pragma once
// The referee's self-collision check (nao-model.md §6.4; not physics), as the stock
// server computes it: SimSpark's BoxCollider test in float, and the effectors frozen
// while two boxes of a robot collide. World::self_collisions() applies it to a robot.
// Included by rc3d/sim/world.hpp.

#include "rc3d/nao/joints.hpp"
#include "rc3d/nao/model.hpp"

#include <Eigen/Core>

#include <vector>

namespace rc3d::sim {

/// One box of the referee's check as SimSpark's BoxCollider sees it: float world
/// transform and lengths.
struct RefereeBox {
  Eigen::Vector3f centre;
  Eigen::Matrix3f axes;  ///< columns: Right(), Up(), Forward() of the world transform
  Eigen::Vector3f half;  ///< GetBoxLengths() * 0.5
};

/// BoxCollider::CheckCollisions(box2, tol) of the stock server, in its float arithmetic:
/// the boxes collide unless one of the 15 axes L separates them, and L separates if
/// |d·L| + tol > Σ|h_i (a_i·L)| over both boxes' half-extents, d the centre offset. The
/// nine cross axes a_i × b_j are not normalised, so the overlap they ask for grows as
/// tol / |L|, and two parallel axes (L = 0) always separate: boxes that share an axis
/// direction (every pair turned only about parallel hinges) never collide.
bool stock_boxes_collide(const RefereeBox& a, const RefereeBox& b, float tolerance);

/// Two box colliders of one robot that collide in the referee's sense
/// (nao-model.md §6.4, stock_boxes_collide()).
struct SelfCollision {
  nao::BodyId a;
  nao::BodyId b;
};

/// Effectors frozen when `body`'s box is in a self-collision (nao-model.md §6.4):
/// an arm box lists that arm's four joints, a leg box (thigh, shank, foot, toe)
/// that leg's six (seven with the type-4 toe), the torso none.
std::vector<nao::JointId> self_collision_joints(nao::BodyId body, nao::RobotType type);

}  // namespace rc3d::sim
