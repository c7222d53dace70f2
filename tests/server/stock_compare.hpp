#pragma once
// How a replay's messages are compared with a stock rcssserver3d 0.7.3 recording
// (stock_replay_test.cpp; simserver-lite/FIDELITY.md says what each check covers):
//  1. the text of every message, byte for byte, with the value of `(time (now T))`
//     masked and See reduced to its mypos, myorien and ballpos (text_outside_vision);
//  2. quantity by quantity, to name what differs and by how much (Comparison);
//  3. the rest of See against the stock server's vision noise (stock_vision.hpp): the
//     recordings were made with noise on, our replay with noise off.

#include "rc3d/parser/perception.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim::server::test {

inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;
/// Two printed numbers are the same number (the parser's degree <-> radian round trip
/// aside).
inline constexpr double kSamePrint = 1e-6;

// ---------------------------------------------------------------- 1. the text

/// `message` with what a replay cannot reproduce byte for byte taken out: the value of
/// `(time (now T))` (the stock server's clock had run before each recording; the time
/// step is compared as a quantity) and, inside See, every item but mypos, myorien and
/// ballpos (what is seen, and its polar numbers, depend on the stock server's vision
/// noise; stock_vision.hpp compares them). Every other byte is kept.
inline std::string text_outside_vision(std::string_view message) {
  std::string out(message);
  constexpr auto npos = std::string::npos;
  if (const auto at = out.find("(now "); at != npos) {
    const auto close = out.find(')', at);
    out.replace(at, close == npos ? npos : close + 1 - at, "(now)");
  }
  const auto see = out.find("(See ");
  if (see == npos) return out;
  std::size_t end = see;
  for (int depth = 0; end < out.size(); ++end) {
    depth += out[end] == '(' ? 1 : out[end] == ')' ? -1 : 0;
    if (depth == 0) break;
  }
  std::string truth;
  for (std::string_view tag : {"(mypos ", "(myorien ", "(ballpos "}) {
    const auto at = out.find(tag, see);
    if (at < end) truth += " " + out.substr(at, out.find(')', at) + 1 - at);
  }
  return out.substr(0, see) + "(See" + truth + ")" + (end < out.size() ? out.substr(end + 1) : "");
}

/// Messages whose texts differ (text_outside_vision).
struct TextDiff {
  int messages = 0;
  std::size_t first = 0;   ///< the first of them (1-based), 0 = none
  std::string first_what;  ///< where its texts part, both sides

  void add(std::size_t message, const std::string& ours, const std::string& stock) {
    if (ours == stock) return;
    ++messages;
    if (first != 0) return;
    first = message;
    const auto at = static_cast<std::size_t>(
        std::mismatch(ours.begin(), ours.end(), stock.begin(), stock.end()).first - ours.begin());
    const std::size_t from = at < 40 ? 0 : at - 40;
    first_what = "byte " + std::to_string(at) + ": ours ..." + ours.substr(from, 120) +
                 "... stock ..." + stock.substr(from, 120) + "...";
  }
};

// ---------------------------------------------------------------- 2. quantities

/// One compared quantity over a whole recording, in wire units.
struct Quantity {
  std::string name;
  double max = 0;             ///< largest |difference|
  std::size_t max_at = 0;     ///< message of it (1-based), 0 = none
  std::size_t first_any = 0;  ///< first message with any difference

  void add(std::size_t message, double diff) {
    if (!std::isfinite(diff)) diff = 1e9;
    if (diff > kSamePrint && first_any == 0) first_any = message;
    if (diff > max) {
      max = diff;
      max_at = message;
    }
  }
};

/// Messages where one stream has something the other has not, or a label differs.
struct Mismatches {
  std::string name;
  int count = 0;
  std::size_t first = 0;
  void add(std::size_t message, bool differs) {
    if (!differs) return;
    ++count;
    if (first == 0) first = message;
  }
};

/// The ODE auto-disable freeze (data README): GYR exactly 0 and every joint as in
/// the message before.
inline bool frozen(const parser::Perception& now, const parser::Perception& before) {
  if (!now.gyro_radps || now.gyro_radps->x != 0 || now.gyro_radps->y != 0 || now.gyro_radps->z != 0)
    return false;
  for (std::size_t j = 0; j < now.joint_angle_rad.size(); ++j)
    if (now.joint_angle_rad[j] != before.joint_angle_rad[j]) return false;
  return true;
}

