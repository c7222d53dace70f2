// S-expression tokenizer and flat tree.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {
namespace {

std::string kinds(std::string_view input) {
  Tokenizer t(input);
  std::string out;
  for (;;) {
    const Token tok = t.next();
    switch (tok.kind) {
      case TokenKind::kOpen:
        out += '(';
        break;
      case TokenKind::kClose:
        out += ')';
        break;
      case TokenKind::kAtom:
        out += 'a';
        break;
      case TokenKind::kEnd:
        return out;
      case TokenKind::kError:
        return out + '!';
    }
  }
}

TEST(Tokenizer, TokensAndOffsets) {
  Tokenizer t("(HJ (n hj1) (ax -0.000))");
  const std::vector<std::pair<TokenKind, std::string_view>> expected{
      {TokenKind::kOpen, "("},  {TokenKind::kAtom, "HJ"},  {TokenKind::kOpen, "("},
      {TokenKind::kAtom, "n"},  {TokenKind::kAtom, "hj1"}, {TokenKind::kClose, ")"},
      {TokenKind::kOpen, "("},  {TokenKind::kAtom, "ax"},  {TokenKind::kAtom, "-0.000"},
      {TokenKind::kClose, ")"}, {TokenKind::kClose, ")"},  {TokenKind::kEnd, ""}};
  std::size_t offsets[] = {0, 1, 4, 5, 7, 10, 12, 13, 16, 22, 23, 24};
  for (std::size_t i = 0; i < expected.size(); ++i) {
    const Token tok = t.next();
    EXPECT_EQ(tok.kind, expected[i].first) << i;
    EXPECT_EQ(tok.text, expected[i].second) << i;
    EXPECT_EQ(tok.offset, offsets[i]) << i;
  }
  EXPECT_EQ(t.next().kind, TokenKind::kEnd);  // stays at the end
}

TEST(Tokenizer, WhitespaceIsOptionalAndAnyKind) {
  EXPECT_EQ(kinds("(a)(b c)"), "(a)(aa)");
  EXPECT_EQ(kinds(" \t\r\n( a\tb )\n"), "(aa)");
  EXPECT_EQ(kinds(""), "");
  EXPECT_EQ(kinds("atom"), "a");
}

TEST(Tokenizer, PeekDoesNotConsume) {
  Tokenizer t("(x)");
  EXPECT_EQ(t.peek().kind, TokenKind::kOpen);
  EXPECT_EQ(t.next().kind, TokenKind::kOpen);
  EXPECT_EQ(t.peek().text, "x");
  EXPECT_EQ(t.depth(), 1u);
}

TEST(Tokenizer, Errors) {
  EXPECT_EQ(kinds("(a"), "(a!");
  EXPECT_EQ(kinds("a)"), "a!");
  EXPECT_EQ(kinds("(a))"), "(a)!");
  EXPECT_EQ(kinds(std::string("(a\0b)", 5)), "(a!");
  EXPECT_EQ(kinds("(a\x01)"), "(a!");
  EXPECT_EQ(kinds("(a\x7F)"), "(a!");
  Tokenizer t("(x))");
  while (t.next().kind != TokenKind::kError) {
  }
  EXPECT_TRUE(t.failed());
  EXPECT_EQ(t.error_offset(), 3u);
  EXPECT_EQ(t.error().offset, 3u);
  EXPECT_FALSE(t.error().reason.empty());
  EXPECT_EQ(t.next().kind, TokenKind::kError);  // sticky
}

TEST(Tokenizer, HighBytesAreAtomBytes) {
  // The wire is 8-bit; the say validation, not the tokenizer, rejects them.
  EXPECT_EQ(kinds("(say h\xC3\xA9llo)"), "(aa)");
}

TEST(Tokenizer, HundredThousandOpenParenthesesIsACleanError) {
  const std::string deep(100000, '(');
  Tokenizer t(deep);
  std::size_t opens = 0;
  Token tok;
  while ((tok = t.next()).kind == TokenKind::kOpen) ++opens;
  EXPECT_EQ(tok.kind, TokenKind::kError);
  EXPECT_EQ(opens, kDefaultMaxDepth);
  EXPECT_EQ(t.error_offset(), kDefaultMaxDepth);
  const Status s = check_sexp(deep);
  ASSERT_FALSE(s);
  EXPECT_EQ(s.error().offset, kDefaultMaxDepth);
  // Balanced but too deep is also an error; within the bound it is fine.
  EXPECT_FALSE(check_sexp(std::string(300, '(') + std::string(300, ')')));
  EXPECT_TRUE(check_sexp(std::string(256, '(') + std::string(256, ')')));
  EXPECT_TRUE(check_sexp(std::string(5, '(') + std::string(5, ')'), 5));
  EXPECT_FALSE(check_sexp(std::string(6, '(') + std::string(6, ')'), 5));
}

TEST(Tokenizer, SkipToDepth) {
  Tokenizer t("(a (b (c d) e) f) (g)");
  t.next();  // (
  t.next();  // a
  t.next();  // (
  ASSERT_TRUE(t.skip_to_depth(1));
  EXPECT_EQ(t.next().text, "f");
  ASSERT_TRUE(t.skip_to_depth(0));
  EXPECT_EQ(t.next().kind, TokenKind::kOpen);
  EXPECT_EQ(t.next().text, "g");

  Tokenizer bad("(a (b");
  bad.next();
  EXPECT_FALSE(bad.skip_to_depth(0));
  EXPECT_TRUE(bad.failed());
  EXPECT_EQ(bad.error_offset(), 5u);
}

TEST(Tokenizer, ConsumeLiteral) {
  Tokenizer t("(ax 1.5) (axe 2)");
  EXPECT_FALSE(t.consume_literal("(ay"));
  EXPECT_TRUE(t.consume_literal("(ax "));
  EXPECT_EQ(t.depth(), 1u);
  EXPECT_EQ(t.next().text, "1.5");
  EXPECT_TRUE(t.consume_literal(") "));
  EXPECT_EQ(t.depth(), 0u);
  EXPECT_FALSE(t.consume_literal("(ax"));  // would split the atom "axe"
  EXPECT_EQ(t.offset(), 9u);               // nothing consumed
  EXPECT_TRUE(t.consume_literal("(axe"));
  EXPECT_FALSE(t.consume_literal(" 2))"));    // one ')' too many for the depth
  EXPECT_FALSE(t.consume_literal(" 2)xyz"));  // longer than the input
  EXPECT_TRUE(t.consume_literal(" 2)"));
  EXPECT_EQ(t.next().kind, TokenKind::kEnd);
  Tokenizer shallow("((", 1);
  EXPECT_FALSE(shallow.consume_literal("(("));  // deeper than max_depth
}

TEST(SexpTree, FlatTreeOfAMonitorCommand) {
  SexpTree tree;
  const std::string input = "(ball (pos 1 2 0.042) (vel 0 0 0)) (dropBall)";
  ASSERT_TRUE(tree.parse(input));
  EXPECT_EQ(tree.child_count(0), 2u);
  const std::uint32_t ball = tree.root().first_child;
  EXPECT_EQ(tree.head(ball), "ball");
  EXPECT_EQ(tree.node(ball).text, "(ball (pos 1 2 0.042) (vel 0 0 0))");
  EXPECT_EQ(tree.child_count(ball), 3u);
  const std::uint32_t pos = tree.node(tree.node(ball).first_child).next_sibling;
  EXPECT_EQ(tree.head(pos), "pos");
  EXPECT_EQ(tree.node(pos).offset, 6u);
  std::vector<std::string_view> values;
  for (auto c = tree.node(tree.node(pos).first_child).next_sibling; c != SexpNode::kNoNode;
       c = tree.node(c).next_sibling)
    values.push_back(tree.node(c).text);
  EXPECT_EQ(values, (std::vector<std::string_view>{"1", "2", "0.042"}));
  const std::uint32_t drop = tree.node(ball).next_sibling;
  EXPECT_EQ(tree.head(drop), "dropBall");
  EXPECT_EQ(tree.node(drop).next_sibling, SexpNode::kNoNode);

  EXPECT_FALSE(tree.parse("(a (b)"));
  EXPECT_TRUE(tree.parse("()"));
  EXPECT_EQ(tree.head(tree.root().first_child), "");
}

}  // namespace
}  // namespace rc3d::parser
