// The console of `rad chat`: the terminal with its prompt, and the words shown to the person for
// what the robot does.
#pragma once

#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <cstdio>
#include <deque>
#include <iostream>
#include <optional>
#include <string>

#include "rad/controller/dressing_controller.h"
#include "rad/controller/events.h"
#include "rad/runner/session.h"
#include "rad/scenarios/scenario.h"
#include "rad/sim/sim_backend.h"

namespace rad::app {

inline constexpr const char* kPrompt = "you> ";

// The terminal: colours when stdout is one, and a prompt line that survives the robot's output.
// In interactive mode the terminal is switched to non-canonical input so that a message printed
// while the person types can be followed by the prompt and what they had typed so far.
class Console {
 public:
  explicit Console(bool interactive) : interactive_(interactive), colour_(isatty(1) != 0) {
    if (!interactive_) return;
    if (tcgetattr(0, &saved_) == 0) {
      termios raw = saved_;
      raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
      raw.c_cc[VMIN] = 0;
      raw.c_cc[VTIME] = 0;
      raw_ = tcsetattr(0, TCSANOW, &raw) == 0;
    }
  }
  ~Console() { Restore(); }
  Console(const Console&) = delete;
  Console& operator=(const Console&) = delete;

  void Restore() {
    if (raw_) {
      HidePrompt();
      tcsetattr(0, TCSANOW, &saved_);
      raw_ = false;
    }
  }

  enum class Style { kPlain, kRobot, kPerson, kNote, kWarn, kBanner };

  void Line(double t, Style style, const std::string& who, const std::string& text) {
    HidePrompt();
    char stamp[32];
    std::snprintf(stamp, sizeof stamp, "[%6.1f s] ", t);
    std::string line = Colour("2") + stamp + Reset();
    switch (style) {
      case Style::kRobot:
        line += Colour("1;36") + who + Reset() + " " + text;
        break;
      case Style::kPerson:
        line += Colour("1;33") + who + Reset() + " " + text;
        break;
      case Style::kNote:
        line += Colour("2") + "  " + text + Reset();
        break;
      case Style::kWarn:
        line += Colour("1;31") + "  " + text + Reset();
        break;
      default:
        line += text;
    }
    std::cout << line << "\n";
    dirty_ = true;
  }
  void Text(const std::string& text, Style style = Style::kPlain) {
    HidePrompt();
    std::cout << (style == Style::kBanner ? Colour("1") : "") << text
              << (style == Style::kBanner ? Reset() : "") << "\n";
    dirty_ = true;
  }
  // Shows the prompt again after output (interactive only).
  void Refresh() {
    if (!interactive_ || prompt_shown_ || !dirty_) return;
    std::cout << Colour("1;33") << kPrompt << Reset() << typed_ << std::flush;
    prompt_shown_ = true;
    dirty_ = false;
  }
  void Flush() { std::cout << std::flush; }

  // Interactive: reads what is available without waiting; complete lines go to `lines`. Returns
  // false at the end of input (Ctrl-D on an empty line, or stdin closed).
  bool Poll(std::deque<std::string>* lines) {
    pollfd p{0, POLLIN, 0};
    while (poll(&p, 1, 0) > 0) {
      char buf[256];
      const ssize_t n = read(0, buf, sizeof buf);
      if (n <= 0) return false;
      for (ssize_t i = 0; i < n; ++i) {
        const char c = buf[i];
        if (!raw_) {  // canonical mode (not a real terminal): lines as they come
          if (c == '\n') {
            lines->push_back(typed_);
            typed_.clear();
          } else {
            typed_ += c;
          }
          continue;
        }
        if (c == '\n' || c == '\r') {
          if (!prompt_shown_) Refresh();
          std::cout << "\n";
          prompt_shown_ = false;
          lines->push_back(typed_);
          typed_.clear();
        } else if (c == 4) {  // Ctrl-D
          if (typed_.empty()) return false;
        } else if (c == 127 || c == 8) {  // backspace, a whole UTF-8 character
          while (!typed_.empty() && (static_cast<unsigned char>(typed_.back()) & 0xC0) == 0x80) {
            typed_.pop_back();
          }
          if (!typed_.empty()) {
            typed_.pop_back();
            Redraw();
          }
        } else if (c == 21) {  // Ctrl-U: clear the line
          typed_.clear();
          Redraw();
        } else if (static_cast<unsigned char>(c) >= 32 || c == '\t') {
          typed_ += c;
          if (prompt_shown_) {
            std::cout << c << std::flush;
          } else {
            Redraw();
          }
        }
      }
    }
    return true;
  }

