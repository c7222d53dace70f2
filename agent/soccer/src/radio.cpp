#include "rc3d/soccer/radio.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace rc3d::soccer::radio {
namespace {

/// The say alphabet (protocol.md §6.3): printable ASCII without the parentheses.
constexpr std::array<char, 92> make_alphabet() {
  std::array<char, 92> a{};
  std::size_t n = 0;
  for (int c = 0x21; c <= 0x7E; ++c)
    if (c != '(' && c != ')') a[n++] = static_cast<char>(c);
  return a;
}
constexpr std::array<char, 92> kAlphabet = make_alphabet();
constexpr int kBase = static_cast<int>(kAlphabet.size());
constexpr int kPairLevels = kBase * kBase;  ///< values of a two-character field
constexpr int kFlagCombos = 8;              ///< fallen, on_ball, ball known

int symbol_index(char c) {
  if (c < 0x21 || c > 0x7E || c == '(' || c == ')') return -1;
  return c > ')' ? c - 0x21 - 2 : c - 0x21;
}

void put_pair(std::string& out, int value) {
  out += kAlphabet[static_cast<std::size_t>(value / kBase)];
  out += kAlphabet[static_cast<std::size_t>(value % kBase)];
}

int quantise(double v, double max_abs) {
  const double u = (std::clamp(v, -max_abs, max_abs) + max_abs) / (2.0 * max_abs);
  return static_cast<int>(std::lround(u * (kPairLevels - 1)));
}
double dequantise(int q, double max_abs) {
  return static_cast<double>(q) / (kPairLevels - 1) * 2.0 * max_abs - max_abs;
}

/// FNV-1a over the team name and the body, reduced to a two-character field.
int check_sum(std::string_view team, std::string_view body) {
  std::uint32_t h = 2166136261u;
  for (const std::string_view part : {team, std::string_view("|"), body})
    for (const char c : part) {
      h ^= static_cast<unsigned char>(c);
      h *= 16777619u;
    }
  return static_cast<int>(h % static_cast<std::uint32_t>(kPairLevels));
}

}  // namespace

std::string encode(const TeamMessage& m, std::string_view team) {
  std::string out;
  out.reserve(kMessageLength);
  const int flags = (m.fallen ? 1 : 0) | (m.on_ball ? 2 : 0) | (m.ball_m ? 4 : 0);
  const int unum = std::clamp(m.unum, 1, kMaxUnum);
  out += kAlphabet[static_cast<std::size_t>((unum - 1) + kMaxUnum * flags)];
  put_pair(out, quantise(m.position_m.x(), kMaxAbsX_m));
  put_pair(out, quantise(m.position_m.y(), kMaxAbsY_m));
  const Vec2 ball = m.ball_m.value_or(Vec2::Zero());
  put_pair(out, quantise(ball.x(), kMaxAbsX_m));
  put_pair(out, quantise(ball.y(), kMaxAbsY_m));
  const long age = std::lround(std::clamp(m.ball_age_s, 0.0, (kBase - 1) * kAgeStep_s) / kAgeStep_s);
  out += kAlphabet[static_cast<std::size_t>(age)];
  put_pair(out, check_sum(team, out));
  return out;
}

std::optional<TeamMessage> decode(std::string_view text, std::string_view team) {
  if (text.size() != kMessageLength) return std::nullopt;
  std::array<int, kMessageLength> v{};
  for (std::size_t i = 0; i < kMessageLength; ++i)
    if ((v[i] = symbol_index(text[i])) < 0) return std::nullopt;
  const auto pair = [&v](std::size_t i) { return v[i] * kBase + v[i + 1]; };
  if (pair(10) != check_sum(team, text.substr(0, 10))) return std::nullopt;
  const int flags = v[0] / kMaxUnum;
  if (flags >= kFlagCombos) return std::nullopt;
  TeamMessage m;
  m.unum = v[0] % kMaxUnum + 1;
  m.fallen = (flags & 1) != 0;
  m.on_ball = (flags & 2) != 0;
  m.position_m = {dequantise(pair(1), kMaxAbsX_m), dequantise(pair(3), kMaxAbsY_m)};
  if ((flags & 4) != 0) m.ball_m = Vec2(dequantise(pair(5), kMaxAbsX_m), dequantise(pair(7), kMaxAbsY_m));
  m.ball_age_s = v[9] * kAgeStep_s;
  return m;
}

long cycle_of(double server_time_s) { return std::lround(server_time_s / 0.02); }

bool my_turn(double server_time_s, int unum, int team_size) {
  const long cycle = cycle_of(server_time_s);
  if (cycle % 2 != 0 || team_size <= 0) return false;
  return (cycle / 2) % team_size == unum - 1;
}

}  // namespace rc3d::soccer::radio
