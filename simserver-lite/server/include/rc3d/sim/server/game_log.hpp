#pragma once
// The monitor stream as one value (what a monitor connection has been sent, so that
// its updates carry only changes) and the game log of --record: the stock
// rcssserver3d's sparkmonitor.log, which its log players (rcssmonitor3d --logfile,
// RoboViz --logMode) replay. Pure: the Server owns the sockets and the file.

#include "rc3d/sim/server/monitor.hpp"

#include <cstdint>
#include <string>

namespace rc3d::sim::server {

/// One monitor stream: the predicates and scene matrices it has sent (protocol.md
/// §10.2-10.3). Each monitor connection has one, and so has the game log.
class MonitorStream {
 public:
  struct Message {
    std::string text;   ///< unframed
    bool full = false;  ///< a full state (else an update)
  };

  /// The next message: a full state (`(...)(RSG 0 1)(...)`) when `full`,
  /// on the first call and whenever the scene's structure changed (robots came,
  /// went or got their team); otherwise an update (`(...)(RDS 0 1)(...)`) relative
  /// to what this stream sent before.
  Message message(const MonitorGameInfo& info, const MonitorScene& scene, bool full);

 private:
  bool started_ = false;
  MonitorGameSent game_sent_;
  MonitorSceneWriter scene_;
};

/// The game log of --record, in the stock sparkmonitor.log format: one monitor
/// message per line, unframed, ended by '\n'. The stock MonitorLogger (spark.rb
/// $monitorLoggerStep = 0.2) writes one line every 10th cycle at the end of the
/// cycle, a full state as its first line, whenever the scene changed and when 3 s
/// have passed since the last full state; updates in between. So a player can start
/// at any full state, and one does come at least every 3 s of a log cut anywhere.
///
/// Its updates are relative to the log's own previous line. The stock logger shares
/// its change memory with the monitor connections (one SparkMonitor node cache), so
/// a stock log written while a monitor is connected can miss changes until its next
/// full state; this one cannot.
class GameLog {
 public:
  static constexpr std::uint64_t kStepCycles = 10;      ///< one line per 0.2 s
  static constexpr std::uint64_t kFullStateLines = 15;  ///< a full state every 3 s

  /// True if cycle `cycle` (1-based, the Server's count) writes a line. Log cycles
  /// are monitor cycles (every 2nd), so a line equals the message a monitor that
  /// connected with the log would get.
  static bool logs(std::uint64_t cycle) { return cycle % kStepCycles == 0; }

  /// This cycle's line, '\n' included.
  std::string line(const MonitorGameInfo& info, const MonitorScene& scene);

 private:
  MonitorStream stream_;
  std::uint64_t lines_since_full_ = 0;
};

}  // namespace rc3d::sim::server
