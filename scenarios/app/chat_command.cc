// rad chat: a dressing session in the simulator while a person types to the chatbot.
//
// On a terminal the simulation is paced by the wall clock (1 kHz control, advanced in 10 ms
// chunks) and the person types at a prompt that survives the robot's messages. With stdin not a
// terminal, the lines are a script: each is sent when the robot next waits for an answer (after a
// 1 s reaction time), or at a given time with "@SECONDS text"; the run is not paced unless
// --realtime. The end of input asks for a safe abort.
#include <poll.h>
#include <termios.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "commands.h"
#include "rad/controller/dressing_controller.h"
#include "rad/controller/event_text.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/text.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/writers.h"
#include "rad/sim/sim_backend.h"

namespace rad::app {
namespace {

namespace fs = std::filesystem;

// The session used without --scenario: a light snag on the forearm that slips free, and one at
// the elbow that the person frees by hand when asked.
constexpr const char* kDefaultSession = R"(set: chat
description: "An interactive session: a light snag on the forearm, a severe one near the elbow"
defaults:
  mode: human
  time_limit_s: 1800
  phrases:
    start: "could you help me with my jacket"
    garment_ready: "it's in"
    snag_assist: "I'll free it"
    snag_fixed: "done, carry on"
trials:
  - id: session
    seed: 1
    snags:
      - {at: {path_fraction: 0.2}, kind: fabric_caught, anchor: limb, stiffness_n_per_m: 350, slack_m: 0.01, breakaway_n: 20.0}
      - {at: {path_fraction: 0.52}, kind: fabric_caught, anchor: robot, stiffness_n_per_m: 1300, slack_m: 0.005, release: person, response: assist, fixing_time_s: 4}
)";

constexpr double kChunkS = 0.01;          // simulated time advanced between clock checks [s]
constexpr double kScriptReactionS = 1.0;  // script mode: from a question to the next line [s]
constexpr double kSampleS = 0.01;         // time-series sampling for --out [s]
constexpr double kAbortGraceS = 60.0;     // after the time limit: time for the abort [s]
constexpr const char* kPrompt = "you> ";

std::atomic<int> g_interrupts{0};
extern "C" void OnInterrupt(int /*signal*/) { g_interrupts.fetch_add(1); }

struct ChatArgs {
  std::string posture;
  std::string scenario;
  std::string trial;
  std::string out;
  bool realtime = false;
};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

std::string Lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

// What the robot is doing, in the words shown to the person; empty for states not worth a line.
std::string Describe(ControllerState s, int target_waypoint) {
  switch (s) {
    case ControllerState::kIdle:
      return "waiting at home";
    case ControllerState::kAwaitGarment:
      return "gripper open, waiting for the jacket";
    case ControllerState::kGrasping:
      return "closing the gripper on the jacket";
    case ControllerState::kAligning:
      return "moving to your hand";
    case ControllerState::kDressing:
      return std::string("pulling the sleeve toward ") + WaypointForPerson(target_waypoint);
    case ControllerState::kWaypointPause:
      return "";
    case ControllerState::kUserPaused:
      return "paused, holding still";
    case ControllerState::kSnagHold:
      return "stopped: the sleeve is caught";
    case ControllerState::kSnagPrompt:
      return "arm soft (compliant), waiting for your answer";
    case ControllerState::kSnagAssisting:
      return "arm soft while you free the fabric";
    case ControllerState::kSnagFollowUp:
      return "waiting for your choice";
    case ControllerState::kRecoveryCompliance:
      return "easing off the tension";
    case ControllerState::kRetracting:
      return "backing off along your arm";
    case ControllerState::kReapproaching:
      return "trying again on a slightly raised path";
    case ControllerState::kPainPrompt:
      return "stopped because it hurts, waiting for your answer";
    case ControllerState::kSpeedCheck:
      return "checking the new speed with you";
    case ControllerState::kFinishing:
      return "dressing done: letting go of the jacket";
    case ControllerState::kAbortOpening:
      return "aborting: opening the gripper";
    case ControllerState::kAbortSafe:
      return "aborting: moving away to the safe pose";
    case ControllerState::kAbortHome:
      return "going home";
    case ControllerState::kCompleted:
      return "finished: at home";
    case ControllerState::kAborted:
      return "stopped: at home";
    case ControllerState::kEmergencyStopped:
      return "halted by the emergency stop";
  }
  return "";
}

// What the person might type after each question.
const char* Hint(PromptKind p) {
  switch (p) {
    case PromptKind::kPlaceGarment:
      return "\"it's in the gripper\" once the jacket is in";
    case PromptKind::kSnagAssistOrAbort:
      return "\"I'll free it\" to help, or \"abort\"";
    case PromptKind::kSnagFollowUp:
      return "\"abort\", or \"try it yourself\"";
    case PromptKind::kPainGentlerOrAbort:
      return "\"be gentler\", or \"abort\"";
    case PromptKind::kSpeedCheck:
      return "\"that's fine\", \"slower please\", or \"stop\"";
    case PromptKind::kPaused:
      return "\"go on\" when you are ready";
  }
  return "";
}

// True while the robot waits for the person (a script's next line goes in then).
bool WaitsForPerson(ControllerState s) {
  switch (s) {
    case ControllerState::kIdle:
    case ControllerState::kAwaitGarment:
    case ControllerState::kUserPaused:
    case ControllerState::kSnagPrompt:
    case ControllerState::kSnagAssisting:
    case ControllerState::kSnagFollowUp:
    case ControllerState::kPainPrompt:
    case ControllerState::kSpeedCheck:
      return true;
    default:
      return false;
  }
}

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

void PrintHelp(Console& out, const scenarios::TrialSpec& trial) {
  out.Text("  Talk to the robot in plain words; it understands, for example:");
  out.Text("    \"could you help me with my jacket\"   start");
  out.Text("    \"it's in the gripper\"                the jacket is in its gripper");
  out.Text("    \"I'll free it\" / \"it's free now\"     help with a caught sleeve, then say so");
  out.Text("    \"that hurts\", \"be gentler\"           pain: it stops, then slows down");
  out.Text("    \"hold on\" / \"go on\"                  pause and resume");
  out.Text("    \"abort\", \"stop\"                      end the dressing safely");
  out.Text("  Commands: help, status, quit (ends safely with an abort). Ctrl-D: the same as quit;");
  out.Text("  Ctrl-C once: abort, twice: emergency stop.");
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "  A snag or pain question left unanswered for %.0f s makes the robot abort; a "
                "pause nobody ends, after %.0f s.",
                trial.controller.snag.reply_timeout_s, trial.controller.motion.pause_timeout_s);
  out.Text(buf);
}

