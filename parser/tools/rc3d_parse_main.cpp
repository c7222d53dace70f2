// rc3d-parse: parse logs of SimSpark messages (one message per line) and print a
// summary and every error. Exit code 0 = every line parsed, 1 = some line did
// not, 2 = usage or I/O error.

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <map>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"

namespace {

using rc3d::parser::EffectorMessage;
using rc3d::parser::Perception;

constexpr std::string_view kUsage =
    "usage: rc3d-parse [--json] [--effectors] FILE...\n"
    "\n"
    "Parses logs of SimSpark messages, one message per line without the 4-byte\n"
    "length prefix (as in tests/data/rcssserver3d/*.txt). Empty lines are skipped.\n"
    "Prints a summary (messages, perceptors by kind, joints seen, vision frames) and\n"
    "every error as FILE:LINE: byte OFFSET: REASON on stderr.\n"
    "\n"
    "  --json       print the summary (errors included) as JSON on stdout\n"
    "  --effectors  the lines are agent-to-server effector messages (*.sent.txt)\n"
    "  --help       this text\n"
    "\n"
    "Exit status: 0 every line parsed, 1 some line had an error, 2 usage or I/O error.\n";

struct LineError {
  std::string file;
  std::size_t line = 0;
  std::size_t offset = 0;
  std::string reason;
};

struct Summary {
  std::size_t files = 0;
  std::size_t messages = 0;
  std::size_t bytes = 0;
  std::map<std::string, std::size_t> kinds;                  ///< perceptor or command kind -> count
  std::array<std::size_t, rc3d::nao::kJointCount> joints{};  ///< messages with that joint
  std::size_t vision_frames = 0;
  std::size_t dropped_lines = 0;
  std::vector<LineError> errors;
};

void count_perception(const Perception& p, Summary& s) {
  auto add = [&](const char* kind, std::size_t n) {
    if (n > 0) s.kinds[kind] += n;
  };
  add("time", p.time_s ? 1 : 0);
  add("GS", p.game_state ? 1 : 0);
  add("hear", p.hear.size());
  add("GYR", p.gyro_radps ? 1 : 0);
  add("ACC", p.acc_mps2 ? 1 : 0);
  add("HJ", static_cast<std::size_t>(p.joint_count()));
  std::size_t frp = 0;
  for (const auto& f : p.foot_pressure) frp += f ? 1 : 0;
  add("FRP", frp);
  add("See", p.has_vision ? 1 : 0);
  add("TCH", p.touch.size());
  add("AgentState", p.agent_state ? 1 : 0);
  add("unknown", static_cast<std::size_t>(p.unknown_perceptors));
  for (std::size_t i = 0; i < s.joints.size(); ++i) s.joints[i] += p.joint_angle_rad[i] ? 1 : 0;
  if (p.has_vision) {
    ++s.vision_frames;
    s.dropped_lines += static_cast<std::size_t>(p.vision.dropped_lines);
  }
}

void count_effectors(const EffectorMessage& m, Summary& s) {
  namespace cmd = rc3d::parser::command;
  for (const auto& c : m.commands) {
    const char* kind = std::visit(
        [](const auto& v) -> const char* {
          using T = std::decay_t<decltype(v)>;
          if constexpr (std::is_same_v<T, cmd::Scene>) return "scene";
          if constexpr (std::is_same_v<T, cmd::Init>) return "init";
          if constexpr (std::is_same_v<T, cmd::Beam>) return "beam";
          if constexpr (std::is_same_v<T, cmd::Hinge>) return "hinge";
          if constexpr (std::is_same_v<T, cmd::Say>) return "say";
          if constexpr (std::is_same_v<T, cmd::Syn>) return "syn";
          if constexpr (std::is_same_v<T, cmd::Pass>) return "pass";
          return "unknown";
        },
        c);
    ++s.kinds[kind];
    if (const auto* h = std::get_if<cmd::Hinge>(&c))
      ++s.joints[static_cast<std::size_t>(rc3d::nao::index(h->joint))];
  }
}

/// False on an I/O error (reported on stderr).
bool parse_file(const std::string& path, bool effectors, Summary& s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": cannot open\n";
    return false;
  }
  ++s.files;
  Perception perception;
  EffectorMessage message;
  std::string line;
  for (std::size_t number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    ++s.messages;
    s.bytes += line.size();
    if (effectors) {
      rc3d::parser::parse_effector_message(line, message);
      count_effectors(message, s);
      for (const auto& e : message.errors) s.errors.push_back({path, number, e.offset, e.reason});
    } else {
      const rc3d::parser::Status status = rc3d::parser::parse_perception(line, perception);
      if (status) {
        count_perception(perception, s);
      } else {
        s.errors.push_back({path, number, status.error().offset, status.error().reason});
      }
    }
  }
  return true;
}

