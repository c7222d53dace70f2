// rc3d-parser-bench: parse_perception / write_perception / parse_effector_message on
// the messages captured from the real rcssserver3d. One iteration = one message, so
// "Time" is ns per message; items_per_second = messages/s, bytes_per_second = MB/s.
//
//   build/release/parser/rc3d-parser-bench --benchmark_repetitions=5
//       --benchmark_report_aggregates_only=true   (one command line)

#include <benchmark/benchmark.h>

#include <fstream>
#include <string>
#include <vector>

#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"

namespace {

using rc3d::parser::Perception;

std::vector<std::string> read_lines(const std::string& name) {
  std::ifstream in(std::string(RC3D_SHARED_DATA_DIR) + "/" + name, std::ios::binary);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) lines.push_back(line);
  return lines;
}

enum class Kind { kVision, kNoVision, kAll };

/// Percept messages of every capture, filtered by whether they carry See.
const std::vector<std::string>& percepts(Kind kind) {
  static const auto load = [](Kind k) {
    std::vector<std::string> out;
    for (const char* file : {"standing.txt", "moving.txt", "type4.txt", "unitvel_he1.txt"}) {
      for (auto& line : read_lines(file)) {
        const bool vision = line.find("(See ") != std::string::npos;
        if (k == Kind::kAll || (k == Kind::kVision) == vision) out.push_back(std::move(line));
      }
    }
    return out;
  };
  static const std::vector<std::string> vision = load(Kind::kVision);
  static const std::vector<std::string> no_vision = load(Kind::kNoVision);
  static const std::vector<std::string> all = load(Kind::kAll);
  return kind == Kind::kVision ? vision : kind == Kind::kNoVision ? no_vision : all;
}

void BM_ParsePerception(benchmark::State& state, Kind kind) {
  const auto& messages = percepts(kind);
  if (messages.empty()) {
    state.SkipWithError("captures not found in " RC3D_SHARED_DATA_DIR);
    return;
  }
  Perception p;
  std::size_t i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    const std::string& msg = messages[i];
    const auto status = rc3d::parser::parse_perception(msg, p);
    benchmark::DoNotOptimize(status);
    benchmark::DoNotOptimize(p);
    if (!status) {
      state.SkipWithError("parse error");
      break;
    }
    bytes += msg.size();
    if (++i == messages.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_WritePerception(benchmark::State& state, Kind kind) {
  const auto& messages = percepts(kind);
  if (messages.empty()) {
    state.SkipWithError("captures not found in " RC3D_SHARED_DATA_DIR);
    return;
  }
  std::vector<Perception> parsed(messages.size());
  for (std::size_t k = 0; k < messages.size(); ++k)
    if (!rc3d::parser::parse_perception(messages[k], parsed[k])) {
      state.SkipWithError("parse error");
      return;
    }
  std::string out;
  out.reserve(8192);
  std::size_t i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    out.clear();
    rc3d::parser::write_perception(parsed[i], out, 2);
    benchmark::DoNotOptimize(out.data());
    bytes += out.size();
    if (++i == parsed.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_ParseEffectorMessage(benchmark::State& state) {
  std::vector<std::string> messages;
  for (const char* file : {"standing.sent.txt", "moving.sent.txt", "type4.sent.txt"})
    for (auto& line : read_lines(file)) messages.push_back(std::move(line));
  if (messages.empty()) {
    state.SkipWithError("captures not found in " RC3D_SHARED_DATA_DIR);
    return;
  }
  rc3d::parser::EffectorMessage m;
  std::size_t i = 0;
  std::size_t bytes = 0;
  for (auto _ : state) {
    rc3d::parser::parse_effector_message(messages[i], m);
    benchmark::DoNotOptimize(m.commands.data());
    bytes += messages[i].size();
    if (++i == messages.size()) i = 0;
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
  state.SetBytesProcessed(static_cast<std::int64_t>(bytes));
}

void BM_FrameDecoder(benchmark::State& state) {
  // A stream of every vision message, fed in 1400-byte segments (a TCP MSS).
  std::string stream;
  for (const auto& m : percepts(Kind::kAll)) rc3d::parser::append_frame(stream, m);
  if (stream.empty()) {
    state.SkipWithError("captures not found in " RC3D_SHARED_DATA_DIR);
    return;
  }
  std::size_t frames = 0;
  for (auto _ : state) {
    rc3d::parser::FrameDecoder decoder;
    for (std::size_t pos = 0; pos < stream.size(); pos += 1400) {
      decoder.feed(std::string_view(stream).substr(pos, 1400));
      while (auto f = decoder.next()) {
        benchmark::DoNotOptimize(f->data());
        ++frames;
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(frames));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * stream.size()));
}

BENCHMARK_CAPTURE(BM_ParsePerception, vision, Kind::kVision);
BENCHMARK_CAPTURE(BM_ParsePerception, no_vision, Kind::kNoVision);
BENCHMARK_CAPTURE(BM_ParsePerception, all, Kind::kAll);
BENCHMARK_CAPTURE(BM_WritePerception, vision, Kind::kVision);
BENCHMARK_CAPTURE(BM_WritePerception, no_vision, Kind::kNoVision);
BENCHMARK(BM_ParseEffectorMessage);
BENCHMARK(BM_FrameDecoder);

}  // namespace

BENCHMARK_MAIN();
