// The Server's connections: the two listeners, accept, the read loops, the write
// queues and closing (server_impl.hpp).
#include "server_impl.hpp"

#include <sstream>

namespace rc3d::sim::server {

namespace {

std::string endpoint_text(const tcp::socket& socket) {
  boost::system::error_code ec;
  const auto ep = socket.remote_endpoint(ec);
  if (ec) return "?";
  std::ostringstream out;
  out << ep.address().to_string() << ':' << ep.port();
  return out.str();
}

}  // namespace

Connection::Connection(tcp::socket s, Kind k)
    : kind(k), socket(std::move(s)), peer(endpoint_text(socket)) {}

// ------------------------------------------------------------------ listeners

bool Server::Impl::bind(tcp::acceptor& acceptor, std::uint16_t port, std::string& error) {
  boost::system::error_code ec;
  const auto address = asio::ip::make_address(options.bind_address, ec);
  if (ec) {
    error = "bad --bind address '" + options.bind_address + "': " + ec.message();
    return false;
  }
  const tcp::endpoint endpoint(address, port);
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(tcp::acceptor::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    error = "cannot listen on " + options.bind_address + ":" + std::to_string(port) + ": " +
            ec.message();
    return false;
  }
  return true;
}

void Server::Impl::shutdown() {
  if (finished) return;
  finished = true;
  boost::system::error_code ec;
  agent_acceptor.close(ec);
  monitor_acceptor.close(ec);
  cycle_timer.cancel();
  wait_timer.cancel();
  for (auto& [id, agent] : agents) close_socket(*agent);
  for (auto& [id, monitor] : monitors) close_socket(*monitor);
  for (auto& [id, agent] : agents)
    if (agent->robot) world.remove_robot(*agent->robot);
  counters.agents_closed += agents.size();
  agents.clear();
  monitors.clear();
  if (log_file.is_open()) log_file.flush();
  if (record_file.is_open()) record_file.flush();
}

void Server::Impl::post_shutdown() {
  asio::post(io, [self = shared_from_this()] { self->shutdown(); });
}

void Server::Impl::close_socket(Connection& c) {
  c.open = false;
  boost::system::error_code ec;
  c.socket.shutdown(tcp::socket::shutdown_both, ec);
  c.socket.close(ec);
}

// ------------------------------------------------------------------ accept

void Server::Impl::accept_agent() {
  agent_acceptor.async_accept(
      [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
        if (self->finished) return;
        if (!ec) {
          socket.set_option(tcp::no_delay(true), ec);
          self->on_agent_connected(std::make_shared<AgentSession>(std::move(socket)));
        } else if (ec != asio::error::operation_aborted) {
          self->log("simserver-lite: agent accept failed: " + ec.message());
        }
        self->accept_agent();
        if (self->options.sync_mode) self->schedule_sync_cycle();
      });
}

void Server::Impl::accept_monitor() {
  monitor_acceptor.async_accept(
      [self = shared_from_this()](boost::system::error_code ec, tcp::socket socket) {
        if (self->finished) return;
        if (!ec) {
          socket.set_option(tcp::no_delay(true), ec);
          auto monitor = std::make_shared<MonitorSession>(std::move(socket));
          monitor->id = self->next_connection_id++;
          self->monitors.emplace(monitor->id, monitor);
          self->log("simserver-lite: monitor " + monitor->peer + " (#" +
                    std::to_string(monitor->id) + ") connected");
          // §10.1: a full state right away.
          self->send(*monitor, self->monitor_message(*monitor, true));
          self->read_monitor(monitor);
        } else if (ec != asio::error::operation_aborted) {
          self->log("simserver-lite: monitor accept failed: " + ec.message());
        }
        self->accept_monitor();
      });
}

// ------------------------------------------------------------------ output

void Server::Impl::send(Connection& c, std::string framed) {
  if (!c.open) return;
  c.out_bytes += framed.size();
  c.out_queue.push_back(std::move(framed));
  if (c.out_bytes > kMaxQueuedOutput) {
    // Closed later: send() runs inside loops over the sessions.
    c.open = false;
    const std::string reason = "does not read its messages (" + std::to_string(c.out_bytes) +
                               " bytes queued): connection closed";
    asio::post(io, [self = shared_from_this(), kind = c.kind, id = c.id, reason] {
      if (kind == Connection::Kind::kAgent) {
        self->close_agent(id, reason);
      } else {
        self->close_monitor(id, reason);
      }
    });
    return;
  }
  if (!c.writing) write_next(c);
}

void Server::Impl::write_next(Connection& c) {
  if (!c.open || c.out_queue.empty()) {
    c.writing = false;
    return;
  }
  c.writing = true;
  auto keep = shared_of(c);
  asio::async_write(c.socket, asio::buffer(c.out_queue.front()),
                    [self = shared_from_this(), keep](boost::system::error_code ec, std::size_t) {
                      auto& session = *keep;
                      if (!session.open) return;
                      session.out_bytes -= session.out_queue.front().size();
                      session.out_queue.pop_front();
                      if (ec) {
                        self->log_client(session, "client",
                                         "write failed (" + ec.message() + "): closed");
                        self->close_connection(session, "");
                        return;
                      }
                      self->write_next(session);
                    });
}

std::shared_ptr<Connection> Server::Impl::shared_of(const Connection& c) {
  if (c.kind == Connection::Kind::kAgent) return agents.at(c.id);
  return monitors.at(c.id);
}

void Server::Impl::close_connection(const Connection& c, const std::string& reason) {
  if (c.kind == Connection::Kind::kAgent) {
    close_agent(c.id, reason);
  } else {
    close_monitor(c.id, reason);
  }
}

// ------------------------------------------------------------------ input

void Server::Impl::read_agent(const std::shared_ptr<AgentSession>& agent) {
  agent->socket.async_read_some(
      asio::buffer(agent->read_buffer),
      [self = shared_from_this(), agent](boost::system::error_code ec, std::size_t n) {
        if (!agent->open || self->finished) return;
        if (ec) {
          std::string reason =
              ec == asio::error::eof ? "disconnected" : "connection lost (" + ec.message() + ")";
          if (const auto partial = agent->decoder.buffered_bytes(); partial > 0)
            reason += "; " + std::to_string(partial) + " bytes of an incomplete message discarded";
          self->close_agent(agent->id, reason);
          return;
        }
        agent->decoder.feed(std::string_view(agent->read_buffer.data(), n));
        while (auto frame = agent->decoder.next()) self->on_agent_frame(*agent, *frame);
        if (agent->decoder.failed()) {
          // The real server would wait forever for the announced bytes; a stuck
          // connection helps nobody, so it is closed with the reason.
          self->close_agent(agent->id, "bad frame: " + agent->decoder.error()->reason +
                                           " (at stream byte " +
                                           std::to_string(agent->decoder.error()->offset) +
                                           "): connection closed");
          return;
        }
        self->read_agent(agent);
        if (self->options.sync_mode) self->schedule_sync_cycle();
      });
}

void Server::Impl::read_monitor(const std::shared_ptr<MonitorSession>& monitor) {
  monitor->socket.async_read_some(
      asio::buffer(monitor->read_buffer),
      [self = shared_from_this(), monitor](boost::system::error_code ec, std::size_t n) {
        if (!monitor->open || self->finished) return;
        if (ec) {
          self->close_monitor(monitor->id, ec == asio::error::eof
                                               ? "disconnected"
                                               : "connection lost (" + ec.message() + ")");
          return;
        }
        monitor->decoder.feed(std::string_view(monitor->read_buffer.data(), n));
        while (auto frame = monitor->decoder.next()) self->on_monitor_frame(*monitor, *frame);
        if (monitor->decoder.failed()) {
          self->close_monitor(monitor->id, "bad frame: " + monitor->decoder.error()->reason +
                                               ": connection closed");
          return;
        }
        self->read_monitor(monitor);
      });
}

// ------------------------------------------------------------------ closing

void Server::Impl::close_agent(std::uint64_t id, const std::string& reason) {
  const auto it = agents.find(id);
  if (it == agents.end()) return;
  auto agent = it->second;
  if (!reason.empty()) log_client(*agent, "agent", reason);
  close_socket(*agent);
  if (agent->robot) log("simserver-lite: agent #" + std::to_string(id) + ": robot removed");
  sim.remove_player(*agent);
  agents.erase(it);
  ++counters.agents_closed;
  if (options.sync_mode && !finished) schedule_sync_cycle();
}

void Server::Impl::close_monitor(std::uint64_t id, const std::string& reason) {
  const auto it = monitors.find(id);
  if (it == monitors.end()) return;
  if (!reason.empty()) log_client(*it->second, "monitor", reason);
  close_socket(*it->second);
  monitors.erase(it);
}

}  // namespace rc3d::sim::server
