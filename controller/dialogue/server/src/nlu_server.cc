#include "rad/dialogue/nlu_server.h"

#include <httplib.h>
#include <sys/socket.h>

#include <utility>

namespace rad::dialogue {
namespace {

constexpr int kListenBacklog = 128;  // connections waiting to be accepted

}  // namespace

struct NluServer::Impl {
  Impl(RasaApi* a, NluServerOptions o) : api(a), options(std::move(o)) {}
  RasaApi* api;
  NluServerOptions options;
  httplib::Server server;
  int listen_fd = -1;  // the listening socket, once bound
};

NluServer::NluServer(RasaApi* api, NluServerOptions options)
    : impl_(std::make_unique<Impl>(api, std::move(options))) {
  httplib::Server& s = impl_->server;
  const NluServerOptions& o = impl_->options;
  s.set_payload_max_length(o.max_body_bytes);
  s.set_read_timeout(o.timeout_s, 0);
  s.set_write_timeout(o.timeout_s, 0);
  s.set_keep_alive_timeout(o.timeout_s);
  // Small answers on kept-alive connections: without this, Nagle's algorithm against the
  // client's delayed ACK adds ~40 ms to every response (measured: p50 87 ms, against 1 ms).
  s.set_tcp_nodelay(true);
  // SO_REUSEADDR only: a restart may reuse a port in TIME_WAIT, but a second server on a port in
  // use must fail (httplib's default SO_REUSEPORT would let both bind and split the requests).
  Impl* impl = impl_.get();
  s.set_socket_options([impl](socket_t sock) {
    int yes = 1;
    setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof(yes));
    impl->listen_fd = sock;
  });
  const auto threads = static_cast<std::size_t>(o.threads);
  s.new_task_queue = [threads] { return new httplib::ThreadPool(threads); };
  const httplib::Server::Handler handle = [api](const httplib::Request& req,
                                                httplib::Response& res) {
    const ApiResponse r = api->Handle(req.method, req.path, req.body);
    res.status = r.status;
    res.set_content(r.body, r.content_type);
  };
  for (auto route :
       {&httplib::Server::Get, &httplib::Server::Post, &httplib::Server::Put,
        &httplib::Server::Delete, &httplib::Server::Patch, &httplib::Server::Options}) {
    (s.*route)(".*", handle);
  }
  // What httplib refuses before any handler (a body over the limit: 413; a malformed request:
  // 400) still gets Rasa's error object.
  const std::string version = api->version();
  s.set_error_handler([version](const httplib::Request&, httplib::Response& res) {
    if (!res.body.empty()) return;
    const bool too_large = res.status == 413;
    const ApiResponse r =
        RasaError(res.status, too_large ? "PayloadTooLarge" : "BadRequest",
                  too_large ? "the request body is too large" : "the request was refused", version);
    res.set_content(r.body, r.content_type);
  });
}

NluServer::~NluServer() {
  if (IsRunning()) Stop();
}

int NluServer::Bind() {
  const NluServerOptions& o = impl_->options;
  int port = -1;
  if (o.port == 0) {
    port = impl_->server.bind_to_any_port(o.bind);
  } else if (impl_->server.bind_to_port(o.bind, o.port)) {
    port = o.port;
  }
  if (port <= 0) return -1;
  // Debian's library listens with a backlog of 5: a burst of new clients overflows it and each
  // dropped SYN costs its client a 1 s retransmission (measured: 1,014 ms worst case with 8
  // clients connecting at once). Linux lets a second listen() raise it.
  if (impl_->listen_fd >= 0) ::listen(impl_->listen_fd, kListenBacklog);
  return port;
}

bool NluServer::Listen() { return impl_->server.listen_after_bind(); }

void NluServer::Stop() { impl_->server.stop(); }

bool NluServer::IsRunning() const { return impl_->server.is_running(); }

}  // namespace rad::dialogue
