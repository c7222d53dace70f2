// The table of bad inputs: each gives an error, none crashes. Run under
// ASan/UBSan (build/parser-asan) this also proves no out-of-bounds access.

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "captures.hpp"
#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

constexpr std::string_view kGood =
    "(time (now 47.82))(GS (sl 0) (sr 0) (t 0.00) (pm BeforeKickOff))"
    "(GYR (n torso) (rt 0.00 -0.01 0.00))(HJ (n hj1) (ax 0.00))";

struct BadCase {
  const char* what;
  std::string input;
  std::size_t offset;  ///< expected error offset
};

std::vector<BadCase> bad_percepts() {
  return {
      {"empty", "", 0},
      {"whitespace only", "  \n", 3},
      {"top-level atom", "time", 0},
      {"unbalanced: missing ')'", "(time (now 1.00)", 16},
      {"unbalanced: extra ')'", "(time (now 1.00)))", 17},
      {"unbalanced: starts with ')'", ")(time (now 1.00))", 0},
      {"unbalanced in unknown predicate", "(XYZ (a (b)", 11},
      {"nan in GYR", "(GYR (n torso) (rt nan 0.00 0.00))", 19},
      {"-nan in HJ", "(HJ (n hj1) (ax -nan))", 16},
      {"inf in ACC", "(ACC (n torso) (a 0.00 inf 9.81))", 23},
      {"nan in a landmark", "(See (B (pol nan 1.00 2.00)))", 13},
      {"nan in time", "(time (now nan))", 11},
      {"huge number 1e400", "(time (now 1e400))", 11},
      {"huge number in FRP", "(FRP (n lf) (c 0 0 0) (f 0 0 -1e400))", 29},
      {"malformed number", "(HJ (n hj1) (ax 1.2.3))", 16},
      {"number missing", "(HJ (n hj1) (ax))", 15},
      {"HJ without ax", "(HJ (n hj1))", 0},
      {"HJ without n", "(HJ (ax 1.00))", 0},
      {"FRP without f", "(FRP (n lf) (c 0.00 0.00 0.00))", 0},
      {"pol with two numbers", "(See (F1L (pol 1.00 2.00)))", 24},
      {"pol with four numbers", "(See (F1L (pol 1.00 2.00 3.00 4.00)))", 30},
      {"line with one end point", "(See (L (pol 1.00 2.00 3.00)))", 5},
      {"line with three end points",
       "(See (L (pol 1.00 2.00 3.00) (pol 1.00 2.00 3.00) (pol 1.00 2.00 3.00)))", 51},
      {"line with three end points, other spacing",
       "(See (L(pol 1.00 2.00 3.00)(pol 1.00 2.00 3.00)(pol 1.00 2.00 3.00)))", 48},
      {"polar without pol", "(See (B (pos 1.00 2.00 3.00)))", 9},
      {"GS team none", "(GS (team none) (t 0.00) (pm PlayOn))", 10},
      {"GS unum not an integer", "(GS (unum 1.5) (t 0.00) (pm PlayOn))", 10},
      {"GS without pm", "(GS (sl 0) (sr 0) (t 0.00))", 0},
      {"hear with two fields", "(hear 1.00 self)", 0},
      {"hear direction not a number", "(hear T 1.00 left hi)", 13},
      {"control byte", std::string("(time (now\x01 1.00))"), 10},
      {"NUL byte", std::string("(time (now 1.00))\0", 18), 17},
      {"predicate name missing", "((time))", 1},
      {"player id not an integer", "(See (P (team T) (id x)))", 21},
      {"player without team", "(See (P (id 1) (head (pol 1.00 2.00 3.00))))", 5},
      {"player team is a list", "(See (P (team (x)) (id 1)))", 14},
      {"100 000 nested parentheses", std::string(100000, '('), 1},  // no name after '('
      {"100 000 nested after a name", "(XYZ" + std::string(100000, '('), 4 + kDefaultMaxDepth - 1},
      {"100 000 nested in an unknown predicate",
       "(XYZ " + std::string(100000, '(') + std::string(100000, ')') + ")",
       5 + kDefaultMaxDepth - 1},
  };
}