struct Comparison {
  std::size_t messages = 0;
  Quantity time_step{"time step [s]"};
  Quantity gyr{"GYR [deg/s]"};
  Quantity acc{"ACC [m/s^2]"};
  Quantity hj{"HJ [deg]"};
  Quantity frp_f{"FRP f [% of |f|, |f| >= 5 N]"};
  Quantity frp_c{"FRP c [m]"};
  Quantity mypos{"mypos [m]"};
  Quantity myorien{"myorien [deg]"};
  Quantity ballpos{"ballpos [m]"};
  Mismatches presence{"time/GS/GYR/ACC presence"};
  Mismatches play_mode{"GS pm"};
  Mismatches game_time{"GS t"};
  Mismatches identity{"GS unum/team/sl/sr"};
  Mismatches frp_presence{"FRP presence"};
  Mismatches see_presence{"See presence"};
  Mismatches ground_truth_presence{"mypos/myorien/ballpos presence"};
  Mismatches hear{"hear (team, t, self/direction, text)"};
  Mismatches freeze{"auto-disable freeze"};
  Mismatches gyr_zero_sign{"GYR sign of a printed 0.00"};
  std::vector<std::size_t> real_frozen, ours_frozen;
};

inline void compare_vec(Quantity& q, std::size_t k, const parser::Vec3& a, const parser::Vec3& b,
                        double scale = 1.0) {
  q.add(k, std::max({std::abs(a.x - b.x), std::abs(a.y - b.y), std::abs(a.z - b.z)}) * scale);
}

/// Counts a message where one of `a`, `b` is there and the other not; compares them when
/// both are.
template <typename T, typename Compare>
void compare_optional(Mismatches& presence, std::size_t k, const std::optional<T>& a,
                      const std::optional<T>& b, Compare&& compare) {
  presence.add(k, a.has_value() != b.has_value());
  if (a && b) compare(*a, *b);
}

inline void compare_frp(Comparison& c, std::size_t k, const parser::Perception& ours,
                        const parser::Perception& real) {
  for (int s = 0; s < parser::kFootSensorCount; ++s) {
    const auto sensor = static_cast<parser::FootSensor>(s);
    compare_optional(
        c.frp_presence, k, ours.frp(sensor), real.frp(sensor),
        [&](const parser::ForceResistance& a, const parser::ForceResistance& b) {
          compare_vec(c.frp_c, k, a.point_m, b.point_m);
          const double fx = a.force_n.x - b.force_n.x, fy = a.force_n.y - b.force_n.y,
                       fz = a.force_n.z - b.force_n.z;
          const double norm = std::sqrt(b.force_n.x * b.force_n.x + b.force_n.y * b.force_n.y +
                                        b.force_n.z * b.force_n.z);
          // Light touches (a foot landing or lifting) are compared against 5 N.
          c.frp_f.add(k, 100.0 * std::sqrt(fx * fx + fy * fy + fz * fz) / std::max(norm, 5.0));
        });
  }
}

inline void compare_game_state(Comparison& c, std::size_t k, const parser::GameState& a,
                               const parser::GameState& b) {
  c.play_mode.add(k, a.play_mode_name() != b.play_mode_name());
  c.game_time.add(k, std::abs(a.game_time_s - b.game_time_s) > kSamePrint);
  c.identity.add(k, a.unum != b.unum || a.team != b.team || a.score_left != b.score_left ||
                        a.score_right != b.score_right);
}

inline bool same_hear(const std::vector<parser::Hear>& a, const std::vector<parser::Hear>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].team != b[i].team || std::abs(a[i].game_time_s - b[i].game_time_s) > kSamePrint ||
        a[i].self != b[i].self || std::abs(a[i].direction_rad - b[i].direction_rad) > kSamePrint ||
        a[i].message != b[i].message)
      return false;
  return true;
}

inline void compare_ground_truth(Comparison& c, std::size_t k, const parser::Vision& a,
                                 const parser::Vision& b) {
  auto& presence = c.ground_truth_presence;
  compare_optional(
      presence, k, a.my_pos_m, b.my_pos_m,
      [&](const parser::Vec3& x, const parser::Vec3& y) { compare_vec(c.mypos, k, x, y); });
  compare_optional(presence, k, a.my_orien_rad, b.my_orien_rad, [&](double x, double y) {
    c.myorien.add(k, std::abs(std::remainder(x - y, 2 * std::numbers::pi)) * kRadToDeg);
  });
  compare_optional(
      presence, k, a.ball_pos_m, b.ball_pos_m,
      [&](const parser::Vec3& x, const parser::Vec3& y) { compare_vec(c.ballpos, k, x, y); });
}

