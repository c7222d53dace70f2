#pragma once
// Test harness for simserver-lite's server layer: an in-process Server on
// ephemeral ports running in its own thread (so ASan sees its memory), and a
// blocking TCP client speaking the framed protocol.

// Boost 1.74 asio/awaitable.hpp uses std::exchange without <utility>.
#include <utility>

#include <boost/asio.hpp>

#include "rc3d/parser/framing.hpp"
#include "rc3d/parser/perception.hpp"
#include "rc3d/sim/server/options.hpp"
#include "rc3d/sim/server/server.hpp"

#include <poll.h>

#include <chrono>
#include <cstdint>
#include <future>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <variant>
#include <vector>

namespace rc3d::sim::server::test {

/// A Server on 127.0.0.1 with ephemeral ports, run by a background thread.
class ServerThread {
 public:
  explicit ServerThread(ServerOptions options) {
    options.agent_port = 0;
    options.monitor_port = 0;
    options.bind_address = "127.0.0.1";
    std::string error;
    server_ = Server::create(
        io_, options,
        [this](std::string_view line) {
          std::lock_guard lock(mutex_);
          logs_.emplace_back(line);
        },
        error);
    error_ = error;
    if (!server_) return;
    server_->start();
    thread_ = std::thread([this] { io_.run(); });
  }
  ~ServerThread() {
    if (server_) server_->stop();
    if (thread_.joinable()) thread_.join();
    server_.reset();
  }
  ServerThread(const ServerThread&) = delete;
  ServerThread& operator=(const ServerThread&) = delete;

  bool ok() const { return server_ != nullptr; }
  const std::string& error() const { return error_; }
  std::uint16_t agent_port() const { return server_->agent_port(); }
  std::uint16_t monitor_port() const { return server_->monitor_port(); }

  /// Counters, read on the server's thread.
  ServerStats stats() {
    std::promise<ServerStats> promise;
    auto future = promise.get_future();
    boost::asio::post(io_, [&] { promise.set_value(server_->stats()); });
    if (future.wait_for(std::chrono::seconds(5)) != std::future_status::ready) return {};
    return future.get();
  }

  /// Waits (polling, up to `timeout`) until `condition(stats())` holds; true if it did.
  template <typename Condition>
  bool wait_until(Condition condition,
                  std::chrono::milliseconds timeout = std::chrono::seconds(20)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    do {
      if (condition(stats())) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    } while (std::chrono::steady_clock::now() < until);
    return condition(stats());
  }

  /// Waits until the io thread has exited (killsim, --duration).
  bool wait_finished(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (std::chrono::steady_clock::now() < until) {
      if (io_.stopped()) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return io_.stopped();
  }

  std::vector<std::string> logs() const {
    std::lock_guard lock(mutex_);
    return logs_;
  }
  /// A log line containing every one of `parts`, waiting up to `timeout`.
  std::optional<std::string> find_log(
      const std::vector<std::string>& parts,
      std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    do {
      for (const auto& line : logs()) {
        bool all = true;
        for (const auto& p : parts) all = all && line.find(p) != std::string::npos;
        if (all) return line;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
    } while (std::chrono::steady_clock::now() < until);
    return std::nullopt;
  }

 private:
  boost::asio::io_context io_;
  std::unique_ptr<Server> server_;
  std::thread thread_;
  std::string error_;
  mutable std::mutex mutex_;
  std::vector<std::string> logs_;
};

/// A blocking client on 127.0.0.1 with receive timeouts.
class Client {
 public:
  explicit Client(std::uint16_t port) : socket_(io_) {
    boost::system::error_code ec;
    socket_.connect({boost::asio::ip::make_address("127.0.0.1"), port}, ec);
    connected_ = !ec;
    if (connected_) socket_.set_option(boost::asio::ip::tcp::no_delay(true), ec);
  }
  bool connected() const { return connected_; }

  bool send_raw(std::string_view bytes) {
    boost::system::error_code ec;
    boost::asio::write(socket_, boost::asio::buffer(bytes.data(), bytes.size()), ec);
    return !ec;
  }
  bool send(std::string_view payload) { return send_raw(parser::encode_frame(payload)); }

  /// The next frame's payload; nullopt on timeout or when the peer closed.
  std::optional<std::string> receive(std::chrono::milliseconds timeout = std::chrono::seconds(5)) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (auto frame = decoder_.next()) return std::string(*frame);
      if (closed_) return std::nullopt;
      const auto left = until - std::chrono::steady_clock::now();
      if (left <= std::chrono::milliseconds(0)) return std::nullopt;
      if (!wait_readable(std::chrono::duration_cast<std::chrono::milliseconds>(left)))
        return std::nullopt;
      char buffer[65536];
      boost::system::error_code ec;
      const auto n = socket_.read_some(boost::asio::buffer(buffer), ec);
      if (ec) {
        closed_ = true;
        continue;
      }
      decoder_.feed(std::string_view(buffer, n));
    }
  }

  /// True if the server closes the connection within `timeout` (frames are drained).
  bool wait_closed(std::chrono::milliseconds timeout) {
    const auto until = std::chrono::steady_clock::now() + timeout;
    while (!closed_ && std::chrono::steady_clock::now() < until) {
      (void)receive(std::chrono::milliseconds(20));
    }
    return closed_;
  }

  void close() {
    boost::system::error_code ec;
    socket_.close(ec);
  }
  /// Half close: FIN after everything sent so far (the server reads it, then EOF).
  void shutdown_send() {
    boost::system::error_code ec;
    socket_.shutdown(boost::asio::ip::tcp::socket::shutdown_send, ec);
  }
  /// Abrupt close: RST instead of FIN.
  void reset() {
    boost::system::error_code ec;
    socket_.set_option(boost::asio::socket_base::linger(true, 0), ec);
    socket_.close(ec);
  }

 private:
  bool wait_readable(std::chrono::milliseconds timeout) {
    pollfd fd{socket_.native_handle(), POLLIN, 0};
    return ::poll(&fd, 1, static_cast<int>(timeout.count())) > 0;
  }

  boost::asio::io_context io_;
  boost::asio::ip::tcp::socket socket_;
  parser::FrameDecoder decoder_{16 * 1024 * 1024};
  bool connected_ = false;
  bool closed_ = false;
};

/// Parses a percept; a failed parse gives an empty Perception with no time.
inline parser::Perception parse(const std::string& message) {
  parser::Perception p;
  if (!parser::parse_perception(message, p)) p.clear();
  return p;
}

/// Message k of a replay, parsed: the Perception (the text in `raw` if given), or
/// an error text that names k (none within `timeout`, or it does not parse).
inline std::variant<parser::Perception, std::string> receive_perception(
    Client& client, std::size_t k, std::chrono::milliseconds timeout,
    std::string* raw = nullptr) {
  const auto m = client.receive(timeout);
  if (!m)
    return "no message " + std::to_string(k) + " within " +
           std::to_string(timeout.count() / 1000) + " s";
  parser::Perception p;
  if (auto st = parser::parse_perception(*m, p); !st)
    return "message " + std::to_string(k) + " does not parse: " + st.error().reason;
  if (raw) *raw = *m;
  return p;
}

}  // namespace rc3d::sim::server::test
