// The run summary as JSON (run_summary.hpp).
#include "rc3d/agent/run_summary.hpp"

#include <iomanip>
#include <sstream>

namespace rc3d::agent {

std::string to_json(const RunSummary& s, const Options& o) {
  std::ostringstream os;
  os << std::setprecision(6);
  const auto str = [&](const std::string& v) {
    os << '"';
    for (const char c : v) {
      if (c == '"' || c == '\\') os << '\\';
      if (static_cast<unsigned char>(c) >= 0x20) os << c;
    }
    os << '"';
  };
  os << "{\"exit_code\": " << s.exit_code << ", \"error\": ";
  str(s.error);
  os << ", \"completed\": " << (s.completed ? "true" : "false") << ", \"scenario\": ";
  str(o.scenario);
  os << ", \"robot_type\": " << s.robot_type << ", \"sync\": " << (o.sync ? "true" : "false")
     << ", \"motion\": ";
  str(s.motion);
  os << ", \"cycles\": " << s.cycles << ", \"malformed_messages\": " << s.malformed_messages
     << ", \"falls\": " << s.falls << ", \"scenario_time_s\": " << s.scenario_time_s
     << ", \"final_roll_rad\": " << s.final_roll_rad
     << ", \"final_pitch_rad\": " << s.final_pitch_rad
     << ", \"think_time_ms\": {\"cycles\": " << s.think.cycles << ", \"p50\": " << s.think.p50_ms
     << ", \"p99\": " << s.think.p99_ms << ", \"max\": " << s.think.max_ms
     << ", \"mean\": " << s.think.mean_ms << "}}";
  return os.str();
}

}  // namespace rc3d::agent
