// rc3d-scenario: validate scenario files, or print one as JSON for the runner.
#include <iostream>
#include <string>
#include <variant>

#include "rc3d/scenario/scenario.hpp"

namespace {
void usage(std::ostream& os) {
  os << "usage: rc3d-scenario check NAME|FILE...   validate; prints file:line: reason per error\n"
        "       rc3d-scenario json NAME|FILE        print the validated scenario as JSON (SI)\n"
        "       rc3d-scenario dir                   print the bundled scenario folder\n";
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    usage(std::cerr);
    return 2;
  }
  const std::string cmd = argv[1];
  if (cmd == "--help" || cmd == "-h") {
    usage(std::cout);
    return 0;
  }
  if (cmd == "dir") {
    std::cout << rc3d::scenario::bundled_scenario_dir() << "\n";
    return 0;
  }
  if ((cmd != "check" && cmd != "json") || argc < 3 || (cmd == "json" && argc != 3)) {
    usage(std::cerr);
    return 2;
  }
  int errors = 0;
  for (int i = 2; i < argc; ++i) {
    const auto result = rc3d::scenario::load_scenario(argv[i]);
    if (const auto* err = std::get_if<rc3d::scenario::ScenarioError>(&result)) {
      std::cerr << err->message() << "\n";
      ++errors;
      continue;
    }
    const auto& s = std::get<rc3d::scenario::Scenario>(result);
    if (cmd == "json") {
      std::cout << rc3d::scenario::to_json(s) << "\n";
    } else {
      std::cout << s.source_path << ": ok (" << s.name << ", " << s.timeline.size() << " entries, "
                << s.duration_s << " s)\n";
    }
  }
  return errors == 0 ? 0 : 1;
}
