#include "rc3d/sim/server/simulation.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/server.hpp"

#include <algorithm>
#include <array>
#include <numbers>
#include <type_traits>
#include <variant>

namespace rc3d::sim::server {

Simulation::Simulation(const ServerOptions& options)
    : world(WorldParams{.vision_noise = options.noise,
                         .seed = options.seed,
                         .ground_truth_in_see = options.ground_truth_in_see,
                         .physics_threads = options.physics_threads}),
      rng(options.seed ^ 0x5eedULL),
      noise_(options.noise),
      percept_decimals_(options.percept_decimals),
      first_see_message_(options.first_see_message) {}

// ------------------------------------------------------------------ StartCycle

void Simulation::execute_commands(Player& player, const Complaint& complain) {
  // Upstream builds the body in the pre-physics update after the StartCycle that
  // read `scene`, so until then only `scene` exists: an `init` in the same
  // message (or cycle) as `scene` is "No effector registered", as there.
  //
  // Two passes, as SimSpark realises a message: a hinge (or say) command acts when
  // it is parsed (HingeEffector::Realize sets the motor and wakes the body), an init
  // or beam in its effector's PrePhysicsUpdate, after every command of the cycle.
  // The order matters to the bit: the hinge limit test reads the angle before the
  // placement's float rounding, and the placement's order of body moves is the
  // order of the geoms in the robot's space (contact order; FIDELITY.md).
  const bool had_body = player.robot.has_value();
  auto is_placement = [](const parser::Command& c) {
    return std::holds_alternative<parser::command::Init>(c) ||
           std::holds_alternative<parser::command::Beam>(c);
  };
  for (bool placements : {false, true})
    for (auto& command : player.pending) {
      if (is_placement(command) != placements) continue;
      if (!had_body && !player.killed &&
          !std::holds_alternative<parser::command::Scene>(command)) {
        std::visit([&](auto& c) { warn_before_body(complain, c); }, command);
        continue;
      }
      std::visit([&](auto& c) { execute(player, complain, c); }, command);
    }
  player.pending.clear();
}

template <typename C>
void Simulation::warn_before_body(const Complaint& complain, const C& c) {
  using T = std::decay_t<C>;
  if constexpr (std::is_same_v<T, parser::command::Init>) {
    warn_no_effector(complain, "init");
  } else if constexpr (std::is_same_v<T, parser::command::Beam>) {
    warn_no_effector(complain, "beam");
  } else if constexpr (std::is_same_v<T, parser::command::Hinge>) {
    warn_no_effector(complain, nao::joint_names(c.joint).effector);
  } else if constexpr (std::is_same_v<T, parser::command::Say>) {
    warn_no_effector(complain, "say");
  } else if constexpr (std::is_same_v<T, parser::command::Pass>) {
    warn_no_effector(complain, "pass");
  } else if constexpr (std::is_same_v<T, parser::command::Unknown>) {
    warn_no_effector(complain, c.name);
  }
}

void Simulation::warn_no_effector(const Complaint& complain, std::string_view name) {
  complain("No effector registered for predicate " + std::string(name) + " (skipped)");
}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Scene& scene) {
  if (p.robot || p.killed) {
    // The real server's behaviour is unverified (protocol.md §14); importing a
    // second body under one connection is never what an agent wants.
    complain("second scene ignored (the agent already has a body)");
    return;
  }
  if (!scene.robot_type) {
    complain("scene rejected: " + scene.robot_type.error().reason + " ('" + scene.path +
             "'); no body created");
    return;
  }
  p.type = *scene.robot_type;
  p.robot = world.add_robot(p.type);
  // Deviation: upstream builds every body at the model file's place, so robots
  // that connect together overlap until their init moves them, and ODE's
  // dWorldStep then solves a huge contact problem (seconds per step with a few
  // robots). A new robot whose spawn place is taken is moved sideways instead;
  // the first one keeps the exact upstream pose.
  constexpr auto kSpawn = nao::Placement::kFileTorso_m;
  const auto spot = free_spot(*p.robot, Eigen::Vector3d(kSpawn.x, kSpawn.y, kSpawn.z));
  if (spot.x() != kSpawn.x)
    world.place_robot(*p.robot, spot.x(), spot.y(), spot.z(), std::numbers::pi / 2);
  p.percepts_made = 0;
}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Init& init) {
  if (!p.robot) return warn_no_effector(complain, "init");
  // InitEffector: RequestUniform, then always the next init place of the robot's team
  // (a repeated init of a registered robot takes it to its team's next place; with a
  // free number or unum 0 it even takes a second number, as in the stock server).
  const auto uniform = teams.request_uniform(init.unum, init.team, p.type);
  if (uniform.team == Team::kNone) {
    complain("init refused: " + uniform.error + "; the robot keeps running" +
             (p.team == Team::kNone ? " without a team" : " in its team"));
  } else {
    // The GS names the team and number once, in the first percept after the first
    // success (GameStatePerceptor's first-percept flag).
    if (!p.initialised) p.announce = true;
    p.initialised = true;
    p.team = uniform.team;
    p.unum = uniform.unum;
    world.set_robot_identity(*p.robot, init.team, uniform.unum, uniform.team);
  }
  const auto place = teams.next_init_place(p.team);
  // A robot without a team goes to (0, 0, 10); several of them would overlap (see
  // free_spot), so later ones are put beside it.
  const auto at = p.team == Team::kNone ? free_spot(*p.robot, place.p_world_m) : place.p_world_m;
  world.place_robot(*p.robot, at.x(), at.y(), at.z(), place.yaw_rad,
                    PlacementTiming::kBeforeAccelerometerSample, BodyWake::kKeep);
}

