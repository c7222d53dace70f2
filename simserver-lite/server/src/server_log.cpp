// The Server's log lines (to the LogSink), the --log CSV of ground truth and the
// --record game log.
#include "server_impl.hpp"

#include "rc3d/nao/model.hpp"

#include <cstdio>
#include <iostream>
#include <sstream>

namespace rc3d::sim::server {

std::string format_seconds(double t) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", t);
  return buffer;
}

void Server::Impl::log(std::string_view text) {
  if (log_sink) {
    log_sink(text);
  } else {
    std::cerr << text << '\n';
  }
}

/// As the stock server's PrintSelfCollisions line, once per freeze.
void Server::Impl::log_freeze(const SelfCollisionFreeze& f) {
  static const nao::RobotModel names = nao::make_robot_model(nao::RobotType::kType0);
  std::ostringstream line;
  line << "simserver-lite: self-collision at game time " << f.game_time_s << ": player "
       << f.player->unum << (f.player->team == Team::kRight ? " (right)" : " (left)") << ", "
       << names.body(f.a).name << " and " << names.body(f.b).name
       << ": their joints frozen for 1 s";
  log(line.str());
}

void Server::Impl::log_client(Connection& c, std::string_view kind, std::string_view reason) {
  ++counters.errors_logged;
  ++c.log_lines;
  if (c.log_lines > kLogBurst && c.log_lines % 1000 != 0) return;
  std::string line = "simserver-lite: ";
  line += kind;
  line += ' ';
  line += c.peer;
  line += " (#" + std::to_string(c.id) + "): ";
  line += reason;
  if (c.log_lines == kLogBurst) line += " [further messages of this client: 1 in 1000]";
  log(line);
}

void Server::Impl::write_log_row(const std::vector<GroundTruthEntry>& entries) {
  if (!log_file.is_open()) return;
  log_file << ground_truth_log_rows(counters.cycles, world.time_s(), sim.game.game_time_s(),
                                    sim.game.play_mode(), entries, world.ball().p_world_m);
}

void Server::Impl::write_record_line(std::uint64_t cycle) {
  if (!record_file.is_open() || !GameLog::logs(cycle)) return;
  // Flushed per line, as the stock logger (std::endl): a server that is killed
  // leaves whole lines, which the players replay.
  record_file << game_log.line(game_info(), monitor_scene()) << std::flush;
}

}  // namespace rc3d::sim::server
