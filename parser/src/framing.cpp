#include "rc3d/parser/framing.hpp"

#include <cassert>
#include <string>

namespace rc3d::parser {

void append_frame(std::string& out, std::string_view payload) {
  assert(payload.size() <= 0xFFFFFFFFu);
  const auto n = static_cast<std::uint32_t>(payload.size());
  const char header[kFrameHeaderBytes] = {
      static_cast<char>((n >> 24) & 0xFFu), static_cast<char>((n >> 16) & 0xFFu),
      static_cast<char>((n >> 8) & 0xFFu), static_cast<char>(n & 0xFFu)};
  out.append(header, kFrameHeaderBytes);
  out.append(payload);
}

std::string encode_frame(std::string_view payload) {
  std::string out;
  out.reserve(kFrameHeaderBytes + payload.size());
  append_frame(out, payload);
  return out;
}

FrameDecoder::FrameDecoder(std::size_t max_frame_bytes) : max_frame_bytes_(max_frame_bytes) {}

namespace {
std::size_t read_length(const char* p) {
  const auto* h = reinterpret_cast<const unsigned char*>(p);
  return (std::size_t{h[0]} << 24) | (std::size_t{h[1]} << 16) | (std::size_t{h[2]} << 8) |
         std::size_t{h[3]};
}
}  // namespace

void FrameDecoder::feed(std::string_view bytes) {
  if (error_ || bytes.empty()) return;
  if (read_pos_ > 0) {  // drop frames already handed out
    buffer_.erase(0, read_pos_);
    stream_offset_ += read_pos_;
    scan_pos_ -= read_pos_;
    read_pos_ = 0;
  }
  // Only bytes actually received are stored; an announced length is checked
  // against the maximum as soon as its 4 bytes are here and never reserved.
  buffer_.append(bytes);
  check_headers();
}

void FrameDecoder::check_headers() {
  while (scan_pos_ + kFrameHeaderBytes <= buffer_.size()) {
    const std::size_t len = read_length(buffer_.data() + scan_pos_);
    if (len > max_frame_bytes_) {
      error_ = ParseError{static_cast<std::size_t>(stream_offset_ + scan_pos_),
                          "frame length " + std::to_string(len) + " exceeds the maximum of " +
                              std::to_string(max_frame_bytes_) + " bytes"};
      buffer_.resize(scan_pos_);  // complete frames before it can still be read
      return;
    }
    scan_pos_ += kFrameHeaderBytes + len;
  }
}

std::optional<std::string_view> FrameDecoder::next() {
  const std::size_t available = buffer_.size() - read_pos_;
  if (available < kFrameHeaderBytes) return std::nullopt;
  const std::size_t len = read_length(buffer_.data() + read_pos_);
  if (available - kFrameHeaderBytes < len) return std::nullopt;
  const std::string_view payload(buffer_.data() + read_pos_ + kFrameHeaderBytes, len);
  read_pos_ += kFrameHeaderBytes + len;
  return payload;
}

void FrameDecoder::reset() {
  buffer_.clear();
  read_pos_ = 0;
  scan_pos_ = 0;
  stream_offset_ = 0;
  error_.reset();
}

}  // namespace rc3d::parser
