#pragma once
// See contents of a replay against a stock recording made with vision noise on
// (stock_replay_test.cpp). Our replay runs with noise off, so every polar number is the
// noise-free one and the stock server's differs from it by its noise; what is seen can
// differ at the edge of the view, where the stock server's calibration offset decides.
//
// The stock server's noise (SimSpark's RestrictedVisionPerceptor, the numbers of
// nao::VisionSpec): once per robot a constant world-frame offset c of the camera, uniform
// in ±0.005 m per axis (|c| <= 0.0087 m). It enters the view test and the angles of an
// object (its distance is taken without it) and all three numbers of a line's end
// points. Then, per See, gaussian noise on every number: distance σ = 0.0965 % of it,
// θ σ = 0.1480°, φ σ = 0.1225°. Both servers print 2 decimals.

#include "stock_compare.hpp"

#include "rc3d/nao/world.hpp"
#include "rc3d/parser/sexp.hpp"

#include <array>
#include <set>

namespace rc3d::sim::server::test {

namespace vision_model {
using V = nao::VisionSpec;
inline constexpr double kCalibration_m = V::kCalibrationError_m * std::numbers::sqrt3;  ///< |c| max
/// Two numbers printed with 2 decimals are at most one last digit apart (and the
/// parser's degree <-> radian round trip).
inline constexpr double kPrint = 0.01 + 1e-6;
inline constexpr double kHalfView_deg = V::kHorizontalViewCone_deg / 2;  // 60°, both ways
/// How many σ of noise a stock number may be from ours beyond the allowances.
inline constexpr double kMaxSigmas = 5.0;

inline double theta_deg(const parser::Polar& p) {
  return p.theta_rad * kRadToDeg;
}
inline double phi_deg(const parser::Polar& p) {
  return p.phi_rad * kRadToDeg;
}
inline double wrap_deg(double a) {
  return std::remainder(a, 360.0);
}
/// How far (deg) the calibration offset can turn the direction to a point at distance
/// `d_m`: azimuth θ (more as the point nears the camera's vertical axis), elevation φ.
inline double theta_reach_deg(const parser::Polar& p) {
  return std::atan2(kCalibration_m, p.distance_m * std::cos(p.phi_rad)) * kRadToDeg;
}
inline double phi_reach_deg(const parser::Polar& p) {
  return std::atan2(kCalibration_m, p.distance_m) * kRadToDeg;
}
/// Image-plane elevation of a direction, deg: the top and bottom edges of the view
/// rectangle that lines are cut at (protocol.md §5.8) are at ±60° of it, the sides at θ = ±60°.
inline double elevation_deg(double theta_rad, double phi_rad) {
  return std::atan(std::tan(phi_rad) / std::cos(theta_rad)) * kRadToDeg;
}
inline double elevation_deg(const parser::Polar& p) {
  return elevation_deg(p.theta_rad, p.phi_rad);
}
/// |d elevation / d θ| + |d elevation / d φ| at `p`: how much a change of the angles
/// (deg) moves the image elevation at most.
inline double elevation_gain(const parser::Polar& p) {
  constexpr double h = 1e-6;
  const double dt =
      elevation_deg(p.theta_rad + h, p.phi_rad) - elevation_deg(p.theta_rad - h, p.phi_rad);
  const double dp =
      elevation_deg(p.theta_rad, p.phi_rad + h) - elevation_deg(p.theta_rad, p.phi_rad - h);
  return (std::abs(dt) + std::abs(dp)) / (2 * h * kRadToDeg);
}

/// One compared number: stock − ours, what the calibration offset and the two prints
/// explain of it, and the σ of the noise on top.
struct Term {
  double difference, allowance, sigma;
  double z() const { return std::max(0.0, std::abs(difference) - allowance) / sigma; }
};

/// The numbers of a flag, goal post, ball or body part: the distance (taken without
/// the calibration offset) and both angles.
inline std::array<Term, 3> object_terms(const parser::Polar& ours, const parser::Polar& stock) {
  const double d = ours.distance_m;
  return {Term{stock.distance_m - d, kPrint, V::kDistanceSigma / 100 * d},
          Term{wrap_deg(theta_deg(stock) - theta_deg(ours)), theta_reach_deg(ours) + kPrint,
               V::kThetaSigma_deg},
          Term{phi_deg(stock) - phi_deg(ours), phi_reach_deg(ours) + kPrint, V::kPhiSigma_deg}};
}

/// The border of the view rectangle a line end point is on: a side (θ = ±60°) or the
/// top or bottom; within the calibration's reach, the print and, for a stock number,
/// its noise.
enum class Border { kNone, kSide, kTopOrBottom };
inline Border border(const parser::Polar& p, bool noisy) {
  const double noise = noisy ? kMaxSigmas * V::kThetaSigma_deg : 0.0;
  const double margin = theta_reach_deg(p) + kPrint + noise;
  const double side = std::abs(kHalfView_deg - std::abs(theta_deg(p)));
  const double top = std::abs(kHalfView_deg - std::abs(elevation_deg(p)));
  if (side <= margin && side <= top) return Border::kSide;
  return top <= margin * elevation_gain(p) ? Border::kTopOrBottom : Border::kNone;
}

/// Up to three Terms.
struct Terms {
  std::array<Term, 3> term{};
  std::size_t count = 0;
  const Term* begin() const { return term.data(); }
  const Term* end() const { return term.data() + count; }
};

/// Our line end point and its border, found once per See.
struct OurEnd {
  parser::Polar p;
  Border border = Border::kNone;
};
inline OurEnd our_end(const parser::Polar& p) {
  return {p, border(p, false)};
}

/// The numbers of a line end point. All three include the calibration offset. One on
/// the view's border gives only the coordinate the border fixes (θ on a side, the
/// image elevation on the top or bottom): the offset slides the cut along the line.
inline Terms line_end_terms(const OurEnd& end, const parser::Polar& stock) {
  const parser::Polar& ours = end.p;
  const double d = ours.distance_m;
  const Term theta{wrap_deg(theta_deg(stock) - theta_deg(ours)), theta_reach_deg(ours) + kPrint,
                   V::kThetaSigma_deg};
  switch (end.border) {
    case Border::kSide:
      return Terms{{theta}, 1};
    case Border::kTopOrBottom: {
      const double gain = elevation_gain(ours);
      return Terms{
          {Term{elevation_deg(stock) - elevation_deg(ours), (theta_reach_deg(ours) + kPrint) * gain,
                std::hypot(V::kThetaSigma_deg, V::kPhiSigma_deg) * gain}},
          1};
    }
    case Border::kNone:
      break;
  }
  return Terms{
      {Term{stock.distance_m - d, kCalibration_m + kPrint, V::kDistanceSigma / 100 * d}, theta,
       Term{phi_deg(stock) - phi_deg(ours), phi_reach_deg(ours) + kPrint, V::kPhiSigma_deg}},
      3};
}

/// A flag, goal post, ball or body part seen by one server only may be out of the
/// other's view: within the calibration's reach (and, for a stock number, its noise)
/// of |θ| = 60°, |φ| = 60° or the 0.1 m minimum distance.
inline bool object_at_edge(const parser::Polar& p, bool noisy) {
  const double noise = noisy ? kMaxSigmas * V::kThetaSigma_deg : 0.0;
  return std::abs(kHalfView_deg - std::abs(theta_deg(p))) <= theta_reach_deg(p) + kPrint + noise ||
         std::abs(kHalfView_deg - std::abs(phi_deg(p))) <= phi_reach_deg(p) + kPrint + noise ||
         std::abs(p.distance_m - V::kMinDistance_m) <= kCalibration_m + kPrint;
}

inline bool cut(const parser::SeenLine& l, bool noisy) {
  return border(l.begin, noisy) != Border::kNone || border(l.end, noisy) != Border::kNone;
}
inline bool end_at_edge(const parser::Polar& p, bool noisy) {
  return border(p, noisy) != Border::kNone || object_at_edge(p, noisy);
}
/// A line the stock server shows and we do not: a sliver at the edge (both ends
/// within the calibration's reach of it), or cut at the view's border. Ours is the
/// stock perceptor's own noise-free cut (check 4 of the replay test: equal to the
/// stock server's See with its noise off), which drops some lines that the noisy
/// perceptor, its inputs moved by the calibration offset, keeps; as often as the other
/// way round (kMaxUncutShare).
inline bool stock_only_line_explained(const parser::SeenLine& l) {
  return cut(l, true) || (end_at_edge(l.begin, true) && end_at_edge(l.end, true));
}
/// A line we show and the stock server does not: a sliver at the edge, or cut at the
/// view's border. The stock server drops some lines it should cut: its cut, a float
/// law-of-sines construction, gives nan in type4_fall message 116; why it drops the
/// others was not traced (most are cut at the top or bottom). How often is bounded
/// (kMaxUncutShare).
inline bool ours_only_line_explained(const parser::SeenLine& l) {
  return cut(l, false) || (end_at_edge(l.begin, false) && end_at_edge(l.end, false));
}
/// At most this share of our cut lines may be missing from the stock server's See
/// (measured: 70 of 7,401 over all recordings, 21 and 24 of 209 in fall and type4_fall,
/// where the camera lies 3-6 cm over the ground).
inline constexpr double kMaxUncutShare = 0.12;

}  // namespace vision_model

/// One kind of polar number over a recording: z of every Term.
struct NoiseFit {
  std::string name;
  int n = 0;
  double sum_z2 = 0;
  double max_z = 0;
  std::size_t max_at = 0;

