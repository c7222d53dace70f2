#include "rc3d/soccer/field_players.hpp"

#include <algorithm>
#include <limits>

namespace rc3d::soccer {

std::vector<PlayerSighting> players_seen(const parser::Vision& vision,
                                         const agent::CameraPose& camera, const Pose2& pose,
                                         std::string_view own_team, int own_unum,
                                         double upright_head_m) {
  std::vector<PlayerSighting> out;
  for (const parser::SeenPlayer& p : vision.players) {
    const bool teammate = p.team == own_team;
    if (teammate && p.id == own_unum) continue;
    if (p.id < 1 || p.id > FieldPlayers::kMaxUnum) continue;
    Vec2 sum = Vec2::Zero();
    int n = 0;
    std::optional<double> head_z;
    double lowest_foot_z = std::numeric_limits<double>::infinity();
    for (int i = 0; i < parser::kBodyPartCount; ++i) {
      const auto& polar = p.parts[static_cast<std::size_t>(i)];
      if (!polar) continue;
      const Eigen::Vector3d q = camera.level_point(*polar);
      sum += Vec2(q.x(), q.y());
      ++n;
      const auto part = static_cast<parser::BodyPart>(i);
      if (part == parser::BodyPart::kHead) head_z = q.z();
      if (part == parser::BodyPart::kLFoot || part == parser::BodyPart::kRFoot)
        lowest_foot_z = std::min(lowest_foot_z, q.z());
    }
    if (n == 0) continue;
    PlayerSighting s;
    s.teammate = teammate;
    s.unum = p.id;
    s.position_m = to_field(pose, sum / n);
    s.fallen = head_z && std::isfinite(lowest_foot_z) && *head_z - lowest_foot_z < upright_head_m;
    out.push_back(s);
  }
  return out;
}

void FieldPlayers::update(const std::vector<PlayerSighting>& seen, double t_s) {
  for (const PlayerSighting& s : seen) {
    Track& t = (s.teammate ? mates_ : opponents_)[static_cast<std::size_t>(s.unum)];
    t = {true, s.position_m, s.fallen, t_s};
  }
}

std::vector<Vec2> FieldPlayers::recent_opponents(double t_s, double max_age_s) const {
  std::vector<Vec2> out;
  for (const Track& t : opponents_)
    if (t.known && t_s - t.seen_at_s <= max_age_s) out.push_back(t.position_m);
  return out;
}

}  // namespace rc3d::soccer
