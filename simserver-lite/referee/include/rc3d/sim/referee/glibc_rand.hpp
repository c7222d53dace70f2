#pragma once
// The random stream the stock referee draws from: glibc's rand() (never seeded, so
// seed 1; the TYPE_3 additive feedback generator of random_r), and libstdc++'s
// std::random_shuffle on top of it. Replaying it call for call from the first call of
// the process gives the stock server's coins and shuffles (docs/referee.md §4.11).

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace rc3d::sim::referee {

/// glibc's rand(): r[0] = seed, r[i] = 16807·r[i−1] mod (2³¹ − 1) for i = 1…30,
/// r[i] = r[i−31] for i = 31…33, then r[i] = r[i−31] + r[i−3] (mod 2³²); the k-th
/// output is r[k + 344] >> 1 (the first 310 values are discarded by srandom).
class GlibcRand {
 public:
  explicit GlibcRand(std::uint32_t seed = 1) { reset(seed); }

  /// The next rand() value, in [0, 2³¹ − 1].
  int next();
  /// Back to the state after srand(seed).
  void reset(std::uint32_t seed = 1);
  /// Number of values drawn since the last reset.
  std::uint64_t calls() const { return calls_; }

 private:
  std::uint32_t step();

  std::array<std::uint32_t, 34> ring_{};  ///< the last 34 r[i], r[i] at i % 34
  std::uint64_t index_ = 0;               ///< i of the next r[i]
  std::uint64_t calls_ = 0;
};

/// libstdc++'s std::random_shuffle(first, last) over `rand`: for i = 1…n−1, swap v[i]
/// with v[rand() % (i + 1)]; n − 1 draws for n ≥ 1, none for an empty range.
template <typename T>
void random_shuffle(std::vector<T>& v, GlibcRand& rand) {
  for (std::size_t i = 1; i < v.size(); ++i) {
    const auto j = static_cast<std::size_t>(rand.next()) % (i + 1);
    if (i != j) std::swap(v[i], v[j]);
  }
}

}  // namespace rc3d::sim::referee
