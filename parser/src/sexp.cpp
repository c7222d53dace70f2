#include "rc3d/parser/sexp.hpp"

namespace rc3d::parser {

using detail::char_class;
using detail::CharClass;

Token Tokenizer::fail(std::size_t offset, const char* reason) noexcept {
  if (error_reason_ == nullptr) {
    error_reason_ = reason;
    error_offset_ = offset;
  }
  return Token{TokenKind::kError, {}, error_offset_};
}

bool Tokenizer::skip_to_depth(std::size_t depth) noexcept {
  if (error_reason_ != nullptr) return false;
  const char* data = input_.data();
  const std::size_t size = input_.size();
  while (depth_ > depth) {
    if (pos_ == size) {
      fail(pos_, "unexpected end of input inside a list");
      return false;
    }
    switch (char_class(data[pos_])) {
      case CharClass::kOpen:
        if (depth_ >= max_depth_) {
          fail(pos_, "lists nested too deeply");
          return false;
        }
        ++depth_;
        break;
      case CharClass::kClose:
        --depth_;
        break;
      case CharClass::kInvalid:
        fail(pos_, "invalid byte (control character)");
        return false;
      case CharClass::kAtom:
      case CharClass::kSpace:
        break;
    }
    ++pos_;
  }
  return true;
}

Status check_sexp(std::string_view input, std::size_t max_depth) {
  Tokenizer tokenizer(input, max_depth);
  for (;;) {
    const Token token = tokenizer.next();
    if (token.kind == TokenKind::kEnd) return {};
    if (token.kind == TokenKind::kError) return tokenizer.error();
  }
}

Status SexpTree::parse(std::string_view input, std::size_t max_depth) {
  nodes_.clear();
  open_.clear();
  last_child_.clear();
  nodes_.push_back(SexpNode{SexpNode::Kind::kList, input, 0});
  open_.push_back(0);
  last_child_.push_back(SexpNode::kNoNode);
  Tokenizer tokenizer(input, max_depth);
  auto attach = [this](std::uint32_t index) {
    const std::uint32_t parent = open_.back();
    if (last_child_.back() == SexpNode::kNoNode) {
      nodes_[parent].first_child = index;
    } else {
      nodes_[last_child_.back()].next_sibling = index;
    }
    last_child_.back() = index;
  };
  for (;;) {
    const Token token = tokenizer.next();
    switch (token.kind) {
      case TokenKind::kEnd:
        return {};
      case TokenKind::kError:
        return tokenizer.error();
      case TokenKind::kAtom: {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(SexpNode{SexpNode::Kind::kAtom, token.text, token.offset});
        attach(index);
        break;
      }
      case TokenKind::kOpen: {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.push_back(SexpNode{SexpNode::Kind::kList, {}, token.offset});
        attach(index);
        open_.push_back(index);
        last_child_.push_back(SexpNode::kNoNode);
        break;
      }
      case TokenKind::kClose: {
        SexpNode& list = nodes_[open_.back()];
        list.text = input.substr(list.offset, token.offset + 1 - list.offset);
        open_.pop_back();
        last_child_.pop_back();
        break;
      }
    }
  }
}

std::string_view SexpTree::head(std::uint32_t list) const {
  const SexpNode& node = nodes_[list];
  if (node.kind != SexpNode::Kind::kList || node.first_child == SexpNode::kNoNode) return {};
  const SexpNode& first = nodes_[node.first_child];
  return first.kind == SexpNode::Kind::kAtom ? first.text : std::string_view{};
}

std::size_t SexpTree::child_count(std::uint32_t index) const {
  std::size_t count = 0;
  for (std::uint32_t c = nodes_[index].first_child; c != SexpNode::kNoNode;
       c = nodes_[c].next_sibling)
    ++count;
  return count;
}

}  // namespace rc3d::parser