TEST(BadInput, PerceptTable) {
  Perception p;
  for (const auto& c : bad_percepts()) {
    const Status s = parse_perception(c.input, p);
    ASSERT_FALSE(s) << c.what;
    EXPECT_EQ(s.error().offset, c.offset) << c.what << ": " << s.error().reason;
    EXPECT_FALSE(s.error().reason.empty()) << c.what;
  }
  // The reader recovers: the same object parses a good message afterwards.
  ASSERT_TRUE(parse_perception(kGood, p));
  EXPECT_EQ(*p.time_s, 47.82);
}

TEST(BadInput, NanInALineDropsThatLineOnly) {
  Perception p;
  ASSERT_TRUE(parse_perception(
      "(time (now 1.00))(See (B (pol 1.00 2.00 3.00)) (L (pol nan 1.00 2.00) (pol 1.00 2.00 3.00)) "
      "(L (pol 1.00 -nan 2.00) (pol 1.00 2.00 3.00)) (L (pol 4.00 5.00 6.00) (pol 7.00 8.00 "
      "9.00)))",
      p));
  EXPECT_TRUE(p.has_vision);
  EXPECT_EQ(p.vision.dropped_lines, 2);
  ASSERT_EQ(p.vision.lines.size(), 1u);
  EXPECT_EQ(p.vision.lines[0].begin.distance_m, 4.0);
  EXPECT_TRUE(p.vision.landmarks[static_cast<std::size_t>(Landmark::kBall)].has_value());
  // A malformed (not nan) number in a line is still an error.
  EXPECT_FALSE(parse_perception("(See (L (pol 1.0x 1.00 2.00) (pol 1.00 2.00 3.00)))", p));
}

TEST(BadInput, TruncatedAtEveryByteOfARealMessage) {
  // A cut inside a predicate is an error; a cut exactly after a top-level ')' is
  // a shorter valid message (only the framing layer can tell it was cut).
  for (const auto& name : {"standing.txt", "type4.txt"}) {
    const auto lines = test::read_capture(name);
    ASSERT_GE(lines.size(), 4u);
    const std::string& full = lines[3];  // a vision message with a player
    ASSERT_NE(full.find("(See"), std::string::npos);
    Perception p;
    std::size_t depth = 0;
    int errors = 0;
    int boundaries = 0;
    for (std::size_t cut = 0; cut < full.size(); ++cut) {
      const std::string prefix = full.substr(0, cut);
      const bool at_boundary = cut > 0 && depth == 0;
      const Status s = parse_perception(prefix, p);
      if (at_boundary) {
        EXPECT_TRUE(s) << name << " cut at " << cut << ": " << s.error().reason;
        ++boundaries;
      } else {
        ASSERT_FALSE(s) << name << " cut at " << cut;
        EXPECT_LE(s.error().offset, cut);
        ++errors;
      }
      if (full[cut] == '(') ++depth;
      if (full[cut] == ')') --depth;
    }
    ASSERT_TRUE(parse_perception(full, p));
    EXPECT_GT(errors, 1500);
    int frp = 0;
    for (const auto& f : p.foot_pressure) frp += f ? 1 : 0;
    // time GS GYR ACC, the HJs, See and the FRPs: a boundary after each but the last.
    EXPECT_EQ(boundaries, 4 + p.joint_count() + 1 + frp - 1);
  }
}

TEST(BadInput, RandomBinaryIsRejectedEverywhere) {
  std::mt19937_64 rng(20240611);
  Perception p;
  EffectorMessage m;
  SexpTree tree;
  int perception_errors = 0;
  for (int round = 0; round < 3000; ++round) {
    std::string bytes(std::uniform_int_distribution<std::size_t>(1, 600)(rng), '\0');
    for (char& b : bytes) b = static_cast<char>(rng() & 0xFF);
    if (!parse_perception(bytes, p)) ++perception_errors;
    parse_effector_message(bytes, m);
    EXPECT_FALSE(m.errors.empty()) << "round " << round;
    (void)tree.parse(bytes);
    FrameDecoder decoder;
    decoder.feed(bytes);
    while (decoder.next()) {
    }
  }
  EXPECT_EQ(perception_errors, 3000);
}

