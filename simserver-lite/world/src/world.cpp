#include "rc3d/sim/world.hpp"

#include <numbers>

namespace rc3d::sim {

struct World::Impl {
  WorldParams params;
};

double world_yaw_from_beam(double rot_deg, TeamSide side) {
  const double yaw = rot_deg * std::numbers::pi / 180.0;
  return side == TeamSide::kRight ? yaw + std::numbers::pi : yaw;
}
double world_yaw_from_trainer_move(double rot_deg) { return (rot_deg + 90.0) * std::numbers::pi / 180.0; }
double world_yaw_for_side(TeamSide side) { return side == TeamSide::kRight ? std::numbers::pi : 0.0; }

World::World(WorldParams params) : impl_(std::make_unique<Impl>()) { impl_->params = params; }
World::~World() = default;
World::World(World&&) noexcept = default;
World& World::operator=(World&&) noexcept = default;
const WorldParams& World::params() const { return impl_->params; }

}  // namespace rc3d::sim
