// rc3d-dribble: one unopposed dribble episode (dribble_episode.hpp) on
// simserver-lite in process; prints its figures as one JSON line. Run by
// ./run experiment dribble (python/rc3d/experiments/dribble.py).
#include <charconv>
#include <iostream>
#include <string>
#include <string_view>

#include "dribble_episode.hpp"

namespace {

int usage() {
  std::cerr << "usage: rc3d-dribble --spot NAME [--seed N] [--type 0-4] [--timeout S] [--no-noise] [--trace]\n"
               "                    [--param NAME=VALUE]...\n"
               "       rc3d-dribble --list-spots | --list-params\n";
  return 2;
}

template <typename T>
bool parse(std::string_view text, T& value) {
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

int main(int argc, char** argv) {
  namespace t = rc3d::soccer::test;
  t::DribbleEpisodeOptions o;
  std::string spot;
  for (int i = 1; i < argc; ++i) {
    const std::string_view a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--list-spots") {
      for (const auto& s : t::dribble_spots()) std::cout << s.name << "\n";
      return 0;
    } else if (a == "--list-params") {
      for (const auto& n : t::dribble_param_names()) std::cout << n << "\n";
      return 0;
    } else if (a == "--param" && has_value) {
      const std::string_view kv = argv[++i];
      const auto eq = kv.find('=');
      double value = 0.0;
      rc3d::soccer::SoccerBehaviour::Params probe;
      if (eq == std::string_view::npos || !parse(kv.substr(eq + 1), value) ||
          !t::set_dribble_param(probe, std::string(kv.substr(0, eq)), value)) {
        std::cerr << "rc3d-dribble: bad --param '" << kv << "' (NAME=VALUE, --list-params)\n";
        return 2;
      }
      o.params.emplace_back(kv.substr(0, eq), value);
    } else if (a == "--trace") {
      o.trace = &std::cerr;
    } else if (a == "--no-noise") {
      o.noise = false;
    } else if (a == "--spot" && has_value) {
      spot = argv[++i];
    } else if (a == "--seed" && has_value) {
      if (!parse(argv[++i], o.seed)) return usage();
    } else if (a == "--type" && has_value) {
      if (!parse(argv[++i], o.robot_type) || o.robot_type < 0 || o.robot_type > 4) return usage();
    } else if (a == "--timeout" && has_value) {
      if (!parse(argv[++i], o.timeout_s) || !(o.timeout_s > 0.0)) return usage();
    } else {
      return usage();
    }
  }
  bool found = false;
  for (const auto& s : t::dribble_spots())
    if (s.name == spot) {
      o.spot = s;
      found = true;
    }
  if (!found) {
    std::cerr << "rc3d-dribble: unknown spot '" << spot << "' (--list-spots)\n";
    return 2;
  }
  std::cout << t::to_json(o, t::run_dribble_episode(o)) << std::endl;
  return 0;
}