Eigen::Vector3d Simulation::free_spot(RobotId self, const Eigen::Vector3d& wanted) const {
  for (int i = 0; i < 60; ++i) {
    const double dx = (i % 2 == 1 ? 1.0 : -1.0) * static_cast<double>((i + 1) / 2);
    const Eigen::Vector3d spot = wanted + Eigen::Vector3d(dx, 0, 0);
    bool clear = true;
    for (const auto other : world.robots()) {
      if (other == self) continue;
      const auto box = world.robot_bounds(other);
      clear = clear &&
              (box.max_world_m.x() < spot.x() - 0.5 || box.min_world_m.x() > spot.x() + 0.5 ||
               box.max_world_m.y() < spot.y() - 0.5 || box.min_world_m.y() > spot.y() + 0.5);
    }
    if (clear) return spot;
  }
  return wanted;
}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Beam& beam) {
  if (!p.robot) return warn_no_effector(complain, "beam");
  std::array<double, 3> noise{0, 0, 0};
  if (noise_) {
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (auto& n : noise) n = unit(rng);
  }
  const auto result =
      beam_target(p.team, referee.state().play_mode(),
                  BeamRequest{beam.x_m, beam.y_m, beam.rot_rad * 180.0 / std::numbers::pi}, noise);
  if (!result.place) {
    complain("beam ignored: " + result.error);
    return;
  }
  const auto& at = result.place->p_world_m;
  world.place_robot(*p.robot, at.x(), at.y(), at.z(), result.place->heading_rad,
                    PlacementTiming::kAfterAccelerometerSample, BodyWake::kKeep);
}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Hinge& hinge) {
  if (!p.robot) return warn_no_effector(complain, nao::joint_names(hinge.joint).effector);
  const bool frozen = referee.joint_frozen(*p.robot, hinge.joint);
  const auto r =
      world.set_joint_velocity(*p.robot, hinge.joint, frozen ? 0.0 : hinge.velocity_radps);
  if (r == JointCommandResult::kNoSuchJoint)
    warn_no_effector(complain, nao::joint_names(hinge.joint).effector);
}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Say& say) {
  if (!p.robot) return warn_no_effector(complain, "say");
  if (p.team == Team::kNone) {
    complain("say before a successful init dropped");
    return;
  }
  says_.push_back(SayEvent{&p, say.message});
}

void Simulation::execute(Player&, const Complaint&, parser::command::Syn&) {}

void Simulation::execute(Player& p, const Complaint& complain, parser::command::Pass&) {
  if (!p.robot) return warn_no_effector(complain, "pass");
  // The PassEffector acts in the pre-physics update, after every StartCycle command
  // (the trainer's too): physics_and_referee() hands it to the referee.
  pass_requests_.push_back(&p);
}

void Simulation::execute(Player&, const Complaint& complain, parser::command::Unknown& unknown) {
  warn_no_effector(complain, unknown.name.empty() ? "<not an atom>" : unknown.name);
}

