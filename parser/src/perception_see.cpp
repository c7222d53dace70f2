// See in a percept: landmarks, players' body parts, field lines and the optional
// ground truth (protocol.md §5.8).

#include "perception_reader.hpp"

namespace rc3d::parser::detail {
namespace {

/// Reads a whole `(pol d theta phi)` list (degrees on the wire).
bool read_polar(Reader& r, Polar& polar, bool* nonfinite = nullptr) {
  if (!r.literal(" (pol ")) {  // the server's layout in one step, else token by token
    std::string_view head;
    std::size_t offset = 0;
    if (!r.open("expected '(pol'") || !r.atom(head, offset, "expected 'pol'")) return false;
    if (!is(head, "pol")) return r.fail(offset, "expected 'pol'");
  }
  double theta_deg = 0.0;
  double phi_deg = 0.0;
  if (!r.number(polar.distance_m, nonfinite) || !r.number(theta_deg, nonfinite) ||
      !r.number(phi_deg, nonfinite) || !r.close())
    return false;
  polar.theta_rad = theta_deg * kDegToRad;
  polar.phi_rad = phi_deg * kDegToRad;
  return true;
}

/// `(P (team T) (id N) (<part> (pol ...))+)`
bool read_player(Reader& r, std::size_t start, Perception& out) {
  SeenPlayer& player = out.vision.players.emplace_back();
  bool have_id = false;
  bool have_team = false;
  const bool ok = r.fields([&](std::string_view field, std::size_t) {
    if (is(field, "team")) {
      // `(team )` is what the server writes for the empty name an init
      // without teamname registers (protocol.md §6.4).
      have_team = true;
      const Token t = r.next();
      if (t.kind == TokenKind::kAtom) {
        player.team.assign(t.text);
        return r.close();
      }
      return t.kind == TokenKind::kClose || r.fail_token(t, "expected a team name");
    }
    if (is(field, "id")) {
      have_id = true;
      return r.integer(player.id) && r.close();
    }
    if (const auto part = body_part_from_string(field)) {
      Polar polar;
      if (!read_polar(r, polar) || !r.close()) return false;
      player.parts[static_cast<std::size_t>(*part)] = polar;
      return true;
    }
    return r.skip_rest();
  });
  if (!ok) return false;
  if (!have_team) return r.fail(start, "player without 'team'");
  return have_id || r.fail(start, "player without 'id'");
}

/// `(L (pol ...) (pol ...) [(n name)])`; a line with nan/inf is dropped and counted.
bool read_line(Reader& r, std::size_t start, Perception& out) {
  SeenLine line;
  bool nonfinite = false;
  int polars = 0;
  for (;;) {
    std::string_view head;
    std::size_t offset = 0;
    const std::size_t before = r.position();
    if (r.literal(" (pol ")) {  // the server's layout
      head = "pol";
      offset = before + 2;
    } else {
      const Token t = r.next();
      if (t.kind == TokenKind::kClose) break;
      if (t.kind != TokenKind::kOpen) return r.fail_token(t, "expected '(' or ')'");
      if (!r.atom(head, offset)) return false;
    }
    if (is(head, "pol")) {
      if (polars == 2) return r.fail(offset, "line with more than two end points");
      Polar& polar = polars == 0 ? line.begin : line.end;
      double theta_deg = 0.0;
      double phi_deg = 0.0;
      if (!r.number(polar.distance_m, &nonfinite) || !r.number(theta_deg, &nonfinite) ||
          !r.number(phi_deg, &nonfinite) || !r.close())
        return false;
      polar.theta_rad = theta_deg * kDegToRad;
      polar.phi_rad = phi_deg * kDegToRad;
      ++polars;
    } else if (!r.skip_rest()) {  // e.g. the SPL fork's (n name)
      return false;
    }
  }
  if (polars != 2) return r.fail(start, "line needs two end points");
  if (nonfinite) {
    ++out.vision.dropped_lines;
  } else {
    out.vision.lines.push_back(line);
  }
  return true;
}

}  // namespace

/// `(See <object>* <player>* [(mypos ..)] [(myorien ..)] [(ballpos ..)] <line>*)`, the items
/// in any order
bool read_see(Reader& r, Perception& out) {
  out.has_vision = true;
  Vision& vision = out.vision;
  bool landmark_seen = false;
  return r.fields([&](std::string_view field, std::size_t start) {
    if (is(field, "L")) return read_line(r, start, out);
    if (is(field, "P")) return read_player(r, start, out);
    if (const auto landmark = landmark_from_string(field)) {
      if (!landmark_seen) {
        vision.players_before_landmarks = vision.players.size();
        landmark_seen = true;
      }
      Polar polar;
      if (!read_polar(r, polar) || !r.close()) return false;
      vision.landmarks[static_cast<std::size_t>(*landmark)] = polar;
      return true;
    }
    if (is(field, "mypos")) {
      Vec3 p;
      if (!r.vec3(p) || !r.close()) return false;
      vision.my_pos_m = p;
      return true;
    }
    if (is(field, "myorien")) {
      double a = 0.0;
      if (!r.number(a) || !r.close()) return false;
      vision.my_orien_rad = a * kDegToRad;
      return true;
    }
    if (is(field, "ballpos")) {
      Vec3 p;
      if (!r.vec3(p) || !r.close()) return false;
      vision.ball_pos_m = p;
      return true;
    }
    ++out.unknown_perceptors;
    return r.skip_rest();
  });
}

}  // namespace rc3d::parser::detail
