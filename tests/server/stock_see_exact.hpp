#pragma once
// See compared whole, for the stock recordings made with the vision noise off
// (tests/data/rcssserver3d-0.7.3/README.md, vision_*): every item of every See, in
// order, as text. Flags, goal posts, the ball, each robot's visible parts, mypos,
// myorien, ballpos and the lines, each number to the printed precision; an item only
// one server shows is a difference in what is in view.

#include <array>
#include <cstddef>
#include <cstdio>
#include <string>
#include <string_view>
#include <vector>

namespace rc3d::sim::server::test {

/// The top-level items of a message's See, as text, in order ("(F1L (pol ..))",
/// "(P (team T) (id 1) (head (pol ..)) ..)", "(L (pol ..) (pol ..))", ...); empty
/// without a See.
inline std::vector<std::string> see_items(std::string_view message) {
  std::vector<std::string> items;
  const auto see = message.find("(See ");
  if (see == std::string_view::npos) return items;
  int depth = 0;
  std::size_t start = 0;
  for (std::size_t i = see; i < message.size(); ++i) {
    const char c = message[i];
    if (c == '(') {
      if (++depth == 2) start = i;
    } else if (c == ')') {
      if (depth == 2) items.emplace_back(message.substr(start, i + 1 - start));
      if (--depth == 0) break;
    }
  }
  return items;
}

/// What kind of thing a See item is.
enum class SeeKind : std::size_t { kFlag, kGoalPost, kBall, kPlayer, kLine, kGroundTruth };
inline constexpr std::array<const char*, 6> kSeeKindNames{
    "flags", "goal posts", "balls", "players", "lines", "mypos/myorien/ballpos"};

inline SeeKind see_kind(std::string_view item) {
  if (item.starts_with("(F")) return SeeKind::kFlag;
  if (item.starts_with("(G")) return SeeKind::kGoalPost;
  if (item.starts_with("(B ")) return SeeKind::kBall;
  if (item.starts_with("(P ")) return SeeKind::kPlayer;
  if (item.starts_with("(L ")) return SeeKind::kLine;
  return SeeKind::kGroundTruth;
}

/// See compared item by item over a recording.
struct SeeExact {
  int sees = 0;                         ///< messages with a See in both streams
  int see_presence = 0;                 ///< messages with a See in one stream only
  std::array<int, 6> items{};           ///< stock items, by SeeKind
  std::array<int, 6> differing{};       ///< stock items that differ from ours or are missing
  std::array<int, 6> ours_only{};       ///< our items the stock See has not
  int player_parts = 0;                 ///< body parts in the stock items
  std::string first;                    ///< the first difference: message, both items

  int differences() const {
    int n = see_presence;
    for (std::size_t k = 0; k < items.size(); ++k) n += differing[k] + ours_only[k];
    return n;
  }

  /// Message k: the stock See against ours, item i against item i (so an item in view
  /// on one server only shows as a difference, as does the order).
  void add(std::size_t k, std::string_view ours_message, std::string_view stock_message) {
    const auto ours = see_items(ours_message);
    const auto stock = see_items(stock_message);
    const bool has_ours = ours_message.find("(See ") != std::string_view::npos;
    const bool has_stock = stock_message.find("(See ") != std::string_view::npos;
    if (has_ours != has_stock) {
      ++see_presence;
      note(k, has_ours ? "See" : "-", has_stock ? "See" : "-");
      return;
    }
    if (!has_stock) return;
    ++sees;
    for (std::size_t i = 0; i < stock.size(); ++i) {
      const auto kind = static_cast<std::size_t>(see_kind(stock[i]));
      ++items[kind];
      if (kind == static_cast<std::size_t>(SeeKind::kPlayer))
        for (std::size_t at = stock[i].find("(pol "); at != std::string::npos;
             at = stock[i].find("(pol ", at + 1))
          ++player_parts;
      if (i < ours.size() && ours[i] == stock[i]) continue;
      ++differing[kind];
      note(k, i < ours.size() ? ours[i] : "-", stock[i]);
    }
    for (std::size_t i = stock.size(); i < ours.size(); ++i) {
      ++ours_only[static_cast<std::size_t>(see_kind(ours[i]))];
      note(k, ours[i], "-");
    }
  }

  void print(const std::string& name) const {
    std::printf("[stock] %s: %d Sees compared whole, %d differences;", name.c_str(), sees,
                differences());
    for (std::size_t k = 0; k < items.size(); ++k)
      std::printf(" %s %d (%d differ, %d ours only)", kSeeKindNames[k], items[k], differing[k],
                  ours_only[k]);
    std::printf("; %d body parts%s%s\n", player_parts, first.empty() ? "" : "; first: ",
                first.c_str());
  }

 private:
  void note(std::size_t k, std::string_view ours, std::string_view stock) {
    if (!first.empty()) return;
    first = "message " + std::to_string(k) + ": ours " + std::string(ours) + ", stock " +
            std::string(stock);
  }
};

}  // namespace rc3d::sim::server::test