std::string json_string(std::string_view text) {
  std::string out = "\"";
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u >= 0x7F) {
      char buffer[8];
      std::snprintf(buffer, sizeof(buffer), "\\u%04x", u);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

void print_text(const Summary& s, bool effectors) {
  std::cout << "files: " << s.files << "\nmessages: " << s.messages << " (" << s.bytes
            << " bytes)\n"
            << (effectors ? "commands" : "perceptors") << " by kind:\n";
  for (const auto& [kind, count] : s.kinds) std::cout << "  " << kind << ": " << count << "\n";
  std::cout << "joints seen (" << (effectors ? "commands" : "messages") << "):";
  int seen = 0;
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    if (s.joints[i] == 0) continue;
    const auto& names = rc3d::nao::kJointNames[i];
    std::cout << " " << (effectors ? names.effector : names.perceptor) << "=" << s.joints[i];
    ++seen;
  }
  std::cout << (seen == 0 ? " none" : "") << "\n";
  std::cout << "distinct joints: " << seen << "\n";
  if (!effectors)
    std::cout << "vision frames: " << s.vision_frames
              << " (lines dropped for nan: " << s.dropped_lines << ")\n";
  std::cout << "errors: " << s.errors.size() << "\n";
}

void print_json(const Summary& s, bool effectors) {
  std::cout << "{\"files\": " << s.files << ", \"messages\": " << s.messages
            << ", \"bytes\": " << s.bytes << ", \"direction\": \""
            << (effectors ? "agent-to-server" : "server-to-agent") << "\", \"kinds\": {";
  bool first = true;
  for (const auto& [kind, count] : s.kinds) {
    std::cout << (first ? "" : ", ") << json_string(kind) << ": " << count;
    first = false;
  }
  std::cout << "}, \"joints\": {";
  first = true;
  int seen = 0;
  for (std::size_t i = 0; i < s.joints.size(); ++i) {
    if (s.joints[i] == 0) continue;
    const auto& names = rc3d::nao::kJointNames[i];
    std::cout << (first ? "" : ", ") << json_string(effectors ? names.effector : names.perceptor)
              << ": " << s.joints[i];
    first = false;
    ++seen;
  }
  std::cout << "}, \"distinct_joints\": " << seen << ", \"vision_frames\": " << s.vision_frames
            << ", \"dropped_lines\": " << s.dropped_lines << ", \"errors\": [";
  first = true;
  for (const auto& e : s.errors) {
    std::cout << (first ? "" : ", ") << "{\"file\": " << json_string(e.file)
              << ", \"line\": " << e.line << ", \"offset\": " << e.offset
              << ", \"reason\": " << json_string(e.reason) << "}";
    first = false;
  }
  std::cout << "]}\n";
}

}  // namespace

int main(int argc, char** argv) {
  bool json = false;
  bool effectors = false;
  std::vector<std::string> files;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::cout << kUsage;
      return 0;
    }
    if (arg == "--json") {
      json = true;
    } else if (arg == "--effectors") {
      effectors = true;
    } else if (arg.starts_with("-") && arg != "-") {
      std::cerr << "rc3d-parse: unknown option " << arg << "\n" << kUsage;
      return 2;
    } else {
      files.emplace_back(arg);
    }
  }
  if (files.empty()) {
    std::cerr << kUsage;
    return 2;
  }
  Summary summary;
  bool io_ok = true;
  for (const auto& file : files) io_ok = parse_file(file, effectors, summary) && io_ok;
  for (const auto& e : summary.errors)
    std::cerr << e.file << ":" << e.line << ": byte " << e.offset << ": " << e.reason << "\n";
  if (json) {
    print_json(summary, effectors);
  } else {
    print_text(summary, effectors);
  }
  if (!io_ok) return 2;
  return summary.errors.empty() ? 0 : 1;
}