 private:
  std::string Colour(const char* code) const {
    return colour_ ? std::string("\033[") + code + "m" : "";
  }
  std::string Reset() const { return colour_ ? "\033[0m" : ""; }
  void HidePrompt() {
    if (!prompt_shown_) return;
    std::cout << "\r\033[K";
    prompt_shown_ = false;
  }
  void Redraw() {
    HidePrompt();
    dirty_ = true;
    Refresh();
  }

  bool interactive_;
  bool colour_;
  bool raw_ = false;
  termios saved_{};
  bool prompt_shown_ = false;
  bool dirty_ = true;
  std::string typed_;
};

// What the robot is doing, in the words shown to the person; empty for states not worth a line.
std::string Describe(ControllerState s, int target_waypoint);
// What the person might type after each question.
const char* Hint(PromptKind p);
// The commands and phrases the robot understands, and its timeouts.
void PrintHelp(Console& out, const scenarios::TrialSpec& trial);
// What the controller's events look like on the console; nothing for events not worth a line.
void PrintEvent(Console& out, const Event& e, const ControllerTelemetry& tm,
                const scenarios::TrialSpec& trial);

// The session of `rad chat` and `rad ros chat` without --scenario (a scenario file's text).
extern const char* const kChatSession;

// The scenario file's trial set, or the built-in session (kChatSession) when `file` is empty.
// @throws ConfigError.
scenarios::TrialSet SessionSet(const std::string& file, const std::string& builtin_name);
// The set's trial `id` (the first when empty), in `posture` when one is given; nullopt, with the
// reason on stderr, when the set has no such trial.
std::optional<scenarios::TrialSpec> PickTrial(const scenarios::TrialSet& set, const std::string& id,
                                              const std::string& posture);

// True while the robot waits for the person (a script's next line goes in then).
bool WaitsForPerson(ControllerState s);

// The session's words on the console: events, the conversation, what the chatbot understood.
class ConsoleHooks final : public runner::SessionHooks {
 public:
  // `echo_person`: also print the person's lines (a terminal shows them as typed).
  ConsoleHooks(Console* out, const runner::Session* session, bool echo_person)
      : out_(out), session_(session), echo_person_(echo_person) {}
  void OnEvent(const Event& e) override;
  void AfterEvent(const Event& e) override;
  void OnChat(const scenarios::ChatLine& line) override;
  void OnTurn(const dialogue::Turn& turn) override;
  void OnTimeLimit(double time_s) override;
  void OnUnheard(double time_s, const std::string& text, double silent_until_s) override;

 private:
  Console* out_;
  const runner::Session* session_;
  bool echo_person_;
};

// The person's hands on the fabric while the robot waits for them to free it: follows the
// controller's state into the simulator; true when they have just started.
class HelpingHands {
 public:
  bool Update(ControllerState state, sim::SimBackend& sim) {
    const bool assisting = state == ControllerState::kSnagAssisting;
    if (assisting == helping_) return false;
    helping_ = assisting;
    sim.SetPersonHelping(helping_);
    return helping_;
  }
  [[nodiscard]] bool helping() const { return helping_; }

 private:
  bool helping_ = false;
};

}  // namespace rad::app
