// glibc's random_r TYPE_3 generator (degree 31, separation 3), written from its
// definition: see glibc_rand.hpp.
#include "rc3d/sim/referee/glibc_rand.hpp"

namespace rc3d::sim::referee {
namespace {

constexpr std::uint64_t kDegree = 31;
constexpr std::uint64_t kSeparation = 3;
constexpr std::uint64_t kRing = 34;
/// srandom discards 10 · degree values; the first rand() is r[344].
constexpr std::uint64_t kDiscarded = 10 * kDegree + kRing;

}  // namespace

void GlibcRand::reset(std::uint32_t seed) {
  // srandom_r: seed 0 is taken as 1; the Lehmer sequence in signed 32-bit
  // arithmetic (Schrage's method avoids the overflow, the result is the same).
  std::int64_t word = seed == 0 ? 1 : seed;
  ring_[0] = static_cast<std::uint32_t>(word);
  for (std::uint64_t i = 1; i < kDegree; ++i) {
    word = (16807 * word) % 2147483647;
    if (word < 0) word += 2147483647;
    ring_[i] = static_cast<std::uint32_t>(word);
  }
  for (std::uint64_t i = kDegree; i < kRing; ++i) ring_[i] = ring_[i - kDegree];
  index_ = kRing;
  while (index_ < kDiscarded) step();
  calls_ = 0;
}

std::uint32_t GlibcRand::step() {
  const std::uint32_t r =
      ring_[(index_ - kDegree) % kRing] + ring_[(index_ - kSeparation) % kRing];
  ring_[index_ % kRing] = r;
  ++index_;
  return r;
}

int GlibcRand::next() {
  ++calls_;
  return static_cast<int>(step() >> 1);
}

}  // namespace rc3d::sim::referee
