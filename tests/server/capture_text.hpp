#pragma once
// Text helpers shared by the server tests that compare with the real server's captures.

#include <cstddef>
#include <fstream>
#include <string>

namespace rc3d::sim::server::test {

/// Line `line_number` (1-based) of a capture in tests/data/rcssserver3d; empty if absent.
inline std::string capture_line(const std::string& file, int line_number) {
  std::ifstream in(std::string(RC3D_SHARED_DATA_DIR) + "/" + file);
  std::string line;
  for (int i = 0; i < line_number && std::getline(in, line); ++i) {
  }
  return line;
}

/// The first balanced list of a monitor message.
inline std::string first_list(const std::string& message) {
  int depth = 0;
  for (std::size_t i = 0; i < message.size(); ++i) {
    if (message[i] == '(') ++depth;
    if (message[i] == ')' && --depth == 0) return message.substr(0, i + 1);
  }
  return {};
}

}  // namespace rc3d::sim::server::test
