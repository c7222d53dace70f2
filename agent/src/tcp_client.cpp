#include "rc3d/agent/tcp_client.hpp"

#include <array>
#include <utility>  // before Asio: Boost 1.74's awaitable.hpp uses std::exchange

#include <boost/asio.hpp>

namespace rc3d::agent {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;

struct TcpClient::Impl {
  asio::io_context io;
  tcp::socket socket{io};
  std::array<char, 64 * 1024> buffer{};

  /// Runs the io_context until the pending operation completes or `timeout`
  /// passes; on timeout the socket is closed (cancelling the operation).
  bool run_for(std::chrono::milliseconds timeout, const bool& done) {
    io.restart();
    io.run_for(timeout);
    if (done) return true;
    boost::system::error_code ignored;
    socket.close(ignored);
    io.restart();
    io.run();  // let the cancelled handler run
    return false;
  }
};

namespace {
NetStatus from_error(const boost::system::error_code& ec, const char* what) {
  if (ec == asio::error::eof || ec == asio::error::connection_reset ||
      ec == asio::error::broken_pipe)
    return {NetStatus::Code::kClosed,
            std::string("server closed the connection (") + what + ": " + ec.message() + ")"};
  return {NetStatus::Code::kError, std::string(what) + ": " + ec.message()};
}
}  // namespace

TcpClient::TcpClient() : impl_(std::make_unique<Impl>()) {}
TcpClient::~TcpClient() {
  close();
}

bool TcpClient::is_open() const {
  return impl_->socket.is_open();
}

void TcpClient::close() {
  boost::system::error_code ignored;
  if (impl_->socket.is_open()) {
    impl_->socket.shutdown(tcp::socket::shutdown_both, ignored);
    impl_->socket.close(ignored);
  }
}

NetStatus TcpClient::connect(const std::string& host, int port, std::chrono::milliseconds timeout) {
  if (port <= 0 || port > 65535)
    return {NetStatus::Code::kError, "port " + std::to_string(port) + " is outside 1-65535"};
  close();
  boost::system::error_code ec;
  tcp::resolver resolver(impl_->io);
  const auto endpoints = resolver.resolve(host, std::to_string(port), ec);
  if (ec) return {NetStatus::Code::kError, "cannot resolve '" + host + "': " + ec.message()};
  bool done = false;
  boost::system::error_code result;
  asio::async_connect(impl_->socket, endpoints,
                      [&](const boost::system::error_code& e, const tcp::endpoint&) {
                        result = e;
                        done = true;
                      });
  const std::string where = host + ":" + std::to_string(port);
  if (!impl_->run_for(timeout, done))
    return {NetStatus::Code::kTimeout, "no answer from " + where + " within " +
                                           std::to_string(timeout.count()) + " ms (connect)"};
  if (result)
    return {NetStatus::Code::kError, "cannot connect to " + where + ": " + result.message()};
  impl_->socket.set_option(tcp::no_delay(true), ec);
  return {};
}

NetStatus TcpClient::write(std::string_view bytes, std::chrono::milliseconds timeout) {
  if (!impl_->socket.is_open()) return {NetStatus::Code::kClosed, "not connected"};
  bool done = false;
  boost::system::error_code result;
  asio::async_write(impl_->socket, asio::buffer(bytes.data(), bytes.size()),
                    [&](const boost::system::error_code& e, std::size_t) {
                      result = e;
                      done = true;
                    });
  if (!impl_->run_for(timeout, done))
    return {NetStatus::Code::kTimeout,
            "could not send within " + std::to_string(timeout.count()) + " ms"};
  if (result) return from_error(result, "send");
  return {};
}

NetStatus TcpClient::read_some(std::string& out, std::chrono::milliseconds timeout) {
  if (!impl_->socket.is_open()) return {NetStatus::Code::kClosed, "not connected"};
  bool done = false;
  boost::system::error_code result;
  std::size_t n = 0;
  impl_->socket.async_read_some(asio::buffer(impl_->buffer),
                                [&](const boost::system::error_code& e, std::size_t got) {
                                  result = e;
                                  n = got;
                                  done = true;
                                });
  if (!impl_->run_for(timeout, done))
    return {NetStatus::Code::kTimeout,
            "no message from the server within " + std::to_string(timeout.count()) + " ms"};
  if (result) return from_error(result, "receive");
  out.append(impl_->buffer.data(), n);
  return {};
}

}  // namespace rc3d::agent
