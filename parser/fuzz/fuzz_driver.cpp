// Stand-in for libFuzzer when the compiler is not clang: runs
// LLVMFuzzerTestOneInput on seed messages (lines of the given files) and random
// mutations of them, until -max_total_time=S seconds or -runs=N inputs.
//
//   rc3d-parser-fuzz [-max_total_time=S] [-runs=N] [-seed=N] FILE...

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <string_view>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {

void run(const std::string& input) {
  LLVMFuzzerTestOneInput(reinterpret_cast<const std::uint8_t*>(input.data()), input.size());
}

std::string mutate(const std::string& seed, const std::vector<std::string>& seeds,
                   std::mt19937_64& rng) {
  static constexpr std::string_view kDictionary[] = {"(",     ")",
                                                     " ",     "nan",
                                                     "-nan",  "inf",
                                                     "1e400", "-0.000",
                                                     "(See ", "(HJ (n hj1) (ax 1.00))",
                                                     "(pol ", "(L ",
                                                     "(P ",   "\xFF\xFF\xFF\xFF",
                                                     "self",  "(syn)",
                                                     "(he1 ", "(say ",
                                                     "e-308"};
  std::string s = seed;
  const int edits = 1 + static_cast<int>(rng() % 8);
  for (int e = 0; e < edits; ++e) {
    const std::size_t at = s.empty() ? 0 : rng() % (s.size() + 1);
    switch (rng() % 6) {
      case 0:
        if (!s.empty() && at < s.size()) s[at] = static_cast<char>(rng());
        break;
      case 1:
        if (at < s.size()) s.erase(at, 1 + rng() % 32);
        break;
      case 2:
        if (at < s.size()) s.insert(at, s.substr(at, 1 + rng() % 64));
        break;
      case 3:
        s.insert(at, kDictionary[rng() % std::size(kDictionary)]);
        break;
      case 4: {
        const std::string& other = seeds[rng() % seeds.size()];
        if (!other.empty()) s.insert(at, other.substr(rng() % other.size(), 1 + rng() % 200));
        break;
      }
      default:
        s.resize(at);  // truncation
        break;
    }
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  double max_seconds = 10.0;
  long long max_runs = -1;
  std::uint64_t seed = 1;
  std::vector<std::string> seeds{""};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg.rfind("-max_total_time=", 0) == 0) {
      max_seconds = std::atof(arg.c_str() + 16);
    } else if (arg.rfind("-runs=", 0) == 0) {
      max_runs = std::atoll(arg.c_str() + 6);
    } else if (arg.rfind("-seed=", 0) == 0) {
      seed = std::strtoull(arg.c_str() + 6, nullptr, 10);
    } else if (arg == "-help=1" || arg == "--help") {
      std::puts("usage: rc3d-parser-fuzz [-max_total_time=S] [-runs=N] [-seed=N] FILE...");
      return 0;
    } else {
      std::ifstream in(arg, std::ios::binary);
      if (!in) {
        std::fprintf(stderr, "rc3d-parser-fuzz: cannot open %s\n", arg.c_str());
        return 2;
      }
      for (std::string line; std::getline(in, line);) seeds.push_back(line);
    }
  }
  for (const auto& s : seeds) run(s);  // every seed as is
  std::mt19937_64 rng(seed);
  const auto start = std::chrono::steady_clock::now();
  long long runs = 0;
  for (;; ++runs) {
    if (max_runs >= 0 && runs >= max_runs) break;
    if ((runs & 63) == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() >=
            max_seconds)
      break;
    if (rng() % 16 == 0) {
      std::string random(rng() % 512, '\0');
      for (char& c : random) c = static_cast<char>(rng());
      run(random);
    } else {
      run(mutate(seeds[rng() % seeds.size()], seeds, rng));
    }
  }
  std::printf("rc3d-parser-fuzz: %zu seeds, %lld mutated inputs, no crash\n", seeds.size(), runs);
  return 0;
}
