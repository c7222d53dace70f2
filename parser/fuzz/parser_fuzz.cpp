// Fuzz target for the framing decoder and every parser entry point. With clang it
// is a libFuzzer target (-fsanitize=fuzzer); with gcc, fuzz_driver.cpp runs it on
// mutated capture lines for a bounded time. Crashes and sanitizer reports are the
// failures; one property is checked too: what parse_perception accepts,
// write_perception writes as a message parse_perception accepts again (unless it is
// empty: only unknown predicates).

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <string_view>

#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/parser/server.hpp"
#include "rc3d/parser/sexp.hpp"

namespace {

/// Reports a broken property with the input that broke it, then crashes.
[[noreturn]] void property_failed(const char* what, std::string_view input,
                                  std::string_view extra) {
  std::fprintf(stderr, "property failed: %s\ninput (%zu bytes): %.*s\n%.*s\n", what, input.size(),
               static_cast<int>(input.size()), input.data(), static_cast<int>(extra.size()),
               extra.data());
  __builtin_trap();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);

  // Framing: feed in chunks whose sizes come from the input itself.
  rc3d::parser::FrameDecoder decoder(4096);
  std::size_t pos = 0;
  std::size_t chunk = size > 0 ? 1 + data[0] % 64 : 1;
  while (pos < size) {
    decoder.feed(input.substr(pos, chunk));
    pos += chunk;
    while (auto frame = decoder.next()) {
      if (frame->size() > decoder.max_frame_bytes())
        property_failed("frame larger than the maximum", input, "-");
    }
    chunk = 1 + (chunk * 7 + 3) % 97;
  }

  (void)rc3d::parser::check_sexp(input);
  rc3d::parser::SexpTree tree;
  (void)tree.parse(input);

  rc3d::parser::EffectorMessage commands;
  rc3d::parser::parse_effector_message(input, commands);

  rc3d::parser::Perception perception;
  if (rc3d::parser::parse_perception(input, perception)) {
    const std::string written = rc3d::parser::write_perception(perception, 3);
    // Only unknown predicates give an empty message, which is not a message.
    if (written.empty()) return 0;
    rc3d::parser::Perception again;
    const rc3d::parser::Status status = rc3d::parser::parse_perception(written, again);
    if (!status) property_failed("write_perception output does not parse", input, written);
  }
  return 0;
}
