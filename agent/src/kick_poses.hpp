#pragma once
// What the two kick shapes (kick_keyframes.cpp: the IK kick, lift_kick.cpp: the
// lifted long kick) share: the walk's stand, keyframes from sole poses through the
// leg IK, and the `key: value` parameter text read into a struct's fields.

#include <Eigen/Geometry>
#include <array>
#include <charconv>
#include <cmath>
#include <numbers>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

#include "rc3d/agent/keyframe_motion.hpp"
#include "rc3d/agent/kick_keyframes.hpp"
#include "rc3d/nao/kinematics.hpp"

namespace rc3d::agent::kick_poses {

constexpr double kDeg = std::numbers::pi / 180.0;

/// Sole poses of both legs in body axes, per nao::side_index.
using SolePair = std::array<Eigen::Isometry3d, 2>;

/// The stand's soles in body axes.
SolePair stand_soles(const nao::LegGeometry& g);
/// One keyframe from two sole poses (body axes) through the leg IK, arms hanging.
Keyframe ik_frame(const nao::LegGeometry& g, double duration_s, const SolePair& soles);
/// The walk's stand, held at its end until the body is still.
Keyframe stand_frame(double duration_s);
/// `T` moved by `d_m` (body axes) and pitched by `toe_up_rad` about the sole's origin.
Eigen::Isometry3d moved(const Eigen::Isometry3d& T, const Eigen::Vector3d& d_m,
                        double toe_up_rad = 0.0);
/// The soles of the stand, both moved `shift_m` toward the kicking side and `down_m` down.
SolePair shifted_soles(const nao::LegGeometry& g, nao::Side kick, double shift_m,
                       double down_m);
/// Where the ball must lie: `forward_m` ahead of the kicking sole's centre at the
/// stand and `in_m` toward the support side, robot frame, m.
Eigen::Vector2d ball_spot_m(nao::RobotType type, KickFoot foot, double forward_m, double in_m);

enum class Unit { kDuration, kLength, kAngle };
bool in_range(Unit u, double v);
std::string_view trim(std::string_view s);
/// The value of the last `key: value` line of `text` with this key, if any.
std::optional<std::string_view> last_value(std::string_view text, std::string_view key);

/// One `key: value` field of a parameter struct P.
template <class P>
struct Field {
  std::string_view key;
  double P::*member;
  Unit unit;
};

/// The `key: value` lines of `text` over `base`; `#` starts a comment, and the
/// `shape` key (which kick the text is for) is skipped.
template <class P, std::size_t N>
std::variant<P, KickParamsError> parse_fields(std::string_view text, const P& base,
                                              const std::array<Field<P>, N>& fields) {
  P p = base;
  int line_no = 0;
  while (!text.empty()) {
    ++line_no;
    const std::size_t eol = text.find('\n');
    std::string_view line = text.substr(0, eol);
    text = eol == std::string_view::npos ? std::string_view{} : text.substr(eol + 1);
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos)
      line = line.substr(0, hash);
    line = trim(line);
    if (line.empty()) continue;
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return KickParamsError{line_no, "expected 'key: value'"};
    const std::string_view key = trim(line.substr(0, colon));
    const std::string_view value = trim(line.substr(colon + 1));
    if (key == "shape") continue;
    const Field<P>* field = nullptr;
    for (const auto& f : fields)
      if (f.key == key) field = &f;
    if (field == nullptr) return KickParamsError{line_no, "unknown key '" + std::string(key) + "'"};
    double v = 0.0;
    const auto r = std::from_chars(value.data(), value.data() + value.size(), v);
    if (r.ec != std::errc() || r.ptr != value.data() + value.size() || !std::isfinite(v))
      return KickParamsError{line_no,
                             std::string(key) + ": '" + std::string(value) + "' is not a number"};
    if (!in_range(field->unit, v))
      return KickParamsError{line_no,
                             std::string(key) + ": " + std::string(value) + " is out of range"};
    p.*(field->member) = v;
  }
  return p;
}

/// Every field of `p` as parse_fields reads it, after `head`.
template <class P, std::size_t N>
std::string fields_text(const P& p, const std::array<Field<P>, N>& fields, std::string_view head) {
  std::ostringstream os;
  os.precision(6);
  os << head;
  for (const auto& f : fields) os << f.key << ": " << p.*(f.member) << "\n";
  return os.str();
}

}  // namespace rc3d::agent::kick_poses