int RunChat(const ChatArgs& args) {
  const bool interactive = isatty(0) != 0;
  const bool paced = interactive || args.realtime;
  scenarios::TrialSet set = args.scenario.empty()
                                ? scenarios::ParseTrialSet(kDefaultSession, "rad chat session")
                                : scenarios::LoadTrialSet(args.scenario);
  const scenarios::TrialSpec* chosen = &set.trials.front();
  if (!args.trial.empty()) {
    chosen = nullptr;
    for (const auto& t : set.trials) {
      if (t.id == args.trial) chosen = &t;
    }
    if (chosen == nullptr) {
      std::cerr << "rad: no trial '" << args.trial << "' in " << set.source_file << "\n";
      return 2;
    }
  }
  scenarios::TrialSpec trial = *chosen;
  if (!args.posture.empty()) trial.participant.posture = args.posture;

  // Script mode reads everything first; a line "@SECONDS text" is sent at that time.
  struct ScriptLine {
    double at_s = -1.0;  // < 0: when the robot next waits for an answer
    std::string text;
  };
  std::deque<ScriptLine> script;
  if (!interactive) {
    std::string line;
    while (std::getline(std::cin, line)) {
      line = Trim(line);
      if (line.empty() || line[0] == '#') continue;
      ScriptLine s;
      if (line[0] == '@') {
        std::istringstream in(line.substr(1));
        if (!(in >> s.at_s) || s.at_s < 0.0) {
          std::cerr << "rad: stdin: '" << line << "': expected @SECONDS text\n";
          return 2;
        }
        std::getline(in, s.text);
        s.text = Trim(s.text);
      } else {
        s.text = line;
      }
      script.push_back(std::move(s));
    }
  }

  const auto models = runner::SharedModels::Load(RAD_MODELS_DIR);
  sim::SimBackend sim(runner::BuildSimConfig(set, trial, RAD_MODELS_DIR));
  sim.Configure();
  sim.Start();
  DressingController controller(trial.controller, models->kinematics);
  RequestQueue queue;
  dialogue::DialogueManager chat(models->classifier, models->dialogue.domain, &queue);

  Console out(interactive);
  out.Text("");
  out.Text("rad chat: a robot helps you into a jacket (simulated Panda, posture " +
               trial.participant.posture + ", " + std::string(scenarios::ToString(trial.mode)) +
               " mode)",
           Console::Style::kBanner);
  out.Text(std::string("  ") + (paced ? "Real time" : "As fast as it goes") + "; " +
           std::to_string(trial.snags.size()) + " snag(s) are scheduled along your arm (" +
           (args.scenario.empty() ? "the built-in session" : set.source_file + " " + trial.id) +
           ").");
  PrintHelp(out, trial);
  out.Text("  Start with something like: \"could you help me with my jacket\"");
  out.Text("");

  std::signal(SIGINT, OnInterrupt);
  scenarios::TrialRecord record;
  ArmState state;
  sim.Read(&state);
  controller.Reset(state);

  const int num_snags = sim.SnagCount();
  std::vector<bool> was_active(num_snags, false);
  std::deque<std::string> typed;
  bool input_open = true;
  bool quitting = false;  // an abort was asked for by quit, Ctrl-D or Ctrl-C
  int interrupts_seen = 0;
  bool helping = false;
  double waiting_since = 0.0;  // script mode: when the robot started waiting [s]
  ControllerState last_state = ControllerState::kIdle;
  double next_sample = 0.0;
  bool limit_hit = false;
  const double t_start = state.time_s;
  const auto wall_start = std::chrono::steady_clock::now();

  auto robot_says = [&](double t, const std::vector<std::string>& lines) {
    for (const auto& l : lines) {
      record.chat.push_back({t, "robot", l});
      out.Line(t, Console::Style::kRobot, "robot:", l);
    }
  };
  auto ask_abort = [&](double t, const std::string& why) {
    if (quitting || IsTerminal(controller.telemetry().state)) return;
    quitting = true;
    out.Line(t, Console::Style::kNote, "", why + ": asking the robot to abort safely");
    queue.Push(Request::kAbort);
  };
  auto handle_text = [&](double t, const std::string& raw) {
    const std::string text = Trim(raw);
    if (text.empty()) return;
    // Too long, not UTF-8 or with control characters: refused on its own, the session goes on.
    if (const std::string why = dialogue::CheckUserText(text); !why.empty()) {
      out.Line(t, Console::Style::kWarn, "", "that line was not sent to the robot: " + why);
      return;
    }
    const std::string cmd = Lower(text);
    if (cmd == "help" || cmd == "?") {
      PrintHelp(out, trial);
      return;
    }
    if (cmd == "quit" || cmd == "exit" || cmd == "bye") {
      ask_abort(t, "quit");
      return;
    }
    const auto& tm = controller.telemetry();
    if (cmd == "status") {
      char buf[200];
      std::snprintf(buf, sizeof buf,
                    "%s; force %.1f N, speed %.3f m/s at %.0f%% of the dressing speed, %.0f%% "
                    "along the arm",
                    std::string(ToString(tm.state)).c_str(), tm.force_n, tm.ee_speed_mps,
                    100.0 * tm.speed_factor, 100.0 * std::clamp(sim.PathProgress(), 0.0, 1.0));
      out.Line(t, Console::Style::kNote, "", buf);
      return;
    }
    if (!interactive) out.Line(t, Console::Style::kPerson, "you:", text);
    record.chat.push_back({t, "participant", text});
    const dialogue::Turn turn = chat.OnUserText(t, text);
    char understood[160];
    std::snprintf(understood, sizeof understood, "(understood: %s, %.2f%s%s)", turn.intent.c_str(),
                  turn.confidence, turn.request ? " -> " : "",
                  turn.request ? std::string(dialogue::RequestName(*turn.request)).c_str() : "");
    out.Line(t, Console::Style::kNote, "", understood);
    if (!turn.reply.empty()) robot_says(t, {turn.reply});
  };

  const EventTextContext text_context{trial.controller.force.potential_snag_n,
                                      trial.controller.force.hazardous_n};
  bool finished = false;
  int tick = 0;
  while (!finished) {
    sim.Read(&state);
    const double t = state.time_s;
    const bool chunk_start = tick % std::max(1L, std::lround(kChunkS / sim.ControlPeriod())) == 0;
    ++tick;

    // The world's side of the snags, as in a replay: light snags slip free at their breakaway.
    for (int i = 0; i < num_snags; ++i) {
      const sim::SnagStatus& st = sim.Snag(i);
      if (!st.active && was_active[i] && helping) {
        out.Line(t, Console::Style::kNote, "",
                 "(the fabric is free now: tell the robot, e.g. \"it's free, carry on\")");
      }
      was_active[i] = st.active;
      const double breakaway = trial.snags[i].breakaway_n;
      if (st.active && breakaway > 0.0 && st.tension_n >= breakaway) sim.ReleaseSnag(i);
    }

    if (chunk_start) {
      if (paced) {  // keep simulated time at the wall clock's
        std::this_thread::sleep_until(
            wall_start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                             std::chrono::duration<double>(t - t_start)));
      }
      const int interrupts = g_interrupts.load();
      if (interrupts > interrupts_seen) {
        interrupts_seen = interrupts;
        if (interrupts >= 2) {
          out.Line(t, Console::Style::kWarn, "", "Ctrl-C again: EMERGENCY STOP");
          sim.PressEmergencyStop();
        } else {
          ask_abort(t, "Ctrl-C (again for the emergency stop)");
        }
      }
      if (interactive && input_open) {
        input_open = out.Poll(&typed);
        while (!typed.empty()) {
          handle_text(t, typed.front());
          typed.pop_front();
        }
        if (!input_open) ask_abort(t, "end of input (Ctrl-D)");
      }
    }
    if (!interactive) {
      const auto& tm = controller.telemetry();
      bool any_active = false;
      for (int i = 0; i < num_snags; ++i) any_active = any_active || sim.Snag(i).active;
      // A person who is freeing the fabric says so once it is free.
      const bool ready = WaitsForPerson(tm.state) && t - waiting_since >= kScriptReactionS &&
                         !(tm.state == ControllerState::kSnagAssisting && any_active);
      // A timed line once its time has come; an untimed one when the robot waits for the person.
      const bool due =
          !script.empty() && (script.front().at_s >= 0.0 ? t >= script.front().at_s : ready);
      if (due) {
        handle_text(t, script.front().text);
        script.pop_front();
        waiting_since = t;
      } else if (ready && script.empty() && !IsTerminal(tm.state)) {
        ask_abort(t, "end of input");
      }
    }

    const PersonPose pose = sim.pose_source().Latest(t);
    const ArmCommand command = controller.Tick(state, pose, &queue);
    const auto& tm = controller.telemetry();
    for (const Event& e : controller.events()) {
      record.events.push_back(e);
      if (const auto* p = e.As<ev::StateChanged>()) {
        const std::string what = Describe(p->state, tm.target_waypoint);
        if (!what.empty()) out.Line(e.time_s, Console::Style::kNote, "", "· " + what);
      } else if (const std::string line = FormatEventForPerson(e, text_context); !line.empty()) {
        out.Line(e.time_s, IsWarning(e) ? Console::Style::kWarn : Console::Style::kNote, "", line);
      }
      robot_says(e.time_s, chat.OnEvent(e));
      if (const auto* p = e.As<ev::PromptRequested>()) {
        out.Line(e.time_s, Console::Style::kNote, "",
                 std::string("(you could say: ") + Hint(p->prompt) + ")");
      }
    }
    controller.ClearEvents();
    if (tm.state != last_state) {
      waiting_since = t;
      last_state = tm.state;
    }

    // The person's hands work on the fabric while the robot waits for them.
    const bool assisting = tm.state == ControllerState::kSnagAssisting;
    if (assisting != helping) {
      helping = assisting;
      sim.SetPersonHelping(helping);
      if (helping) {
        out.Line(t, Console::Style::kNote, "",
                 "(you start working the fabric loose: it takes a few seconds)");
      }
    }
    if (!args.out.empty() && t + 1e-9 >= next_sample) {
      record.samples.push_back(runner::Sample(state, tm, sim));
      next_sample += kSampleS;
    }
    if (chunk_start) out.Refresh();

    if (command.motion_finished) break;
    if (!limit_hit && t >= trial.time_limit_s) {
      limit_hit = true;
      out.Line(t, Console::Style::kWarn, "", "the session's time limit is reached");
      queue.Push(Request::kAbort);
    }
    if (limit_hit && t >= trial.time_limit_s + kAbortGraceS) queue.Push(Request::kEmergencyStop);
    if (sim.Write(command) == BackendStatus::kFault) {
      throw std::runtime_error("simulator fault: " + sim.LastError());
    }
  }
  sim.Stop();
  std::signal(SIGINT, SIG_DFL);
  out.Restore();

  const auto summary =
      scenarios::SummarizeTrial(trial.id, trial.mode, record.events, record.samples);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "session over: %s after %.1f s (%d snag(s), %d above the hazardous line, "
                "%zu lines typed)",
                summary.outcome.c_str(), state.time_s, summary.snags, summary.escalated_snags,
                static_cast<std::size_t>(std::count_if(
                    record.chat.begin(), record.chat.end(),
                    [](const scenarios::ChatLine& c) { return c.speaker == "participant"; })));
  out.Text(buf, Console::Style::kBanner);
  if (!args.out.empty()) {
    scenarios::WriteTrialOutputs(args.out, set, trial, record);
    const fs::path dir = fs::path(args.out) / set.name / trial.id;
    out.Text("logged in " + dir.string() + "/ (plot it: scripts/plot_trial.py " + dir.string() +
             ")");
  }
  out.Flush();
  return 0;
}

}  // namespace

void AddChatCommands(CLI::App& app, Handler* handler) {
  auto args = std::make_shared<ChatArgs>();
  CLI::App* cmd = app.add_subcommand(
      "chat", "Talk to the robot while it dresses a simulated person, in real time");
  cmd->add_option("--posture", args->posture,
                  "The person's posture (models/person/postures.yaml), e.g. elbow_flexion");
  cmd->add_option("--scenario", args->scenario, "Take the snags and settings from this scenario")
      ->check(CLI::ExistingFile);
  cmd->add_option("--trial", args->trial, "The scenario's trial to use (default: the first)");
  cmd->add_option("--out", args->out, "Log the session as a trial into OUT/SET/TRIAL/");
  cmd->add_flag("--realtime", args->realtime,
                "Pace the simulation by the clock even when stdin is not a terminal");
  cmd->callback([args, handler] { *handler = [args] { return RunChat(*args); }; });
}

}  // namespace rad::app
