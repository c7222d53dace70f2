#pragma once
// Access to the messages captured from the real rcssserver3d (tests/data/rcssserver3d).

#include <gtest/gtest.h>

#include <fstream>
#include <string>
#include <vector>

namespace rc3d::parser::test {

inline std::string capture_path(const std::string& name) {
  return std::string(RC3D_SHARED_DATA_DIR) + "/" + name;
}

/// Lines of a capture file. A missing or empty file is a test failure.
inline std::vector<std::string> read_capture(const std::string& name) {
  std::ifstream in(capture_path(name), std::ios::binary);
  std::vector<std::string> lines;
  if (!in) {
    ADD_FAILURE() << "missing capture " << capture_path(name);
    return lines;
  }
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  if (lines.empty()) ADD_FAILURE() << "empty capture " << capture_path(name);
  return lines;
}

/// Server-to-agent captures (every *.txt except monitor.txt and *.sent.txt).
inline const std::vector<std::string> kPerceptCaptures{"standing.txt", "moving.txt", "type4.txt",
                                                       "unitvel_he1.txt"};
/// Agent-to-server captures.
inline const std::vector<std::string> kSentCaptures{"standing.sent.txt", "moving.sent.txt",
                                                    "type4.sent.txt", "unitvel_he1.sent.txt"};

}  // namespace rc3d::parser::test
