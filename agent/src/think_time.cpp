#include "rc3d/agent/think_time.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace rc3d::agent {

ThinkTimeSummary ThinkTimer::summary() const {
  ThinkTimeSummary s;
  s.cycles = samples_ms_.size();
  if (samples_ms_.empty()) return s;
  std::vector<double> v = samples_ms_;
  std::sort(v.begin(), v.end());
  // Nearest-rank percentiles.
  const auto rank = [&](double p) {
    const auto r = static_cast<std::size_t>(std::ceil(p * static_cast<double>(v.size())));
    return v[std::clamp<std::size_t>(r, 1, v.size()) - 1];
  };
  s.p50_ms = rank(0.50);
  s.p99_ms = rank(0.99);
  s.max_ms = v.back();
  s.mean_ms = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  return s;
}

}  // namespace rc3d::agent
