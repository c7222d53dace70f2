// The public Server over Server::Impl (server_impl.hpp lists where each part lives).
#include "rc3d/sim/server/server.hpp"

#include "server_impl.hpp"

namespace rc3d::sim::server {

Server::Impl::Impl(asio::io_context& io_context, const ServerOptions& opt, LogSink sink)
    : io(io_context),
      options(opt),
      log_sink(std::move(sink)),
      agent_acceptor(io_context),
      monitor_acceptor(io_context),
      cycle_timer(io_context),
      wait_timer(io_context),
      sim(opt) {}

Server::Server(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}

Server::~Server() {
  if (impl_) impl_->shutdown();
}

std::unique_ptr<Server> Server::create(asio::io_context& io, const ServerOptions& options,
                                       LogSink log, std::string& error) {
  auto impl = std::make_unique<Impl>(io, options, std::move(log));
  if (!impl->bind(impl->agent_acceptor, options.agent_port, error)) return nullptr;
  if (!impl->bind(impl->monitor_acceptor, options.monitor_port, error)) return nullptr;
  if (!options.log_path.empty()) {
    impl->log_file.open(options.log_path, std::ios::out | std::ios::trunc);
    if (!impl->log_file) {
      error = "cannot write --log file '" + options.log_path + "'";
      return nullptr;
    }
    impl->log_file << ground_truth_log_header();
  }
  if (!options.record_path.empty()) {
    impl->record_file.open(options.record_path, std::ios::out | std::ios::trunc);
    if (!impl->record_file) {
      error = "cannot write --record file '" + options.record_path + "'";
      return nullptr;
    }
  }
  return std::unique_ptr<Server>(new Server(std::move(impl)));
}

std::uint16_t Server::agent_port() const {
  boost::system::error_code ec;
  return impl_->agent_acceptor.local_endpoint(ec).port();
}

std::uint16_t Server::monitor_port() const {
  boost::system::error_code ec;
  return impl_->monitor_acceptor.local_endpoint(ec).port();
}

void Server::start() {
  impl_->start();
}

void Server::stop() {
  asio::post(impl_->io, [impl = impl_] { impl->shutdown(); });
}

bool Server::finished() const {
  return impl_->finished;
}

ServerStats Server::stats() const {
  ServerStats s = impl_->counters;
  s.agents_open = impl_->agents.size();
  s.monitors_open = impl_->monitors.size();
  s.robots = impl_->world.robots().size();
  return s;
}

}  // namespace rc3d::sim::server
