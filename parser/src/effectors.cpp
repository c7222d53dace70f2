// CommandWriter: agent-side effector messages (protocol.md §6).

#include "rc3d/parser/effectors.hpp"

#include <cassert>
#include <cmath>
#include <numbers>

#include "format.hpp"
#include "rc3d/parser/framing.hpp"

namespace rc3d::parser {
namespace {

constexpr double kRadToDeg = 180.0 / std::numbers::pi;
constexpr std::size_t kMaxTeamNameLength = 64;

constexpr bool is_token_byte(char c) {
  const auto u = static_cast<unsigned char>(c);
  return u >= 0x21 && u <= 0x7E && c != '(' && c != ')';
}

Status validate_token(std::string_view text, std::size_t max_length, const char* empty_reason,
                      const char* long_reason, const char* byte_reason) {
  if (text.empty()) return ParseError{0, empty_reason};
  for (std::size_t i = 0; i < text.size(); ++i)
    if (!is_token_byte(text[i])) return ParseError{i, byte_reason};
  if (text.size() > max_length) return ParseError{max_length, long_reason};
  return {};
}

}  // namespace

Status validate_say_message(std::string_view message) noexcept {
  return validate_token(message, kMaxSayLength, "empty say message",
                        "say message longer than 20 characters",
                        "say message byte outside 0x21-0x7E or a parenthesis");
}

Status validate_team_name(std::string_view team) noexcept {
  return validate_token(team, kMaxTeamNameLength, "empty team name",
                        "team name longer than 64 characters",
                        "team name byte outside 0x21-0x7E or a parenthesis");
}

CommandWriter::CommandWriter(int decimals) : decimals_(decimals) {
  assert(decimals >= 0 && decimals <= 9);
  message_.reserve(512);
}

void CommandWriter::append_number(double value) {
  detail::append_fixed(message_, value, decimals_);
}

void CommandWriter::scene(nao::RobotType type) {
  if (type == nao::RobotType::kType0) {
    message_.append("(scene rsg/agent/nao/nao.rsg)");
    return;
  }
  message_.append("(scene rsg/agent/nao/nao_hetero.rsg ");
  detail::append_int(message_, static_cast<int>(type));
  message_.push_back(')');
}

Status CommandWriter::init(int unum, std::string_view team) {
  if (unum < 0 || unum > 11) return ParseError{0, "unum outside 0-11"};
  if (Status valid = validate_team_name(team); !valid) return valid;
  message_.append("(init (unum ");
  detail::append_int(message_, unum);
  message_.append(")(teamname ");
  message_.append(team);
  message_.append("))");
  return {};
}

Status CommandWriter::beam(double x_m, double y_m, double rot_rad) {
  if (!std::isfinite(x_m) || !std::isfinite(y_m) || !std::isfinite(rot_rad))
    return ParseError{0, "beam with a non-finite value"};
  message_.append("(beam ");
  append_number(x_m);
  message_.push_back(' ');
  append_number(y_m);
  message_.push_back(' ');
  append_number(rot_rad * kRadToDeg);
  message_.push_back(')');
  return {};
}

Status CommandWriter::hinge(nao::JointId joint, double velocity_radps) {
  if (!std::isfinite(velocity_radps)) return ParseError{0, "hinge velocity is not finite"};
  message_.push_back('(');
  message_.append(nao::joint_names(joint).effector);
  message_.push_back(' ');
  append_number(velocity_radps);
  message_.push_back(')');
  return {};
}

Status CommandWriter::say(std::string_view message) {
  if (Status valid = validate_say_message(message); !valid) return valid;
  message_.append("(say ");
  message_.append(message);
  message_.push_back(')');
  return {};
}

void CommandWriter::pass() {
  message_.append("(pass)");
}

void CommandWriter::syn() {
  message_.append("(syn)");
}

void CommandWriter::append_frame_to(std::string& out) const {
  append_frame(out, message_);
}

}  // namespace rc3d::parser
