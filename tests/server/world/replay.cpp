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

Replay run_replay(const std::string& name, nao::RobotType type, int init_index,
                  std::optional<BeamPose> beam_override) {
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
  if (world.steps_since_added(id) + 1 != World::kStepsBeforeFirstPercept) {
    out.error = "steps_since_added does not count the scene cycle";
    return out;
  }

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
                                  P::kAgentRadius_m, world_yaw_for_side(side),
                                  PlacementTiming::kBeforeAccelerometerSample, BodyWake::kKeep);
              } else if constexpr (std::is_same_v<T, parser::command::Beam>) {
                // The real server adds beam noise; the physics does not depend on it.
                const BeamPose target = beam_override.value_or(BeamPose{
                    cmd.x_m, cmd.y_m, world_yaw_from_beam(cmd.rot_rad * 180.0 / M_PI, side)});
                world.place_robot(id, target.x_m, target.y_m, P::kAgentRadius_m, target.yaw_rad,
                                  PlacementTiming::kAfterAccelerometerSample, BodyWake::kKeep);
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

BeamPose fit_pose_from_vision(const parser::Vision& vision) {
  struct Seen {
    double x, y, z, d, theta;
  };
  std::vector<Seen> seen;
  for (const nao::Landmark& lm : nao::kLandmarks)
    for (std::size_t i = 0; i < parser::kLandmarkNames.size(); ++i)
      if (parser::kLandmarkNames[i] == lm.name && vision.landmarks[i])
        seen.push_back({lm.p_world_m.x, lm.p_world_m.y, lm.p_world_m.z,
                        vision.landmarks[i]->distance_m, vision.landmarks[i]->theta_rad});
  // The ball rests on the centre spot before kick-off: the nearest known point.
  const auto& ball = vision.landmarks[static_cast<std::size_t>(parser::Landmark::kBall)];
  if (ball)
    seen.push_back({nao::Ball::kStart_m.x, nao::Ball::kStart_m.y, nao::Ball::kStart_m.z,
                    ball->distance_m, ball->theta_rad});
  constexpr double kCameraZ = 0.54;
  auto cost = [&](double x, double y, double yaw) {
    double c = 0;
    for (const Seen& s : seen) {
      const double dx = s.x - x, dy = s.y - y, dz = s.z - kCameraZ;
      const double d = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double theta = std::remainder(std::atan2(dy, dx) - yaw, 2 * M_PI);
      const double dt = std::remainder(theta - s.theta, 2 * M_PI);
      c += (d - s.d) * (d - s.d) / (0.001 * s.d * 0.001 * s.d + 1e-4) + dt * dt / 1e-5;
    }
    return c;
  };
  // Coordinate descent with shrinking steps from the origin of the own half.
  BeamPose best{-7.5, 0, 0};
  double best_cost = cost(best.x_m, best.y_m, best.yaw_rad);
  for (double x = -15; x <= 0; x += 0.5)
    for (double y = -10; y <= 10; y += 0.5)
      for (double yaw = -M_PI; yaw < M_PI; yaw += 0.1) {
        const double c = cost(x, y, yaw);
        if (c < best_cost) {
          best_cost = c;
          best = {x, y, yaw};
        }
      }
  for (double step = 0.25; step > 1e-5; step /= 2) {
    bool improved = true;
    while (improved) {
      improved = false;
      for (int axis = 0; axis < 3; ++axis)
        for (double sign : {-1.0, 1.0}) {
          BeamPose t = best;
          (axis == 0   ? t.x_m
           : axis == 1 ? t.y_m
                       : t.yaw_rad) += sign * step * (axis == 2 ? 0.2 : 1);
          const double c = cost(t.x_m, t.y_m, t.yaw_rad);
          if (c < best_cost) {
            best_cost = c;
            best = t;
            improved = true;
          }
        }
    }
  }
  return best;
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
