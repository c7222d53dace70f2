#include "replay.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/server.hpp"

#include <cmath>
#include <fstream>
#include <type_traits>
#include <variant>

namespace rc3d::sim::test {
namespace {

std::vector<std::string> read_lines(const std::string& path, std::string& error) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  if (!in) {
    error = "cannot open " + path;
    return lines;
  }
  std::string line;
  while (std::getline(in, line)) lines.push_back(line);
  return lines;
}

}  // namespace

Replay run_replay(const std::string& name, nao::RobotType type, int init_index) {
  Replay out;
  const std::string dir = RC3D_SHARED_DATA_DIR;
  const auto messages = read_lines(dir + "/" + name + ".txt", out.error);
  if (!out.error.empty()) return out;
  const auto sent = read_lines(dir + "/" + name + ".sent.txt", out.error);
  if (!out.error.empty()) return out;
  if (messages.empty() || sent.size() + 1 < messages.size()) {
    out.error = "capture " + name + " is empty or has fewer replies than messages";
    return out;
  }

  World world(WorldParams{.vision_noise = false, .seed = 1, .ground_truth_in_see = false});
  const RobotId id = world.add_robot(type);
  TeamSide side = TeamSide::kNone;
  world.step();  // the cycle of the scene command: no percept sent for it

  parser::EffectorMessage commands;
  for (std::size_t k = 1; k <= messages.size(); ++k) {
    if (k >= 3) {
      parser::parse_effector_message(sent[k - 3], commands);
      for (const parser::Command& c : commands.commands) {
        std::visit(
            [&](const auto& cmd) {
              using T = std::decay_t<decltype(cmd)>;
              using P = nao::Placement;
              if constexpr (std::is_same_v<T, parser::command::Init>) {
                side = TeamSide::kLeft;  // the only (so the first) team
                world.set_robot_identity(id, cmd.team, cmd.unum == 0 ? 1 : cmd.unum, side);
                world.place_robot(id, P::kInitX_m, P::kInitFirstY_m - init_index * P::kInitStepY_m,
                                  P::kAgentRadius_m, world_yaw_for_side(side));
              } else if constexpr (std::is_same_v<T, parser::command::Beam>) {
                // The real server adds beam noise; the physics does not depend on it.
                world.place_robot(id, cmd.x_m, cmd.y_m, P::kAgentRadius_m,
                                  world_yaw_from_beam(cmd.rot_rad * 180.0 / M_PI, side),
                                  PlacementTiming::kAfterAccelerometerSample);
              } else if constexpr (std::is_same_v<T, parser::command::Hinge>) {
                world.set_joint_velocity(id, cmd.joint, cmd.velocity_radps);
              }
            },
            c);
      }
    }
    world.step();
    ReplayCycle cycle;
    if (auto st = parser::parse_perception(messages[k - 1], cycle.real); !st) {
      out.error = name + " message " + std::to_string(k) + ": " + st.error().reason;
      return out;
    }
    world.perceive(id, cycle.real.has_vision, cycle.sim);
    cycle.truth = world.ground_truth(id);
    out.cycles.push_back(std::move(cycle));
  }
  return out;
}

std::optional<double> fall_time_s(const std::vector<parser::Perception>& stream,
                                  std::size_t from_index) {
  constexpr double kHalfG = 9.81 / 2;
  constexpr std::size_t kHold = 10;
  for (std::size_t i = from_index; i + kHold < stream.size(); ++i) {
    bool fallen = true;
    for (std::size_t j = i; j <= i + kHold && fallen; ++j)
      fallen = stream[j].acc_mps2 && stream[j].acc_mps2->z < kHalfG;
    if (fallen) return static_cast<double>(i) * kStep_s;
  }
  return std::nullopt;
}

std::string lying_side(const std::vector<parser::Perception>& stream) {
  double x = 0, y = 0, z = 0;
  const std::size_t n = std::min<std::size_t>(25, stream.size());
  for (std::size_t i = stream.size() - n; i < stream.size(); ++i) {
    if (!stream[i].acc_mps2) continue;
    x += stream[i].acc_mps2->x;
    y += stream[i].acc_mps2->y;
    z += stream[i].acc_mps2->z;
  }
  const double ax = std::abs(x), ay = std::abs(y), az = std::abs(z);
  if (az >= ax && az >= ay) return z > 0 ? "upright" : "upside down";
  if (ay >= ax) return y > 0 ? "back" : "front";
  return x > 0 ? "left side" : "right side";
}

}  // namespace rc3d::sim::test
