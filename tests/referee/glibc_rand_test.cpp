// GlibcRand against the C library's own rand() (this is a glibc system, as the stock
// server's), and random_shuffle against libstdc++'s std::random_shuffle over it.
#include <gtest/gtest.h>

#include "rc3d/sim/referee/glibc_rand.hpp"

#include <algorithm>
#include <cstdlib>
#include <numeric>
#include <vector>

namespace rc3d::sim::referee {
namespace {

TEST(GlibcRand, FirstValuesOfTheUnseededStream) {
  GlibcRand rand;
  EXPECT_EQ(rand.next(), 1804289383);
  EXPECT_EQ(rand.next(), 846930886);
  EXPECT_EQ(rand.next(), 1681692777);
  EXPECT_EQ(rand.next(), 1714636915);
  EXPECT_EQ(rand.calls(), 4u);
}

TEST(GlibcRand, EqualsTheCLibrarysRandForAHundredThousandCalls) {
  std::srand(1);
  GlibcRand rand;
  for (int k = 0; k < 100000; ++k) ASSERT_EQ(rand.next(), std::rand()) << "call " << k;
  std::srand(12345);
  rand.reset(12345);
  for (int k = 0; k < 1000; ++k) ASSERT_EQ(rand.next(), std::rand()) << "seed 12345, call " << k;
}

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wdeprecated-declarations"
TEST(GlibcRand, ShuffleEqualsLibstdcxxRandomShuffle) {
  std::srand(1);
  GlibcRand rand;
  for (std::size_t n : {0u, 1u, 2u, 3u, 11u, 22u}) {
    std::vector<int> ours(n);
    std::iota(ours.begin(), ours.end(), 1);
    std::vector<int> theirs = ours;
    const auto before = rand.calls();
    random_shuffle(ours, rand);
    std::random_shuffle(theirs.begin(), theirs.end());
    EXPECT_EQ(ours, theirs) << n << " elements";
    EXPECT_EQ(rand.calls() - before, n == 0 ? 0u : n - 1) << "n - 1 draws";
  }
}
#pragma GCC diagnostic pop

}  // namespace
}  // namespace rc3d::sim::referee