TEST(BadInput, MutatedRealMessagesNeverCrash) {
  // Byte flips, deletions and duplications of a real message: the parser either
  // accepts it or reports an offset inside the input.
  const auto lines = test::read_capture("type4.txt");
  ASSERT_GE(lines.size(), 4u);
  std::mt19937 rng(99);
  const std::string alphabet = "()  -.0123456789eanifHJLP";
  Perception p;
  for (int round = 0; round < 5000; ++round) {
    std::string msg = lines[static_cast<std::size_t>(round) % 4];
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !msg.empty(); ++e) {
      const std::size_t at = rng() % msg.size();
      switch (rng() % 3) {
        case 0:
          msg[at] = alphabet[rng() % alphabet.size()];
          break;
        case 1:
          msg.erase(at, 1 + rng() % 8);
          break;
        default:
          msg.insert(at, msg.substr(at, 1 + rng() % 16));
          break;
      }
    }
    const Status s = parse_perception(msg, p);
    if (!s) {
      EXPECT_LE(s.error().offset, msg.size());
    }
  }
}

TEST(BadInput, FrameLengthFFFFFFFF) {
  FrameDecoder decoder;
  decoder.feed(std::string("\xFF\xFF\xFF\xFF", 4));
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error()->offset, 0u);
  EXPECT_FALSE(decoder.next());
}

struct BadCommand {
  const char* what;
  std::string input;
  std::size_t commands;  ///< valid commands that remain
  std::size_t offset;    ///< offset of the (first) error
};

TEST(BadInput, EffectorTable) {
  const std::vector<BadCommand> table{
      {"hinge without value", "(he1)(syn)", 1, 0},
      {"hinge with two values", "(he1 1 2)(syn)", 1, 0},
      {"hinge with nan", "(he2 nan)(syn)", 1, 5},
      {"hinge with 1e400", "(lle1 1e400)(syn)", 1, 6},
      {"beam with two values", "(beam 1 2)(syn)", 1, 0},
      {"beam with inf", "(syn)(beam 1 inf 0)", 1, 13},
      {"say too long", "(say abcdefghijklmnopqrstu)(syn)", 1, 25},
      {"say with a list", "(say (x))(syn)", 1, 0},
      {"say with a non-ASCII byte", "(say h\xC3\xA9)(syn)", 1, 6},
      {"say without message", "(say)(syn)", 1, 0},
      {"scene without file", "(scene)(syn)", 1, 0},
      {"unbalanced: missing ')'", "(syn)(he1 1", 1, 11},
      {"unbalanced: extra ')'", "(syn))(he1 1)", 1, 5},
      {"top-level atom", "(syn) he1 1", 1, 6},
      {"100 000 nested", "(syn)" + std::string(100000, '('), 1, 5 + kDefaultMaxDepth},
      {"control byte", std::string("(syn)(he1 \x02)"), 1, 10},
      {"empty", "", 0, 0},
  };
  EffectorMessage m;
  for (const auto& c : table) {
    parse_effector_message(c.input, m);
    if (c.input.empty()) {
      EXPECT_TRUE(m.errors.empty());  // nothing to do, nothing wrong
      EXPECT_TRUE(m.commands.empty());
      continue;
    }
    ASSERT_EQ(m.errors.size(), 1u) << c.what;
    EXPECT_EQ(m.errors[0].offset, c.offset) << c.what << ": " << m.errors[0].reason;
    EXPECT_EQ(m.commands.size(), c.commands) << c.what;
  }
}

}  // namespace
}  // namespace rc3d::parser
