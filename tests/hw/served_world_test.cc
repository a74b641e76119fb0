// The served world's person link (rad sim serve --scenario): it greets one driver, starts the
// participant when told, carries what they type and the world's reports, and refuses what is not
// its own (an error reply; an endless line closes the connection).
#include "rad/runner/served_world.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>

#include "rad/runner/served_trial.h"
#include "rad/scenarios/scenario.h"

namespace rad::runner {
namespace {

const char* const kScenario = RAD_SOURCE_DIR "/tests/hw/data/served_trial.yaml";

ServedWorldOptions LinkOnAnyPort() {
  ServedWorldOptions o;
  o.models_dir = RAD_MODELS_DIR;
  o.link_port = 0;
  return o;
}

// A raw client for what PersonLink never sends.
class RawLink {
 public:
  explicit RawLink(std::uint16_t port) {
    fd_ = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(port);
    ::inet_pton(AF_INET, "127.0.0.1", &a.sin_addr);
    connected_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof(a)) == 0;
  }
  ~RawLink() { ::close(fd_); }
  RawLink(const RawLink&) = delete;
  RawLink& operator=(const RawLink&) = delete;
  [[nodiscard]] bool connected() const { return connected_; }
  void Send(const std::string& bytes) { ::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL); }
  // The next line, empty when none came within `timeout_ms` or the world closed the link.
  std::string Line(int timeout_ms = 2000) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (buf_.find('\n') == std::string::npos) {
      pollfd p{fd_, POLLIN, 0};
      if (std::chrono::steady_clock::now() >= deadline || ::poll(&p, 1, 20) < 0) return {};
      if ((p.revents & POLLIN) == 0) continue;
      char b[4096];
      const ssize_t n = ::recv(fd_, b, sizeof(b), 0);
      if (n <= 0) {
        closed_ = true;
        return {};
      }
      buf_.append(b, static_cast<std::size_t>(n));
    }
    const std::size_t end = buf_.find('\n');
    std::string line = buf_.substr(0, end);
    buf_.erase(0, end + 1);
    return line;
  }
  // True when the world closes the connection within `timeout_ms`.
  bool Closed(int timeout_ms = 2000) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
    while (!closed_ && std::chrono::steady_clock::now() < deadline) Line(50);
    return closed_;
  }

 private:
  int fd_ = -1;
  bool connected_ = false;
  bool closed_ = false;
  std::string buf_;
};

TEST(PersonLink, TakesItsOwnMessagesAndRefusesTheRest) {
  const scenarios::TrialSet set = scenarios::LoadTrialSet(kScenario);
  ServedWorld world(set, set.trials.front(), LinkOnAnyPort());
  std::string why;
  EXPECT_TRUE(world.TakeLine(R"({"type":"start"})", &why)) << why;
  EXPECT_FALSE(world.TakeLine("not json at all", &why));
  EXPECT_NE(why.find("JSON"), std::string::npos) << why;
  EXPECT_FALSE(world.TakeLine("[1, 2]", &why));
  EXPECT_FALSE(world.TakeLine(R"({"kind":"start"})", &why));
  EXPECT_NE(why.find("type"), std::string::npos) << why;
  EXPECT_FALSE(world.TakeLine(R"({"type":"teleport"})", &why));
  EXPECT_NE(why.find("teleport"), std::string::npos) << why;
  EXPECT_FALSE(world.TakeLine(R"({"type":"event"})", &why));
  EXPECT_FALSE(world.TakeLine(R"({"type":"event","event":{"type":"no_such_event"}})", &why));
  EXPECT_NE(why.find("bad event"), std::string::npos) << why;
  const PersonLinkStats s = world.stats();
  EXPECT_EQ(s.lines_in, 1u);
  EXPECT_EQ(s.refused, 6u);
}

TEST(PersonLink, GreetsOneDriverAnswersErrorsAndClosesOnAnEndlessLine) {
  const scenarios::TrialSet set = scenarios::LoadTrialSet(kScenario);
  ServedWorld world(set, set.trials.front(), LinkOnAnyPort());
  world.Configure();
  world.Start();
  world.StartLink();
  {
    PersonLink link("127.0.0.1", world.link_port());
    EXPECT_EQ(link.set(), "served_trial");
    EXPECT_EQ(link.trial(), "trial_01");
    RawLink second(world.link_port());  // one driver at a time: the second is closed
    ASSERT_TRUE(second.connected());
    EXPECT_TRUE(second.Closed());
    // The participant starts when the driver says so, and asks for dressing in words.
    link.SendStart();
    std::vector<PersonLink::Said> said;
    PersonLink::World report;
    ArmState state;
    for (int k = 0; k < 5000 && said.empty(); ++k) {  // up to 5 s of world time
      world.Write(ArmCommand{});
      world.Read(&state);
      if (k % 10 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      ASSERT_TRUE(link.Poll(&said, &report));
    }
    ASSERT_EQ(said.size(), 1u);
    EXPECT_EQ(said[0].text, "could you help me with my jacket");
    EXPECT_TRUE(report.valid);
    EXPECT_EQ(report.holding, -1);
  }
  for (int k = 0; k < 200 && world.driver_connected(); ++k) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));  // the world sees it leave
  }
  RawLink raw(world.link_port());
  ASSERT_TRUE(raw.connected());
  EXPECT_NE(raw.Line().find("\"hello\""), std::string::npos);
  raw.Send("{\"type\":\"teleport\"}\n");
  const std::string reply = raw.Line();
  EXPECT_NE(reply.find("\"error\""), std::string::npos) << reply;
  EXPECT_NE(reply.find("teleport"), std::string::npos) << reply;
  raw.Send(std::string(kMaxLinkLine + 10, 'x'));  // no newline, ever
  EXPECT_TRUE(raw.Closed());
  world.StopLink();
  EXPECT_GE(world.stats().connections, 2u);
}

}  // namespace
}  // namespace rad::runner
