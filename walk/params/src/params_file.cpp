#include "rc3d/walk/params_file.hpp"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <type_traits>

namespace rc3d::walk {
namespace {

std::string shortest(double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

int line_of(const YAML::Node& n) {
  return n.Mark().line >= 0 ? n.Mark().line + 1 : 0;
}

/// Sets one field from a scalar node; returns an error message or "".
template <class T>
std::string assign(T& field, const YAML::Node& node) {
  if (!node.IsScalar()) return "expected a single value";
  if constexpr (std::is_same_v<T, bool>) {
    bool b = false;
    if (!YAML::convert<bool>::decode(node, b))
      return "expected true or false, got '" + node.Scalar() + "'";
    field = b;
  } else {
    double v = 0.0;
    if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v))
      return "expected a number, got '" + node.Scalar() + "'";
    if constexpr (std::is_integral_v<T>) {
      if (v != std::floor(v)) return "expected an integer, got '" + node.Scalar() + "'";
      field = static_cast<T>(v);
    } else {
      field = v;
    }
  }
  return {};
}

template <class Section>
void read_section(Section& section, std::string_view name, const YAML::Node& node,
                  const std::string& file, ParamErrors& errors, std::map<std::string, int>& lines) {
  if (!node.IsMap()) {
    errors.push_back(
        {std::string(name), "expected a mapping of keys to values", file, line_of(node)});
    return;
  }
  for (const auto& kv : node) {
    const std::string key = kv.first.as<std::string>();
    const std::string full = std::string(name) + "." + key;
    lines[full] = line_of(kv.first);
    bool found = false;
    std::string known;
    Section::fields(section, [&](auto& field, const ParamSpec& spec) {
      known += (known.empty() ? "" : ", ") + std::string(spec.key);
      if (found || spec.key != key) return;
      found = true;
      const std::string problem = assign(field, kv.second);
      if (!problem.empty()) {
        std::ostringstream m;
        m << problem << " (" << spec.doc;
        if (!spec.unit.empty())
          m << ", allowed [" << spec.min << ", " << spec.max << "] " << spec.unit;
        m << ")";
        errors.push_back({full, m.str(), file, line_of(kv.second)});
      }
    });
    if (!found)
      errors.push_back({full, "unknown key (known: " + known + ")", file, line_of(kv.first)});
  }
}

}  // namespace

LoadedParams parse_walk_params(std::string_view yaml, std::string_view file_name,
                               const WalkParams& base) {
  LoadedParams out{base, {}};
  const std::string file(file_name);
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    out.errors.push_back({"(file)", "not valid YAML: " + e.msg, file, e.mark.line + 1});
    return out;
  }
  if (root.IsNull()) {  // an empty file: the base values
    out.errors = validate(out.params);
    for (ParamError& e : out.errors) e.file = file;
    return out;
  }
  if (!root.IsMap()) {
    out.errors.push_back({"(file)", "expected a mapping of sections", file, line_of(root)});
    return out;
  }
  std::map<std::string, int> lines;
  try {
    for (const auto& kv : root) {
      const std::string name = kv.first.as<std::string>();
      bool found = false;
      std::string known;
      WalkParams::sections(out.params, [&](std::string_view section_name, auto& section) {
        known += (known.empty() ? "" : ", ") + std::string(section_name);
        if (found || section_name != name) return;
        found = true;
        lines[name] = line_of(kv.first);
        read_section(section, section_name, kv.second, file, out.errors, lines);
      });
      if (!found)
        out.errors.push_back(
            {name, "unknown section (known: " + known + ")", file, line_of(kv.first)});
    }
  } catch (const YAML::Exception& e) {
    out.errors.push_back({"(file)", e.msg, file, e.mark.line + 1});
  }
  if (!out.errors.empty()) return out;
  out.errors = validate(out.params);
  for (ParamError& e : out.errors) {
    e.file = file;
    const auto it = lines.find(e.key);
    if (it != lines.end()) e.line = it->second;
  }
  return out;
}

LoadedParams load_walk_params(const std::string& path, const WalkParams& base) {
  std::ifstream in(path);
  if (!in) {
    LoadedParams out{base, {}};
    out.errors.push_back({"(file)", "cannot open the parameter file", path, 0});
    return out;
  }
  std::stringstream text;
  text << in.rdbuf();
  return parse_walk_params(text.str(), path, base);
}

std::string to_yaml(const WalkParams& params) {
  std::ostringstream out;
  out << "# rc3d walk engine parameters (rc3d/walk/walk_params.hpp). Every key is optional;\n"
         "# comments give unit, allowed range and meaning.\n";
  WalkParams::sections(params, [&](std::string_view name, const auto& section) {
    out << name << ":\n";
    std::remove_cvref_t<decltype(section)>::fields(
        section, [&](const auto& v, const ParamSpec& spec) {
          using T = std::decay_t<decltype(v)>;
          std::string value;
          if constexpr (std::is_same_v<T, bool>) {
            value = v ? "true" : "false";
          } else if constexpr (std::is_integral_v<T>) {
            value = std::to_string(v);
          } else {
            value = shortest(v);
          }
          out << "  " << spec.key << ": " << value << "  # ";
          if (!spec.unit.empty())
            out << spec.unit << ", [" << spec.min << ", " << spec.max << "]: ";
          out << spec.doc << "\n";
        });
  });
  return out.str();
}

}  // namespace rc3d::walk
