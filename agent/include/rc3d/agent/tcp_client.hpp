#pragma once
// A blocking TCP client with deadlines (Boost.Asio). Every call either
// completes within its timeout or returns an error with a reason: a dead server
// never hangs the agent.

#include <chrono>
#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace rc3d::agent {

/// Outcome of a client call.
struct NetStatus {
  enum class Code { kOk, kTimeout, kClosed, kError };
  Code code = Code::kOk;
  std::string reason;  ///< empty when kOk
  bool ok() const { return code == Code::kOk; }
};

class TcpClient {
 public:
  TcpClient();
  ~TcpClient();
  TcpClient(const TcpClient&) = delete;
  TcpClient& operator=(const TcpClient&) = delete;

  /// Resolve `host` and connect to `port` within `timeout`.
  NetStatus connect(const std::string& host, int port, std::chrono::milliseconds timeout);
  /// Write all bytes within `timeout`.
  NetStatus write(std::string_view bytes, std::chrono::milliseconds timeout);
  /// Read whatever is available (at least one byte) into `out` (appended),
  /// waiting at most `timeout`.
  NetStatus read_some(std::string& out, std::chrono::milliseconds timeout);
  void close();
  bool is_open() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rc3d::agent
