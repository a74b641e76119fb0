// rad chat: a dressing session in the simulator while a person types to the chatbot.
//
// On a terminal the simulation is paced by the wall clock (1 kHz control, advanced in 10 ms
// chunks) and the person types at a prompt that survives the robot's messages. With stdin not a
// terminal, the lines are a script: each is sent when the robot next waits for an answer (after a
// 1 s reaction time), or at a given time with "@SECONDS text"; the run is not paced unless
// --realtime. The end of input asks for a safe abort.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "chat_console.h"
#include "commands.h"
#include "data_paths.h"
#include "live_pacing.h"
#include "rad/controller/dressing_controller.h"
#include "rad/dialogue/dialogue_manager.h"
#include "rad/dialogue/text.h"
#include "rad/runner/session.h"
#include "rad/runner/trial_runner.h"
#include "rad/scenarios/metrics.h"
#include "rad/scenarios/scenario.h"
#include "rad/scenarios/writers.h"
#include "rad/sim/sim_backend.h"
#if defined(RAD_WITH_SPEECH)
#include "rad/speech/recognizer.h"
#include "rad/speech/stream.h"
#include "rad/speech/wav.h"
#endif

namespace rad::app {
namespace {

namespace fs = std::filesystem;

constexpr double kScriptReactionS = 1.0;  // script mode: from a question to the next line [s]
constexpr double kSampleS = 0.01;         // time-series sampling for --out [s]

std::atomic<int> g_interrupts{0};
extern "C" void OnInterrupt(int /*signal*/) { g_interrupts.fetch_add(1); }

struct ChatArgs {
  std::string posture;
  std::string scenario;
  std::string trial;
  std::string out;
  bool realtime = false;
  bool voice = false;   // each line names a WAV recording of what the person says
  std::string speaker;  // --voice: a speaker's adapted model (rad asr adapt)
  std::string listen;   // a continuous audio stream the person speaks into ("-": stdin)
};

std::string Trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r\n") - b + 1);
}

// The person at the console: what they typed, handed to the session when it asks.
class ConsolePerson final : public runner::Person {
 public:
  void Send(const std::string& text) { lines_.push_back(text); }
  std::vector<scenarios::ParticipantAction> Poll(double time_s) override {
    std::vector<scenarios::ParticipantAction> out;
    for (std::string& text : lines_) {
      scenarios::ParticipantAction a;
      a.time_s = time_s;
      a.kind = scenarios::ParticipantAction::Kind::kSay;
      a.text = std::move(text);
      out.push_back(std::move(a));
    }
    lines_.clear();
    return out;
  }

