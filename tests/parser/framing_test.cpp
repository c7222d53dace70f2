// Length-prefixed framing (protocol.md §1).

#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "rc3d/parser/framing.hpp"

namespace rc3d::parser {
namespace {

std::vector<std::string> drain(FrameDecoder& decoder) {
  std::vector<std::string> out;
  while (auto frame = decoder.next()) out.emplace_back(*frame);
  return out;
}

TEST(Framing, PrefixIsBigEndianPayloadLength) {
  const std::string frame = encode_frame("(syn)");
  ASSERT_EQ(frame.size(), 9u);
  EXPECT_EQ(frame.substr(0, 4), std::string("\0\0\0\5", 4));
  EXPECT_EQ(frame.substr(4), "(syn)");
  const std::string big = encode_frame(std::string(0x012345, 'x'));
  EXPECT_EQ(static_cast<unsigned char>(big[1]), 0x01);
  EXPECT_EQ(static_cast<unsigned char>(big[2]), 0x23);
  EXPECT_EQ(static_cast<unsigned char>(big[3]), 0x45);
  std::string appended = "ab";
  append_frame(appended, "c");
  EXPECT_EQ(appended, std::string("ab\0\0\0\1c", 7));
}

TEST(Framing, AnyChunkingGivesTheSameFrames) {
  const std::vector<std::string> payloads{"(time (now 1.00))", "", "(syn)", std::string(3000, 'a'),
                                          "(he1 0.5)"};
  std::string stream;
  for (const auto& p : payloads) append_frame(stream, p);

  // One byte at a time.
  FrameDecoder bytewise;
  std::vector<std::string> got;
  for (char c : stream) {
    bytewise.feed(std::string_view(&c, 1));
    for (auto& f : drain(bytewise)) got.push_back(f);
  }
  EXPECT_EQ(got, payloads);

  // All at once.
  FrameDecoder whole;
  whole.feed(stream);
  EXPECT_EQ(drain(whole), payloads);
  EXPECT_EQ(whole.buffered_bytes(), 0u);

  // Random chunks, seeded.
  std::mt19937 rng(7);
  for (int round = 0; round < 200; ++round) {
    FrameDecoder decoder;
    std::vector<std::string> frames;
    std::size_t pos = 0;
    while (pos < stream.size()) {
      const std::size_t n = std::uniform_int_distribution<std::size_t>(1, 700)(rng);
      decoder.feed(std::string_view(stream).substr(pos, n));
      pos += n;
      if (rng() % 2)
        for (auto& f : drain(decoder)) frames.push_back(f);
    }
    for (auto& f : drain(decoder)) frames.push_back(f);
    ASSERT_EQ(frames, payloads) << "round " << round;
    EXPECT_FALSE(decoder.failed());
  }
}

TEST(Framing, IncompleteFrameWaits) {
  FrameDecoder decoder;
  const std::string frame = encode_frame("(syn)");
  decoder.feed(std::string_view(frame).substr(0, 3));
  EXPECT_FALSE(decoder.next());
  decoder.feed(std::string_view(frame).substr(3, 4));
  EXPECT_FALSE(decoder.next());
  EXPECT_EQ(decoder.buffered_bytes(), 7u);
  decoder.feed(std::string_view(frame).substr(7));
  auto payload = decoder.next();
  ASSERT_TRUE(payload);
  EXPECT_EQ(*payload, "(syn)");
  EXPECT_FALSE(decoder.next());
}

TEST(Framing, LengthFFFFFFFFIsAStickyErrorWithoutAllocation) {
  FrameDecoder decoder;
  std::string stream = encode_frame("(syn)");
  const std::size_t bad_at = stream.size();
  stream += std::string("\xFF\xFF\xFF\xFF", 4);
  stream += "(more)";
  decoder.feed(stream);
  ASSERT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error()->offset, bad_at);
  EXPECT_NE(decoder.error()->reason.find("4294967295"), std::string::npos);
  // The frame before the bad prefix is still delivered, nothing after it.
  auto first = decoder.next();
  ASSERT_TRUE(first);
  EXPECT_EQ(*first, "(syn)");
  EXPECT_FALSE(decoder.next());
  decoder.feed(encode_frame("(syn)"));  // sticky
  EXPECT_FALSE(decoder.next());
  EXPECT_TRUE(decoder.failed());
  EXPECT_LE(decoder.buffered_bytes(), 4u);
  decoder.reset();
  EXPECT_FALSE(decoder.failed());
  decoder.feed(encode_frame("(syn)"));
  EXPECT_TRUE(decoder.next());
}

TEST(Framing, OversizeByOneAndSettableMaximum) {
  FrameDecoder small(16);
  EXPECT_EQ(small.max_frame_bytes(), 16u);
  small.feed(encode_frame(std::string(16, 'x')));
  EXPECT_TRUE(small.next());
  small.feed(encode_frame(std::string(17, 'x')));
  EXPECT_TRUE(small.failed());
  EXPECT_FALSE(small.next());

  FrameDecoder deflt;
  EXPECT_EQ(deflt.max_frame_bytes(), 64u * 1024u);
  deflt.feed(std::string("\x00\x01\x00\x01", 4));  // 65537 announced
  EXPECT_TRUE(deflt.failed());
}

TEST(Framing, ErrorDetectedFromTheHeaderAloneFedBytewise) {
  // An unprefixed "(scene ..." reads as a length of ~0x28xxxxxx (§1).
  FrameDecoder decoder;
  const std::string raw = "(scene rsg/agent/nao/nao.rsg)";
  for (std::size_t i = 0; i < 3; ++i) decoder.feed(raw.substr(i, 1));
  EXPECT_FALSE(decoder.failed());
  decoder.feed(raw.substr(3, 1));
  EXPECT_TRUE(decoder.failed());
  EXPECT_EQ(decoder.error()->offset, 0u);
}

}  // namespace
}  // namespace rc3d::parser