inline void compare_message(Comparison& c, std::size_t k, const parser::Perception& ours,
                            const parser::Perception& real, const parser::Perception* ours_before,
                            const parser::Perception* real_before) {
  ++c.messages;
  auto ignore = [](const auto&, const auto&) {};
  compare_optional(c.presence, k, ours.time_s, real.time_s, ignore);
  if (ours_before && real_before && ours.time_s && real.time_s && ours_before->time_s &&
      real_before->time_s)
    c.time_step.add(
        k, std::abs((*ours.time_s - *ours_before->time_s) - (*real.time_s - *real_before->time_s)));
  compare_optional(c.presence, k, ours.game_state, real.game_state,
                   [&](const auto& a, const auto& b) { compare_game_state(c, k, a, b); });
  c.hear.add(k, !same_hear(ours.hear, real.hear));
  compare_optional(c.presence, k, ours.gyro_radps, real.gyro_radps,
                   [&](const parser::Vec3& a, const parser::Vec3& b) {
                     compare_vec(c.gyr, k, a, b, kRadToDeg);
                     // "-0.00" vs "0.00" (a frozen robot's gyro is exactly +0 in the stock server).
                     auto sign_differs = [](double x, double y) {
                       return x == 0 && y == 0 && std::signbit(x) != std::signbit(y);
                     };
                     c.gyr_zero_sign.add(k, sign_differs(a.x, b.x) || sign_differs(a.y, b.y) ||
                                                sign_differs(a.z, b.z));
                   });
  compare_optional(
      c.presence, k, ours.acc_mps2, real.acc_mps2,
      [&](const parser::Vec3& a, const parser::Vec3& b) { compare_vec(c.acc, k, a, b); });
  double hj = 0;
  for (std::size_t j = 0; j < ours.joint_angle_rad.size(); ++j) {
    const auto& a = ours.joint_angle_rad[j];
    const auto& b = real.joint_angle_rad[j];
    if (a.has_value() != b.has_value()) hj = 1e9;
    if (a && b) hj = std::max(hj, std::abs(*a - *b) * kRadToDeg);
  }
  c.hj.add(k, hj);
  compare_frp(c, k, ours, real);
  c.see_presence.add(k, ours.has_vision != real.has_vision);
  if (ours.has_vision && real.has_vision) compare_ground_truth(c, k, ours.vision, real.vision);
  if (ours_before && real_before) {
    const bool a = frozen(ours, *ours_before), b = frozen(real, *real_before);
    if (a) c.ours_frozen.push_back(k);
    if (b) c.real_frozen.push_back(k);
    c.freeze.add(k, a != b);
  }
}

inline std::string list(const std::vector<std::size_t>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size() && i < 20; ++i) s += (i ? "," : "") + std::to_string(v[i]);
  if (v.size() > 20) s += ",...(" + std::to_string(v.size()) + ")";
  return s.empty() ? "none" : s;
}

inline void print(const std::string& what, const Comparison& c) {
  std::printf("[stock] %s: %zu messages\n", what.c_str(), c.messages);
  for (const Quantity* q :
       {&c.time_step, &c.gyr, &c.acc, &c.hj, &c.frp_f, &c.frp_c, &c.mypos, &c.myorien, &c.ballpos})
    std::printf("[stock]   %-34s max %9.4f (message %zu); first difference in message %zu\n",
                q->name.c_str(), q->max, q->max_at, q->first_any);
  for (const Mismatches* m :
       {&c.presence, &c.play_mode, &c.game_time, &c.identity, &c.frp_presence, &c.see_presence,
        &c.ground_truth_presence, &c.hear, &c.freeze, &c.gyr_zero_sign})
    std::printf("[stock]   %-34s %d messages differ, the first is message %zu\n", m->name.c_str(),
                m->count, m->first);
  std::printf("[stock]   frozen messages: stock %s; ours %s\n", list(c.real_frozen).c_str(),
              list(c.ours_frozen).c_str());
}

}  // namespace rc3d::sim::server::test