 private:
  std::vector<std::string> lines_;
};

int RunChat(const ChatArgs& args) {
  const bool interactive = isatty(0) != 0;
  if (args.listen == "-" && interactive) {
    std::cerr << "rad chat: --listen - reads audio from stdin, which is a terminal here: pipe it "
                 "in (sox -d -t raw -r 16000 -c 1 -b 16 -e signed-integer - | rad chat --listen "
                 "-)\n";
    return 2;
  }
  const bool paced = interactive || args.realtime;
  const scenarios::TrialSet set = SessionSet(args.scenario, "rad chat session");
  const std::optional<scenarios::TrialSpec> picked = PickTrial(set, args.trial, args.posture);
  if (!picked) return 2;
  const scenarios::TrialSpec& trial = *picked;

  // Script mode reads everything first; a line "@SECONDS text" is sent at that time.
  struct ScriptLine {
    double at_s = -1.0;  // < 0: when the robot next waits for an answer
    std::string text;
  };
  std::deque<ScriptLine> script;
  if (!interactive && args.listen != "-") {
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

  const auto models = runner::SharedModels::Load(Data().models);
#if defined(RAD_WITH_SPEECH)
  std::unique_ptr<speech::Recognizer> asr;
  if (args.voice || !args.listen.empty()) {
    speech::RecognizerOptions ro;
    ro.speaker = args.speaker;
    asr = std::make_unique<speech::Recognizer>(models->dialogue.nlu, ro);
  }
#else
  if (args.voice || !args.listen.empty()) {
    std::cerr << "rad chat: --voice needs a build with PocketSphinx (libpocketsphinx-dev, "
                 "pocketsphinx-en-us)\n";
    return 2;
  }
#endif
  runner::RunOptions options;
  options.models_dir = Data().models;
  options.out_dir = args.out;
  options.sample_period_s = kSampleS;
  options.abort_grace_s = kAbortGraceS;
  auto console_person = std::make_unique<ConsolePerson>();
  ConsolePerson* person = console_person.get();
  runner::Session session(set, trial, *models, options, std::move(console_person));
  sim::SimBackend& sim = session.sim();
  const DressingController& controller = session.controller();

  Console out(interactive);
  ConsoleHooks hooks(&out, &session, !interactive);
  session.set_hooks(&hooks);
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
  const ArmState first = session.Begin();

  const int num_snags = sim.SnagCount();
  std::vector<bool> was_active(num_snags, false);
  std::deque<std::string> typed;
  bool input_open = true;
  bool quitting = false;  // an abort was asked for by quit, Ctrl-D or Ctrl-C
  int interrupts_seen = 0;
  HelpingHands hands;
  double waiting_since = 0.0;  // script mode: when the robot started waiting [s]
  ControllerState last_state = ControllerState::kIdle;
  const double t_start = first.time_s;
  const auto wall_start = std::chrono::steady_clock::now();

  auto ask_abort = [&](double t, const std::string& why) {
    if (quitting || IsTerminal(controller.telemetry().state)) return;
    quitting = true;
    out.Line(t, Console::Style::kNote, "", why + ": asking the robot to abort safely");
    session.requests().Push(Request::kAbort);
  };
#if defined(RAD_WITH_SPEECH)
  // A spoken message: transcribed, shown, and handed to the chatbot as heard.
  auto hear = [&](double t, const speech::Audio& audio, const std::string& name) {
    const speech::Transcript heard = asr->Transcribe(audio);
    const std::string said = speech::ForChatbot(heard, models->classifier);
    if (said.empty()) {  // silence: nothing is said, nothing changes
      out.Line(t, Console::Style::kNote, "", name + ": nothing heard");
      return;
    }
    std::string note = "heard \"" + heard.text + "\"";
    if (!heard.safety_words.empty()) note += " (safety word)";
    out.Line(t, Console::Style::kNote, "", note);
    const dialogue::Heard h{name, heard.text, heard.confidence, heard.safety_words};
    session.Say(t, said, {}, &h);
  };
  // The stream the person speaks into: its utterances are heard once the session's time reaches
  // the end of each (a file then plays at its own pace, whatever the simulation's).
  std::unique_ptr<speech::StreamListener> listener;
  if (!args.listen.empty()) {
    try {
      listener = std::make_unique<speech::StreamListener>(args.listen);
    } catch (const speech::AudioError& e) {
      std::cerr << "rad chat: " << e.what() << "\n";
      return 2;
    }
    out.Text("  Listening to " + args.listen + " (16 kHz mono 16-bit PCM).");
  }
  std::deque<speech::Segment> utterances;
  auto listen = [&](double t) {
    if (!listener) return;
    for (speech::Segment& s : listener->Take()) utterances.push_back(std::move(s));
    while (!utterances.empty() && t - t_start >= utterances.front().end_s) {
      hear(t, utterances.front().audio, utterances.front().audio.source);
      utterances.pop_front();
    }
  };
  auto listening = [&] { return listener && (!listener->ended() || !utterances.empty()); };
#else
  auto listen = [](double) {};
  auto listening = [] { return false; };
#endif
  auto handle_text = [&](double t, const std::string& raw) {
    const std::string text = Trim(raw);
    if (text.empty()) return;
    // Too long, not UTF-8 or with control characters: refused on its own, the session goes on.
    if (const std::string why = dialogue::CheckUserText(text); !why.empty()) {
      out.Line(t, Console::Style::kWarn, "", "that line was not sent to the robot: " + why);
      return;
    }
    const std::string cmd = dialogue::AsciiLower(text);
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
#if defined(RAD_WITH_SPEECH)
    if (asr && args.voice) {
      // The line names a recording: what it says goes to the chatbot, as heard.
      speech::Audio audio;
      try {
        audio = speech::ReadWav(text);
      } catch (const speech::AudioError& e) {
        out.Line(t, Console::Style::kWarn, "", std::string("not sent to the robot: ") + e.what());
        return;
      }
      hear(t, audio, text);
      return;
    }
#endif
    person->Send(text);  // the session sends it with the next period
  };

  const long chunk_ticks = std::max(1L, std::lround(kChunkS / sim.ControlPeriod()));
  for (long tick = 0;; ++tick) {
    // Between two periods: the time of the last reading, the controller as it last ticked.
    const double t = session.state().time_s;
    const bool chunk_start = tick % chunk_ticks == 0;
    for (int i = 0; i < num_snags; ++i) {
      const bool active = sim.Snag(i).active;
      if (!active && was_active[i] && hands.helping()) {
        out.Line(t, Console::Style::kNote, "",
                 "(the fabric is free now: tell the robot, e.g. \"it's free, carry on\")");
      }
      was_active[i] = active;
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
      listen(t);
      if (interactive && input_open) {
        input_open = out.Poll(&typed);
        while (!typed.empty()) {
          handle_text(t, typed.front());
          typed.pop_front();
        }
        if (!input_open) ask_abort(t, "end of input (Ctrl-D)");
      }
    }
    const auto& tm = controller.telemetry();
    if (tm.state != last_state) {
      waiting_since = t;
      last_state = tm.state;
    }
    if (!interactive) {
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
      } else if (ready && script.empty() && !listening() && !IsTerminal(tm.state)) {
        ask_abort(t, "end of input");
      }
    }
    // The person's hands work on the fabric while the robot waits for them.
    if (hands.Update(tm.state, sim)) {
      out.Line(t, Console::Style::kNote, "",
               "(you start working the fabric loose: it takes a few seconds)");
    }
    if (chunk_start) out.Refresh();
    if (!session.Step()) break;
  }
  session.End();
  std::signal(SIGINT, SIG_DFL);
  out.Restore();

  const scenarios::TrialRecord& record = session.record();
  const auto summary =
      scenarios::SummarizeTrial(trial.id, trial.mode, record.events, record.samples);
  char buf[240];
  std::snprintf(buf, sizeof buf,
                "session over: %s after %.1f s (%d snag(s), %d above the hazardous line, "
                "%zu lines typed)",
                summary.outcome.c_str(), session.state().time_s, summary.snags,
                summary.escalated_snags,
                static_cast<std::size_t>(std::count_if(
                    record.chat.begin(), record.chat.end(),
                    [](const scenarios::ChatLine& c) { return c.speaker == "participant"; })));
  out.Text(buf, Console::Style::kBanner);
  if (!args.out.empty()) {
    runner::TrialResult result;
    session.WriteOutputs(set, &result);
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
  cmd->add_flag("--voice", args->voice,
                "Speak instead of typing: each line names a WAV recording (16 kHz mono 16-bit), "
                "transcribed offline (PocketSphinx) and handed to the chatbot");
  cmd->add_option(
      "--listen", args->listen,
      "Speak into a continuous stream instead: 16 kHz mono 16-bit PCM, raw or WAV, from "
      "a file, a FIFO or - (stdin), e.g. sox -d -t raw -r 16000 -c 1 -b 16 -e "
      "signed-integer - | rad chat --listen -; cut into utterances, each heard as it "
      "ends");
  cmd->add_option("--speaker", args->speaker,
                  "With --voice or --listen: the speaker's adapted model (rad asr adapt's folder)")
      ->check(CLI::ExistingDirectory);
  cmd->callback([args, handler] { *handler = [args] { return RunChat(*args); }; });
}

}  // namespace rad::app
