#pragma once
// Message framing of SimSpark (protocol.md §1): every message on the agent and the
// monitor port is a 4-byte unsigned big-endian payload length followed by exactly
// that many payload bytes, in both directions.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

#include "rc3d/parser/result.hpp"

namespace rc3d::parser {

/// Size of the length prefix in bytes.
inline constexpr std::size_t kFrameHeaderBytes = 4;
/// Default largest payload a FrameDecoder accepts (the server's recv buffer).
inline constexpr std::size_t kDefaultMaxFrameBytes = 64 * 1024;

/// `payload` with its 4-byte big-endian length prefix. Payloads longer than
/// 0xFFFFFFFF bytes cannot be framed (programmer error, asserted).
std::string encode_frame(std::string_view payload);

/// Appends the framed `payload` to `out` (no allocation when `out` has capacity).
void append_frame(std::string& out, std::string_view payload);

/// Streaming decoder for one byte stream (one TCP connection).
///
/// Bytes may arrive in any chunking, one byte at a time included. A length
/// prefix larger than the maximum (0xFFFFFFFF included) puts the decoder in a
/// sticky error state: the announced size is never allocated, `next()` returns
/// nothing from then on and `feed()` discards its input, until `reset()`.
/// Frames completed before the bad prefix can still be taken with `next()`.
class FrameDecoder {
 public:
  /// @param max_frame_bytes largest accepted payload in bytes (0 = only empty frames).
  explicit FrameDecoder(std::size_t max_frame_bytes = kDefaultMaxFrameBytes);

  /// Appends received bytes. Invalidates any view returned by `next()`.
  void feed(std::string_view bytes);

  /// The next complete payload (without prefix), or nothing if none is complete
  /// (or the stream is in error). The view points into the decoder and stays
  /// valid until the next call to `feed()`, `next()` or `reset()`.
  std::optional<std::string_view> next();

  /// True once an oversized length prefix was seen (sticky).
  bool failed() const noexcept { return error_.has_value(); }
  /// Why the stream failed; offset = stream byte offset of the bad length prefix.
  const std::optional<ParseError>& error() const noexcept { return error_; }

  /// Bytes received but not yet returned by `next()`.
  std::size_t buffered_bytes() const noexcept { return buffer_.size() - read_pos_; }
  /// Largest accepted payload in bytes.
  std::size_t max_frame_bytes() const noexcept { return max_frame_bytes_; }

  /// Forgets all buffered bytes and the error state (new connection).
  void reset();

 private:
  void check_headers();

  std::size_t max_frame_bytes_;
  std::string buffer_;
  std::size_t read_pos_ = 0;         ///< start of the first unread frame in buffer_
  std::size_t scan_pos_ = 0;         ///< first frame header not yet checked (may be past the end)
  std::uint64_t stream_offset_ = 0;  ///< stream offset of buffer_[0]
  std::optional<ParseError> error_;
};

}  // namespace rc3d::parser