void Simulation::deliver_says(const std::vector<Player*>& players) {
  for (const auto& say : says_) {
    const bool speaker_here =
        std::find(players.begin(), players.end(), say.speaker) != players.end();
    if (!speaker_here || !say.speaker->robot) continue;
    const Player& speaker = *say.speaker;
    const auto p_speaker = world.ground_truth(*speaker.robot).torso.p_world_m;
    const std::string& team_name = teams.name(speaker.team);
    for (Player* listener : players) {
      if (!listener->robot || listener->team == Team::kNone) continue;
      parser::Hear hear;
      hear.team = team_name;
      hear.message = say.message;
      if (listener == &speaker) {
        hear.self = true;
        // Self, teammate, opponent in that order: the self entry goes first.
        std::erase_if(listener->hear, [](const parser::Hear& h) { return h.self; });
        listener->hear.insert(listener->hear.begin(), std::move(hear));
        continue;
      }
      const auto p_listener = world.ground_truth(*listener->robot).torso.p_world_m;
      if (!in_hear_range(p_speaker, p_listener)) continue;
      const bool mate = listener->team == speaker.team;
      if (!listener->hear_budget.try_accept(mate)) continue;
      hear.direction_rad = hear_direction_rad(listener->team, p_speaker, p_listener);
      listener->hear.push_back(std::move(hear));
    }
  }
  says_.clear();
  // Order: self, teammate, opponent.
  for (Player* listener : players) {
    auto& list = listener->hear;
    const Team own = listener->team;
    std::stable_sort(list.begin(), list.end(), [&](const parser::Hear& a, const parser::Hear& b) {
      auto rank = [&](const parser::Hear& h) {
        if (h.self) return 0;
        return teams.side_of(h.team) == own ? 1 : 2;
      };
      return rank(a) < rank(b);
    });
  }
}

// ------------------------------------------------------------------ physics and referee

std::vector<referee::AgentEntry> Simulation::referee_agents(const std::vector<Player*>& players) {
  std::vector<referee::AgentEntry> agents;
  agents.reserve(players.size());
  for (const Player* p : players) {
    if (p->killed) continue;  // the trainer's kill removed the agent
    agents.push_back({p->robot, p->team, p->unum, p->type});
  }
  return agents;
}

RefereeReport Simulation::physics_and_referee(const std::vector<Player*>& players) {
  // (pass) requests in the order the agents' commands ran; a refusal is silent, as in
  // the stock server (the first success changes the mode, so later ones fail).
  const auto agents = referee_agents(players);
  for (const Player* p : pass_requests_) {
    if (std::find(players.begin(), players.end(), p) == players.end() || !p->robot) continue;
    (void)referee.request_pass(world, agents, {p->robot, p->team, p->unum, p->type});
  }
  pass_requests_.clear();
  // The goal sensor boxes record the ball in the collision pass, before the step moves it.
  const Eigen::Vector3d ball_before_step = world.ball().p_world_m;
  world.step();
  // SimSpark's game control update after the step: the referee reads the world of the
  // step and moves robots and the ball before the percepts are made.
  auto out = referee.update(world, {agents, ball_before_step}, static_cast<float>(kStep_s));
  RefereeReport report;
  report.log = std::move(out.log);
  for (const auto& f : out.freezes) {
    const auto it = std::find_if(players.begin(), players.end(),
                                 [&](const Player* p) { return p->robot == f.robot; });
    if (it != players.end()) report.freezes.push_back({*it, f.a, f.b, f.game_time_s});
  }
  return report;
}

// ------------------------------------------------------------------ EndCycle

std::string Simulation::make_percept(Player& p) {
  if (!p.robot) return {};
  // The real server's first percept of a robot is the one made after the robot's
  // second physics step (the step of the cycle that built it by `scene` sends
  // nothing; FIDELITY.md "Timing facts"): message 1's ACC is the free-fall sample
  // 0.00, not the at-rest 9.81 of the first step's sample.
  if (world.steps_since_added(*p.robot) < World::kStepsBeforeFirstPercept) return {};
  parser::Perception perception;
  perception.time_s = world.time_s();
  parser::GameState gs;
  if (p.announce) {
    gs.unum = p.unum;
    gs.team = to_parser_side(p.team);
    p.announce = false;
  }
  const referee::MatchState& game = referee.state();
  gs.score_left = game.score_left();
  gs.score_right = game.score_right();
  gs.game_time_s = game.game_time_s();
  gs.play_mode = game.play_mode();
  perception.game_state = gs;
  p.hear_budget.tick();
  for (auto& h : p.hear) h.game_time_s = game.game_time_s();
  perception.hear = std::move(p.hear);
  p.hear.clear();
  // percepts_made is 0 for message 1 (see ServerOptions::first_see_message).
  const bool vision = p.percepts_made % 3 == static_cast<std::uint64_t>(first_see_message_ - 1);
  world.perceive(*p.robot, vision, perception);
  std::string text;
  parser::write_perception(perception, text, percept_decimals_);
  ++p.percepts_made;
  return parser::encode_frame(text);
}

// ------------------------------------------------------------------ trainer helpers

void Simulation::kick_off(Team team) {
  std::bernoulli_distribution coin(0.5);
  referee.kick_off(team, coin(rng) ? Team::kLeft : Team::kRight);
}

void Simulation::remove_player(Player& p) {
  if (p.robot) world.remove_robot(*p.robot);
  p.robot.reset();
  teams.release(p.team, p.unum, p.type);
  p.team = Team::kNone;
}

}  // namespace rc3d::sim::server
