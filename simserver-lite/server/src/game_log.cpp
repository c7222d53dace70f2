#include "rc3d/sim/server/game_log.hpp"

namespace rc3d::sim::server {

MonitorStream::Message MonitorStream::message(const MonitorGameInfo& info,
                                              const MonitorScene& scene, bool full) {
  Message out;
  out.full = full || !started_ || !scene_.same_structure(scene);
  started_ = true;
  if (out.full) {
    out.text = monitor_game_full(info, game_sent_);
    out.text += "(RSG 0 1)";
    out.text += scene_.full(scene);
  } else {
    out.text = monitor_game_update(info, game_sent_);
    out.text += "(RDS 0 1)";
    out.text += scene_.update(scene);
  }
  return out;
}

std::string GameLog::line(const MonitorGameInfo& info, const MonitorScene& scene) {
  const bool due = lines_since_full_ == 0 || lines_since_full_ >= kFullStateLines;
  auto message = stream_.message(info, scene, due);
  // A full state made for a change of structure restarts the 3 s count too.
  lines_since_full_ = message.full ? 1 : lines_since_full_ + 1;
  message.text += '\n';
  return std::move(message.text);
}

}  // namespace rc3d::sim::server
