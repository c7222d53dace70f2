#pragma once
// Think time per cycle (from a percept's arrival to the reply's send), summarised.

#include <cstddef>
#include <vector>

namespace rc3d::agent {

struct ThinkTimeSummary {
  std::size_t cycles = 0;
  double p50_ms = 0.0;
  double p99_ms = 0.0;
  double max_ms = 0.0;
  double mean_ms = 0.0;
};

class ThinkTimer {
 public:
  void add(double ms) { samples_ms_.push_back(ms); }
  ThinkTimeSummary summary() const;

 private:
  std::vector<double> samples_ms_;
};

}  // namespace rc3d::agent
