#pragma once
// The players seen (See's P entries: head, arms and feet as polars): where each
// stands on the field, whether it is down, and when it was last seen. The observer's
// own body, which the server reports too, is left out.

#include <array>
#include <optional>
#include <string_view>
#include <vector>

#include "rc3d/agent/camera.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/soccer/geometry.hpp"

namespace rc3d::soccer {

struct PlayerSighting {
  bool teammate = false;
  int unum = 0;
  Vec2 position_m = Vec2::Zero();  ///< field frame: the mean of the seen parts' ground points
  bool fallen = false;             ///< head seen less than Params::upright_head_m above a foot
};

/// The players in one See. `own_team`/`own_unum` name the observer.
std::vector<PlayerSighting> players_seen(const parser::Vision& vision,
                                         const agent::CameraPose& camera, const Pose2& pose,
                                         std::string_view own_team, int own_unum,
                                         double upright_head_m = 0.3);

class FieldPlayers {
 public:
  static constexpr int kMaxUnum = 11;
  struct Track {
    bool known = false;
    Vec2 position_m = Vec2::Zero();
    bool fallen = false;
    double seen_at_s = -1e9;
  };

  void update(const std::vector<PlayerSighting>& seen, double t_s);
  void reset() { *this = FieldPlayers{}; }
  /// Indexed by unum (0 unused).
  const std::array<Track, kMaxUnum + 1>& teammates() const { return mates_; }
  const std::array<Track, kMaxUnum + 1>& opponents() const { return opponents_; }
  /// The opponents seen within `max_age_s` of `t_s`.
  std::vector<Vec2> recent_opponents(double t_s, double max_age_s) const;

 private:
  std::array<Track, kMaxUnum + 1> mates_{};
  std::array<Track, kMaxUnum + 1> opponents_{};
};

}  // namespace rc3d::soccer
