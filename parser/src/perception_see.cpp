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
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        if (!have_team) return r.fail(start, "player without 'team'");
        return have_id || r.fail(start, "player without 'id'");
      case Reader::Item::kList:
        if (is(field, "team")) {
          // `(team )` is what the server writes for the empty name an init
          // without teamname registers (protocol.md §6.4).
          const Token t = r.next();
          if (t.kind == TokenKind::kAtom) {
            player.team.assign(t.text);
            if (!r.close()) return false;
          } else if (t.kind != TokenKind::kClose) {
            return r.fail_token(t, "expected a team name");
          }
          have_team = true;
        } else if (is(field, "id")) {
          if (!r.integer(player.id) || !r.close()) return false;
          have_id = true;
        } else if (const auto part = body_part_from_string(field)) {
          Polar polar;
          if (!read_polar(r, polar) || !r.close()) return false;
          player.parts[static_cast<std::size_t>(*part)] = polar;
        } else if (!r.skip_rest()) {
          return false;
        }
    }
  }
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
  std::string_view field;
  std::size_t offset = 0;
  for (;;) {
    switch (r.item(field, offset)) {
      case Reader::Item::kError:
        return false;
      case Reader::Item::kEnd:
        return true;
      case Reader::Item::kList: {
        const std::size_t start = offset;
        if (is(field, "L")) {
          if (!read_line(r, start, out)) return false;
        } else if (is(field, "P")) {
          if (!read_player(r, start, out)) return false;
        } else if (const auto landmark = landmark_from_string(field)) {
          if (!landmark_seen) {
            vision.players_before_landmarks = vision.players.size();
            landmark_seen = true;
          }
          Polar polar;
          if (!read_polar(r, polar) || !r.close()) return false;
          vision.landmarks[static_cast<std::size_t>(*landmark)] = polar;
        } else if (is(field, "mypos")) {
          Vec3 p;
          if (!r.vec3(p) || !r.close()) return false;
          vision.my_pos_m = p;
        } else if (is(field, "myorien")) {
          double a = 0.0;
          if (!r.number(a) || !r.close()) return false;
          vision.my_orien_rad = a * kDegToRad;
        } else if (is(field, "ballpos")) {
          Vec3 p;
          if (!r.vec3(p) || !r.close()) return false;
          vision.ball_pos_m = p;
        } else {
          ++out.unknown_perceptors;
          if (!r.skip_rest()) return false;
        }
      }
    }
  }
}

}  // namespace rc3d::parser::detail
