// A minimal robot-protocol client for the tests (no libfranka): the TCP command messages and the
// UDP state/command exchange of research interface 5, as libfranka's Network class sends them.
#pragma once

#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstdint>
#include <cstring>
#include <optional>
#include <vector>

#include "rad/hw/franka_wire.h"

namespace rad::testing {

namespace wire = hw::wire;

class ProtocolClient {
 public:
  ProtocolClient() = default;
  ~ProtocolClient() {
    if (tcp_ >= 0) ::close(tcp_);
    if (udp_ >= 0) ::close(udp_);
  }
  ProtocolClient(const ProtocolClient&) = delete;
  ProtocolClient& operator=(const ProtocolClient&) = delete;

  // Opens the TCP connection and the client's UDP socket; false when the server is not there.
  bool Open(std::uint16_t port) {
    tcp_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    if (::connect(tcp_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) != 0) return false;
    udp_ = ::socket(AF_INET, SOCK_DGRAM, 0);
    sockaddr_in u{};
    u.sin_family = AF_INET;
    ::inet_pton(AF_INET, "127.0.0.1", &u.sin_addr);
    if (::bind(udp_, reinterpret_cast<sockaddr*>(&u), sizeof(u)) != 0) return false;
    socklen_t len = sizeof(u);
    ::getsockname(udp_, reinterpret_cast<sockaddr*>(&u), &len);
    udp_port_ = ntohs(u.sin_port);
    return true;
  }

  // Sends a request of `command` with `payload` (nullptr, 0: none); returns its id.
  std::uint32_t Send(wire::Command command, const void* payload, std::size_t size) {
    const std::uint32_t id = next_id_++;
    std::vector<std::uint8_t> out(sizeof(wire::Header) + size);
    const wire::Header h{command, id, static_cast<std::uint32_t>(out.size())};
    std::memcpy(out.data(), &h, sizeof(h));
    if (size > 0) std::memcpy(out.data() + sizeof(h), payload, size);
    SendRaw(out.data(), out.size());
    return id;
  }
  void SendRaw(const void* bytes, std::size_t size) { ::send(tcp_, bytes, size, MSG_NOSIGNAL); }

  // The next response on the command connection: header and payload; nullopt when the server
  // closed the connection or nothing came within `timeout_ms`.
  struct Response {
    wire::Header header{};
    std::vector<std::uint8_t> payload;
    [[nodiscard]] std::uint8_t status() const { return payload.empty() ? 0xff : payload[0]; }
  };
  std::optional<Response> Receive(int timeout_ms = 2000) {
    Response r;
    if (!ReadExactly(&r.header, sizeof(r.header), timeout_ms)) return std::nullopt;
    if (r.header.size < sizeof(r.header)) return std::nullopt;
    r.payload.resize(r.header.size - sizeof(r.header));
    if (!r.payload.empty() && !ReadExactly(r.payload.data(), r.payload.size(), timeout_ms)) {
      return std::nullopt;
    }
    return r;
  }
  // True when the server has closed the command connection (within `timeout_ms`).
  bool Closed(int timeout_ms = 2000) {
    pollfd p{tcp_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return false;
    char c = 0;
    return ::recv(tcp_, &c, 1, MSG_PEEK) == 0;
  }

  std::optional<wire::ConnectResponse> Connect(std::uint16_t version = wire::kVersion) {
    const wire::ConnectRequest req{version, udp_port_};
    Send(wire::Command::kConnect, &req, sizeof(req));
    const auto r = Receive();
    if (!r || r->payload.size() != sizeof(wire::ConnectResponse)) return std::nullopt;
    wire::ConnectResponse out{};
    std::memcpy(&out, r->payload.data(), sizeof(out));
    return out;
  }

  // The next robot state (nullopt after `timeout_ms`); the server's address is learnt from it.
  std::optional<wire::Aligned<wire::RobotState>> ReceiveState(int timeout_ms = 100) {
    pollfd p{udp_, POLLIN, 0};
    if (::poll(&p, 1, timeout_ms) <= 0) return std::nullopt;
    wire::Aligned<wire::RobotState> s{};
    socklen_t len = sizeof(server_udp_);
    const ssize_t n = ::recvfrom(udp_, &s, sizeof(wire::RobotState), 0,
                                 reinterpret_cast<sockaddr*>(&server_udp_), &len);
    if (n != static_cast<ssize_t>(sizeof(wire::RobotState))) return std::nullopt;
    return s;
  }
  // The newest state waiting (older ones are skipped, as libfranka does).
  std::optional<wire::Aligned<wire::RobotState>> ReceiveNewestState(int timeout_ms = 100) {
    auto s = ReceiveState(timeout_ms);
    while (s) {
      auto more = ReceiveState(0);
      if (!more) break;
      s = more;
    }
    return s;
  }
  void SendCommand(const wire::RobotCommand& c) {
    ::sendto(udp_, &c, sizeof(c), 0, reinterpret_cast<const sockaddr*>(&server_udp_),
             sizeof(server_udp_));
  }
  void SendDatagram(const void* bytes, std::size_t size) {
    ::sendto(udp_, bytes, size, 0, reinterpret_cast<const sockaddr*>(&server_udp_),
             sizeof(server_udp_));
  }

 private:
  bool ReadExactly(void* out, std::size_t size, int timeout_ms) {
    auto* p = static_cast<std::uint8_t*>(out);
    std::size_t done = 0;
    while (done < size) {
      pollfd f{tcp_, POLLIN, 0};
      if (::poll(&f, 1, timeout_ms) <= 0) return false;
      const ssize_t n = ::recv(tcp_, p + done, size - done, 0);
      if (n <= 0) return false;
      done += static_cast<std::size_t>(n);
    }
    return true;
  }
  int tcp_ = -1;
  int udp_ = -1;
  std::uint16_t udp_port_ = 0;
  std::uint32_t next_id_ = 1;
  sockaddr_in server_udp_{};
};

}  // namespace rad::testing