  void add(std::size_t message, const vision_model::Term& t) {
    const double z = std::isfinite(t.z()) ? t.z() : 1e9;
    ++n;
    sum_z2 += z * z;
    if (z > max_z) {
      max_z = z;
      max_at = message;
    }
  }
  double rms() const { return n ? std::sqrt(sum_z2 / n) : 0; }
};

/// The keys of a See's items in printed order: a flag, goal post or "B" by name,
/// "P <team> <id>" followed by "P <team> <id> <part>" for each part, "L" for each line,
/// and mypos, myorien, ballpos. Empty without a See.
inline std::vector<std::string> see_keys(std::string_view message) {
  parser::SexpTree tree;
  if (!tree.parse(message)) return {};
  constexpr auto kNone = parser::SexpNode::kNoNode;
  auto next = [&](std::uint32_t i) { return tree.node(i).next_sibling; };
  auto second = [&](std::uint32_t list) {
    return tree.node(next(tree.node(list).first_child)).text;
  };
  for (auto top = tree.root().first_child; top != kNone; top = next(top)) {
    if (tree.head(top) != "See") continue;
    std::vector<std::string> keys;
    for (auto item = next(tree.node(top).first_child); item != kNone; item = next(item)) {
      if (tree.head(item) != "P") {
        keys.emplace_back(tree.head(item));
        continue;
      }
      std::string player = "P";
      std::vector<std::string> parts;
      for (auto c = next(tree.node(item).first_child); c != kNone; c = next(c)) {
        const std::string_view h = tree.head(c);
        if (h == "team" || h == "id") {
          player += " " + std::string(second(c));
        } else {
          parts.emplace_back(h);
        }
      }
      keys.push_back(player);
      for (const auto& part : parts) keys.push_back(player + " " + part);
    }
    return keys;
  }
  return {};
}

/// Everything compared in the See contents of one recording.
struct VisionNoise {
  NoiseFit object{"flag/post/ball/part d, theta, phi"};
  NoiseFit line_end{"line end d, theta, phi"};
  NoiseFit line_border{"line end on the view's border"};
  int sees = 0;
  int objects_one_sided = 0;  ///< seen by one server only, at the view's edge
  int lines_cut = 0;          ///< of ours, cut at the view's border
  int lines_ours_only = 0;    ///< of ours, not in the stock server's See
  int lines_stock_only = 0;   ///< of the stock server's, not in ours: slivers at the edge
  int lines_stock_uncut = 0;  ///< of those, cut at the border (not slivers)
  int lines_nan = 0;          ///< printed with nan by the stock server (dropped by the parser)
  int lines_nan_ours = 0;     ///< printed with nan by us (the stock cut's acosf, check 4)
  int unexplained = 0;        ///< seen by one only away from the edge, or printed in another order
  std::string first_unexplained;

