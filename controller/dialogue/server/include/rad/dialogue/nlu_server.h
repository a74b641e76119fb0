// An HTTP server in front of a RasaApi: bounded request bodies (413 beyond), per-read and
// per-write timeouts, a fixed pool of connection threads, and Rasa's error object for what the
// HTTP layer refuses itself. Listens on loopback unless told otherwise.
#pragma once

#include <cstddef>
#include <memory>
#include <string>

#include "rad/dialogue/rasa_api.h"

namespace rad::dialogue {

struct NluServerOptions {
  std::string bind = "127.0.0.1";
  int port = 5005;                         // Rasa's default; 0 picks a free one
  int threads = 8;                         // connections served at once
  std::size_t max_body_bytes = 64 * 1024;  // larger request bodies get 413
  int timeout_s = 5;                       // per read or write on a connection [s]
};

class NluServer {
 public:
  // @pre `api` outlives the server.
  NluServer(RasaApi* api, NluServerOptions options);
  ~NluServer();
  NluServer(const NluServer&) = delete;
  NluServer& operator=(const NluServer&) = delete;

  // Binds the address; returns the port (the one picked when options.port is 0), or -1 when the
  // address cannot be bound (in use, or not this machine's).
  int Bind();
  // Serves until Stop(); false when it could not serve (not bound).
  bool Listen();
  // From any thread (not from a signal handler); once, while IsRunning().
  void Stop();
  [[nodiscard]] bool IsRunning() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace rad::dialogue
