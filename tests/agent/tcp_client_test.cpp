// The agent's TCP client over real loopback sockets: every failure is an error
// with a reason within its timeout, never a hang.
#include <gtest/gtest.h>

#include <boost/asio.hpp>
#include <chrono>
#include <thread>
#include <utility>

#include "rc3d/agent/tcp_client.hpp"

namespace rc3d::agent {
namespace {

namespace asio = boost::asio;
using tcp = asio::ip::tcp;
using namespace std::chrono_literals;

/// A loopback port that refuses connections for as long as it lives: bound but not
/// listening, and without SO_REUSEADDR, so that no other process (a server of a test
/// running beside this one) can take the port meanwhile.
class RefusingPort {
 public:
  RefusingPort() : socket_(io_) {
    socket_.open(tcp::v4());
    socket_.bind(tcp::endpoint(asio::ip::address_v4::loopback(), 0));
  }
  int port() const { return socket_.local_endpoint().port(); }

 private:
  asio::io_context io_;
  tcp::socket socket_;
};

TEST(TcpClient, RefusedConnectionIsAnError) {
  const RefusingPort refusing;
  TcpClient c;
  // A timeout far beyond any stall of a loaded machine: a refusal is reported as an
  // error (kError, "cannot connect"), never waited out (kTimeout).
  const NetStatus st = c.connect("127.0.0.1", refusing.port(), 60s);
  EXPECT_FALSE(st.ok());
  EXPECT_EQ(st.code, NetStatus::Code::kError) << st.reason;
  EXPECT_NE(st.reason.find("cannot connect"), std::string::npos) << st.reason;
}

TEST(TcpClient, SilentServerTimesOutAndClosedServerIsReported) {
  asio::io_context io;
  tcp::acceptor acceptor(io, tcp::endpoint(asio::ip::address_v4::loopback(), 0));
  const int port = acceptor.local_endpoint().port();
  tcp::socket peer(io);
  std::thread server([&] { acceptor.accept(peer); });
  TcpClient c;
  ASSERT_TRUE(c.connect("127.0.0.1", port, 2000ms).ok());
  server.join();

  std::string got;
  const auto t0 = std::chrono::steady_clock::now();
  NetStatus st = c.read_some(got, 200ms);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_EQ(st.code, NetStatus::Code::kTimeout) << st.reason;
  EXPECT_GE(waited, 190ms) << "the timeout was not waited for";
  // A load-proof bound that still catches a read that ignores its timeout.
  EXPECT_LT(waited, 20s);
  EXPECT_TRUE(got.empty());

  // Reconnect, receive bytes, then the server closes: kClosed.
  std::thread server2([&] {
    tcp::socket p2(io);
    acceptor.accept(p2);
    asio::write(p2, asio::buffer(std::string("hello")));
    p2.close();
  });
  ASSERT_TRUE(c.connect("127.0.0.1", port, 2000ms).ok());
  server2.join();
  got.clear();
  while ((st = c.read_some(got, 2000ms)).ok()) {
  }
  EXPECT_EQ(got, "hello");
  EXPECT_EQ(st.code, NetStatus::Code::kClosed) << st.reason;
  EXPECT_NE(st.reason.find("closed"), std::string::npos);
}

TEST(TcpClient, BadPortAndHostAreErrors) {
  TcpClient c;
  EXPECT_FALSE(c.connect("127.0.0.1", 0, 100ms).ok());
  EXPECT_FALSE(c.connect("no-such-host.invalid", 3100, 1000ms).ok());
  std::string got;
  EXPECT_EQ(c.read_some(got, 10ms).code, NetStatus::Code::kClosed);
}

}  // namespace
}  // namespace rc3d::agent