  void fail(std::size_t message, const std::string& what) {
    if (unexplained++ == 0) first_unexplained = "message " + std::to_string(message) + ": " + what;
  }
};

/// Compares the flags, goal posts, ball and player parts of one See: both seen, their
/// numbers within the noise; seen by one only, at the edge. The keys of those seen by
/// one only go to `drop_ours` / `drop_stock`.
inline void compare_objects(VisionNoise& v, std::size_t k, const parser::Vision& ours,
                            const parser::Vision& stock, std::multiset<std::string>& drop_ours,
                            std::multiset<std::string>& drop_stock) {
  auto one = [&](const std::optional<parser::Polar>& a, const std::optional<parser::Polar>& b,
                 const std::string& key) {
    if (a && b)
      for (const auto& t : vision_model::object_terms(*a, *b)) v.object.add(k, t);
    if (a.has_value() == b.has_value()) return;
    ++v.objects_one_sided;
    (a ? drop_ours : drop_stock).insert(key);
    if (!vision_model::object_at_edge(a ? *a : *b, !a)) v.fail(k, key + " seen by one only");
  };
  for (std::size_t i = 0; i < parser::kLandmarkCount; ++i)
    one(ours.landmarks[i], stock.landmarks[i], std::string(parser::kLandmarkNames[i]));
  auto find = [](const parser::Vision& in,
                 const parser::SeenPlayer& p) -> const parser::SeenPlayer* {
    for (const auto& q : in.players)
      if (q.team == p.team && q.id == p.id) return &q;
    return nullptr;
  };
  const parser::SeenPlayer none;
  for (const parser::SeenPlayer& p : ours.players) {
    const parser::SeenPlayer* b = find(stock, p);
    const std::string key = "P " + p.team + " " + std::to_string(p.id);
    if (!b) drop_ours.insert(key);
    for (std::size_t i = 0; i < parser::kBodyPartCount; ++i)
      one(p.parts[i], (b ? b : &none)->parts[i],
          key + " " + std::string(parser::kBodyPartNames[i]));
  }
  for (const parser::SeenPlayer& p : stock.players) {
    if (find(ours, p)) continue;  // compared above
    const std::string key = "P " + p.team + " " + std::to_string(p.id);
    drop_stock.insert(key);
    for (std::size_t i = 0; i < parser::kBodyPartCount; ++i)
      one(std::nullopt, p.parts[i], key + " " + std::string(parser::kBodyPartNames[i]));
  }
}

/// Our and the stock server's line are one line: every number within the noise.
inline bool same_line(const std::array<vision_model::OurEnd, 2>& ours,
                      const parser::SeenLine& stock) {
  for (const auto& t : vision_model::line_end_terms(ours[0], stock.begin))
    if (t.z() > vision_model::kMaxSigmas) return false;
  for (const auto& t : vision_model::line_end_terms(ours[1], stock.end))
    if (t.z() > vision_model::kMaxSigmas) return false;
  return true;
}

/// Compares the lines of one See. Both servers go through the field's lines in one
/// order, so the two lists are aligned with the fewest lines left out, a line left out
/// only where the vision model explains it (ours_only_line_explained,
/// stock_only_line_explained); paired lines are compared number by number.
inline void compare_lines(VisionNoise& v, std::size_t k, const parser::Vision& ours,
                          const parser::Vision& stock, std::multiset<std::string>& drop_ours,
                          std::multiset<std::string>& drop_stock) {
  const auto& a = ours.lines;
  const auto& b = stock.lines;
  const std::size_t n = a.size(), m = b.size();
  constexpr int kImpossible = 1 << 20;
  // cost[i][j]: fewest lines left out to align a[i..] with b[j..].
  std::vector<int> cost((n + 1) * (m + 1), kImpossible);
  auto at = [&](std::size_t i, std::size_t j) -> int& { return cost[i * (m + 1) + j]; };
  std::vector<std::array<vision_model::OurEnd, 2>> ends(n);
  std::vector<char> skippable_ours(n), skippable_stock(m), same(n * m);
  for (std::size_t i = 0; i < n; ++i) {
    ends[i] = {vision_model::our_end(a[i].begin), vision_model::our_end(a[i].end)};
    skippable_ours[i] = vision_model::ours_only_line_explained(a[i]);
    v.lines_cut += ends[i][0].border != vision_model::Border::kNone ||
                   ends[i][1].border != vision_model::Border::kNone;
    for (std::size_t j = 0; j < m; ++j) same[i * m + j] = same_line(ends[i], b[j]);
  }
  for (std::size_t j = 0; j < m; ++j)
    skippable_stock[j] = vision_model::stock_only_line_explained(b[j]);
  auto pair = [&](std::size_t i, std::size_t j) { return i < n && j < m && same[i * m + j]; };
  auto skip_ours = [&](std::size_t i) { return i < n && skippable_ours[i]; };
  auto skip_stock = [&](std::size_t j) { return j < m && skippable_stock[j]; };
  for (std::size_t i = n + 1; i-- > 0;)
    for (std::size_t j = m + 1; j-- > 0;) {
      int& c = at(i, j);
      if (i == n && j == m) c = 0;
      if (pair(i, j)) c = std::min(c, at(i + 1, j + 1));
      if (skip_ours(i)) c = std::min(c, at(i + 1, j) + 1);
      if (skip_stock(j)) c = std::min(c, at(i, j + 1) + 1);
    }
  if (at(0, 0) >= kImpossible) {
    v.fail(k, "lines differ away from the view's edge");
    return;
  }
  auto add_end = [&](const vision_model::OurEnd& o, const parser::Polar& s) {
    NoiseFit& fit = o.border != vision_model::Border::kNone ? v.line_border : v.line_end;
    for (const auto& t : vision_model::line_end_terms(o, s)) fit.add(k, t);
  };
  for (std::size_t i = 0, j = 0; i < n || j < m;) {
    if (pair(i, j) && at(i + 1, j + 1) == at(i, j)) {
      add_end(ends[i][0], b[j].begin);
      add_end(ends[i][1], b[j].end);
      ++i;
      ++j;
    } else if (skip_ours(i) && at(i + 1, j) + 1 == at(i, j)) {
      drop_ours.insert("L");
      ++v.lines_ours_only;
      ++i;
    } else {
      drop_stock.insert("L");
      ++v.lines_stock_only;
      v.lines_stock_uncut += !(vision_model::end_at_edge(b[j].begin, true) &&
                               vision_model::end_at_edge(b[j].end, true));
      ++j;
    }
  }
}

/// Compares the See contents of message `k`: what is seen, in which order (`*_keys`, of
/// see_keys), and the polar numbers.
inline void compare_see(VisionNoise& v, std::size_t k, const std::vector<std::string>& ours_keys,
                        const parser::Vision& ours, const std::vector<std::string>& stock_keys,
                        const parser::Vision& stock) {
  ++v.sees;
  std::multiset<std::string> drop_ours, drop_stock;
  compare_objects(v, k, ours, stock, drop_ours, drop_stock);
  compare_lines(v, k, ours, stock, drop_ours, drop_stock);
  // Lines with nan in them are in the text but not in the parsed Vision.
  v.lines_nan += stock.dropped_lines;
  for (int i = 0; i < ours.dropped_lines; ++i) drop_ours.insert("L");
  for (int i = 0; i < stock.dropped_lines; ++i) drop_stock.insert("L");
  // Ours come from the stock cut's float law of sines, which prints nan where a
  // rounded cosine leaves [-1, 1]; the noise-off stock server prints the same (check 4).
  v.lines_nan_ours += ours.dropped_lines;
  // What both saw, in the order printed.
  auto common = [](std::vector<std::string> keys, std::multiset<std::string> drop) {
    std::vector<std::string> kept;
    for (auto& key : keys) {
      if (const auto it = drop.find(key); it != drop.end()) {
        drop.erase(it);
        continue;
      }
      kept.push_back(std::move(key));
    }
    return kept;
  };
  if (common(ours_keys, drop_ours) != common(stock_keys, drop_stock))
    v.fail(k, "the items seen by both are printed in another order");
}

inline void print(const std::string& what, const VisionNoise& v) {
  std::printf(
      "[stock] %s See contents: %d Sees; seen by one server only: %d flags/posts/ball/parts at "
      "the edge, %d of our %d cut lines, %d stock lines (%d of them cut, not slivers); %d "
      "stock and %d of our lines with nan; %d differences the noise does not explain%s%s\n",
      what.c_str(), v.sees, v.objects_one_sided, v.lines_ours_only, v.lines_cut, v.lines_stock_only,
      v.lines_stock_uncut, v.lines_nan, v.lines_nan_ours, v.unexplained,
      v.unexplained ? ", the first: " : "",
      v.first_unexplained.c_str());
  for (const NoiseFit* f : {&v.object, &v.line_end, &v.line_border})
    std::printf("[stock]   %-36s %6d numbers: rms z %.3f, max z %.2f (message %zu)\n",
                f->name.c_str(), f->n, f->rms(), f->max_z, f->max_at);
}

}  // namespace rc3d::sim::server::test
