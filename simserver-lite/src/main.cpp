// simserver-lite: a stand-in for rcssserver3d 0.7.3. See simserver-lite/README.md.
// Boost 1.74 asio/awaitable.hpp uses std::exchange without <utility> (C++20, gcc 12).
#include <utility>

#include <boost/asio.hpp>

#include "rc3d/sim/server/options.hpp"
#include "rc3d/sim/server/server.hpp"

#include <chrono>
#include <csignal>
#include <functional>
#include <iostream>
#include <string_view>
#include <vector>

int main(int argc, char** argv) {
  using namespace rc3d::sim::server;
  const std::vector<std::string_view> args(argv + 1, argv + argc);
  const auto parsed = parse_command_line(args);
  if (!parsed.options) {
    std::cerr << "simserver-lite: " << parsed.error << '\n';
    return 2;
  }
  if (parsed.options->help) {
    std::cout << usage();
    return 0;
  }
  boost::asio::io_context io;
  std::string error;
  auto server = Server::create(io, *parsed.options, nullptr, error);
  if (!server) {
    std::cerr << "simserver-lite: " << error << '\n';
    return 1;
  }
  boost::asio::signal_set signals(io, SIGINT, SIGTERM);
  signals.async_wait([&](const boost::system::error_code& ec, int signal_number) {
    if (ec) return;
    std::cerr << "simserver-lite: signal " << signal_number << ", stopping\n";
    server->stop();
  });
  server->start();
  std::cout << ports_line(server->agent_port(), server->monitor_port()) << std::endl;
  // When the server finishes on its own (--duration, killsim) the signal wait is the
  // only work left: cancel it so that run() returns.
  boost::asio::steady_timer watchdog(io);
  std::function<void()> watch = [&] {
    watchdog.expires_after(std::chrono::milliseconds(50));
    watchdog.async_wait([&](const boost::system::error_code& ec) {
      if (ec) return;
      if (server->finished()) {
        signals.cancel();
        return;
      }
      watch();
    });
  };
  watch();
  io.run();
  return 0;
}
