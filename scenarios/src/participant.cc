#include "rad/scenarios/participant.h"

#include <algorithm>
#include <cctype>
#include <string>

#include "rad/scenarios/writers.h"

namespace rad::scenarios {
namespace {

// splitmix64: a small, portable generator, so replays match on every standard library.
std::uint64_t Next(std::uint64_t* state) {
  std::uint64_t z = (*state += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

bool IsReply(const ParticipantAction& a) {
  return a.kind == ParticipantAction::Kind::kSay && a.situation != "pain";
}

}  // namespace

SimulatedParticipant::SimulatedParticipant(const TrialSpec& trial)
    : trial_(trial),
      rng_state_(trial.seed ^ 0x5CE7A210D0C0FFEEull),
      snag_handled_(trial.snags.size(), false),
      handed_over_(trial.snags.size(), false),
      pain_done_(trial.pain.size(), false) {}

double SimulatedParticipant::Uniform() {
  return static_cast<double>(Next(&rng_state_) >> 11) * (1.0 / 9007199254740992.0);
}

std::string SimulatedParticipant::Type(const std::string& situation) {
  const auto it = trial_.phrases.find(situation);
  if (it == trial_.phrases.end() || it->second.empty()) return situation;
  const auto& alternatives = it->second;
  std::string text = alternatives[std::min(
      alternatives.size() - 1, static_cast<std::size_t>(Uniform() * alternatives.size()))];
  const double p = trial_.participant.typo_probability;
  if (p <= 0.0 || IsAudioPhrase(text)) return text;  // a recording has no typos
  // Per word, with probability p, two neighbouring letters trade places.
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find(' ', start);
    if (end == std::string::npos) end = text.size();
    if (end - start >= 2 && Uniform() < p) {
      const std::size_t k = start + static_cast<std::size_t>(Uniform() * (end - start - 1));
      std::swap(text[k], text[k + 1]);
    }
    start = end + 1;
  }
  return text;
}

void SimulatedParticipant::Schedule(ParticipantAction a) {
  // After every action at the same time: equal times keep the order they were decided in.
  const auto at =
      std::upper_bound(pending_.begin(), pending_.end(), a.time_s,
                       [](double t, const ParticipantAction& x) { return t < x.time_s; });
  pending_.insert(at, std::move(a));
}

double SimulatedParticipant::Say(double at_s, const std::string& situation, bool after_reaction) {
  ParticipantAction a;
  a.kind = ParticipantAction::Kind::kSay;
  a.situation = situation;
  a.text = Type(situation);
  const auto& p = trial_.participant;
  // A recording is said, not typed: it goes once the person has reacted.
  const double typing_s =
      IsAudioPhrase(a.text) ? 0.0 : static_cast<double>(a.text.size()) / p.typing_speed_cps;
  a.time_s = at_s + (after_reaction ? p.reaction_delay_s : 0.0) + typing_s;
  const double sent_s = a.time_s;
  Schedule(std::move(a));
  return sent_s;
}

void SimulatedParticipant::DropReplies() {
  pending_.erase(std::remove_if(pending_.begin(), pending_.end(), IsReply), pending_.end());
}

void SimulatedParticipant::Start(double time_s) { Say(time_s, "start", true); }

void SimulatedParticipant::SetHoldingSnag(double time_s, int index) {
  if (index == holding_snag_) return;
  holding_snag_ = index;
  if (index >= 0 && index < static_cast<int>(trial_.snags.size())) last_holding_snag_ = index;
  if (finished_ || index < 0 || index >= static_cast<int>(trial_.snags.size())) return;
  const SnagSpec& s = trial_.snags[index];
  if (!AsksAboutSnags(trial_.mode) && s.release == ReleaseRule::kPerson && !snag_handled_[index]) {
    snag_handled_[index] = true;
    ParticipantAction a;
    a.kind = ParticipantAction::Kind::kFreeSnag;
    a.snag = index;
    a.time_s =
        time_s + (s.fixing_time_s >= 0.0 ? s.fixing_time_s : trial_.participant.fixing_time_s);
    Schedule(a);
  }
}

int SimulatedParticipant::SnagForPrompt() {
  if (holding_snag_ >= 0 && holding_snag_ < static_cast<int>(trial_.snags.size())) {
    return holding_snag_;
  }
  // Nothing holds now, but something did: the snag that escalated slipped free (a light one) as
  // the prompt came. The participant sees to that one, never to a snag that has not caught yet.
  if (last_holding_snag_ >= 0) return last_holding_snag_;
  // Without any report from the world: the next severe snag not yet handled.
  const double hazardous = trial_.controller.force.hazardous_n;
  for (std::size_t i = 0; i < trial_.snags.size(); ++i) {
    const SnagSpec& s = trial_.snags[i];
    const bool light = s.breakaway_n > 0.0 && s.breakaway_n < hazardous;
    if (!snag_handled_[i] && !light) return static_cast<int>(i);
  }
  return -1;
}

void SimulatedParticipant::OnPrompt(double t, PromptKind kind) {
  switch (kind) {
    case PromptKind::kPlaceGarment:
      DropReplies();
      Say(t, "garment_ready", true);
      break;
    case PromptKind::kSnagAssistOrAbort: {
      DropReplies();
      current_snag_ = SnagForPrompt();
      if (current_snag_ >= 0) snag_handled_[current_snag_] = true;
      if (current_snag_ < 0) {
        // Nothing scheduled holds it: the sleeve caught on the arm. Where it holds is where it
        // presses hardest.
        const auto most = std::max_element(last_felt_n_.begin(), last_felt_n_.end());
        caught_region_ = *most > 0.0 ? static_cast<int>(most - last_felt_n_.begin()) : -1;
        Say(t, freeing_tries_ >= kFreeingTries ? "abort" : "snag_assist", true);
        break;
      }
      const SnagResponse r =
          current_snag_ >= 0 ? trial_.snags[current_snag_].response : SnagResponse::kAssist;
      // Asked again about a snag neither they nor the robot could free: they end the task.
      const bool again = current_snag_ >= 0 && handed_over_[current_snag_];
      Say(t, r == SnagResponse::kAbort || again ? "abort" : "snag_assist", true);
      break;
    }
    case PromptKind::kSnagFollowUp: {
      DropReplies();
      const SnagResponse r = current_snag_ >= 0 ? trial_.snags[current_snag_].response
                                                : SnagResponse::kAssistThenAbort;
      if (r == SnagResponse::kAssistThenAutonomous && current_snag_ >= 0) {
        handed_over_[current_snag_] = true;
      }
      Say(t, r == SnagResponse::kAssistThenAutonomous ? "try_autonomous" : "abort", true);
      break;
    }
    case PromptKind::kPainGentlerOrAbort:
    case PromptKind::kSpeedCheck:
      DropReplies();
      ReplyToPainPrompt(t, kind);
      break;
    case PromptKind::kPaused:
      DropReplies();
      Say(t, "resume", true);
      break;
  }
}

void SimulatedParticipant::ReplyToPainPrompt(double t, PromptKind kind) {
  if (current_pain_ == kFeltPain) {
    // Asked straight after complaining, or held at a slower speed and it still hurts: gentler.
    // Otherwise they try the new speed; the next report needs a new dwell after this reply.
    if (kind == PromptKind::kPainGentlerOrAbort || hurts_now_) {
      felt_quiet_until_s_ = Say(t, "more_gentle", true);
      return;
    }
    felt_quiet_until_s_ = Say(t, "speed_ok", true);
    uncomfortable_since_s_ = -1.0;
    last_hurt_s_ = -1.0;
    current_pain_ = -1;
    return;
  }
  if (current_pain_ < 0) {
    Say(t, "speed_ok", true);  // asked without having complained: the speed is fine
    return;
  }
  const PainSpec& p = trial_.pain[current_pain_];
  if (gentler_left_ > 0) {
    --gentler_left_;
    Say(t, "more_gentle", true);
    return;
  }
  switch (p.finally) {
    case PainFinally::kUntilMinimum:
      Say(t, "more_gentle", true);
      return;
    case PainFinally::kSpeedOk:
      Say(t, "speed_ok", true);
      break;
    case PainFinally::kAbort:
      Say(t, "abort", true);
      break;
  }
  current_pain_ = -1;  // this report has run its course
}

void SimulatedParticipant::OnEvent(const Event& e) {
  if (finished_) return;
  const double t = e.time_s;
  switch (e.type()) {
    case EventType::kPromptRequested:
      OnPrompt(t, e.As<ev::PromptRequested>()->prompt);
      break;
    case EventType::kRequestReceived: {
      const auto& p = *e.As<ev::RequestReceived>();
      if (!p.acted && p.request == Request::kReportPain && current_pain_ == kFeltPain) {
        // Not taken up where the robot is (a snag prompt, or a strategy without the pain
        // strategy): the exchange is over. If it still hurts, they say so again once they have
        // taken in that nothing changed (the reaction delay; a new dwell runs meanwhile).
        current_pain_ = -1;
        uncomfortable_since_s_ = -1.0;
        felt_quiet_until_s_ =
            std::max(felt_quiet_until_s_, t + trial_.participant.reaction_delay_s);
        break;
      }
      if (!p.acted || p.request != Request::kSnagAssist) break;
      if (current_snag_ < 0) {
        // The robot yields: the participant moves the caught part, then says it is done.
        ++freeing_tries_;
        const double fixing = trial_.participant.fixing_time_s;
        ParticipantAction move;
        move.kind = ParticipantAction::Kind::kMoveArm;
        move.time_s = t;
        move.region = caught_region_ >= 0 ? caught_region_ : RegionIndex(BodyRegion::kHand);
        move.fraction = trial_.participant.freeing_fraction;
        move.duration_s = fixing;
        Schedule(move);
        Say(t + fixing, "snag_fixed", false);
        break;
      }
      // The robot yields: the participant works on the fabric.
      const SnagSpec& s = trial_.snags[current_snag_];
      const double fixing =
          s.fixing_time_s >= 0.0 ? s.fixing_time_s : trial_.participant.fixing_time_s;
      if (s.response == SnagResponse::kAssist) {
        ParticipantAction free;
        free.kind = ParticipantAction::Kind::kFreeSnag;
        free.snag = current_snag_;
        free.time_s = t + fixing;
        Schedule(free);
        Say(t + fixing, "snag_fixed", false);
      } else if (s.response == SnagResponse::kAssistThenAbort ||
                 s.response == SnagResponse::kAssistThenAutonomous) {
        Say(t + s.give_up_after_s, "cannot_resolve", false);
      }
      break;
    }
    case EventType::kWaypointReached:
      for (std::size_t i = 0; i < trial_.pain.size(); ++i) {
        if (!pain_done_[i] && trial_.pain[i].at_waypoint == e.As<ev::WaypointReached>()->waypoint) {
          pain_done_[i] = true;
          current_pain_ = static_cast<int>(i);
          gentler_left_ = trial_.pain[i].gentler_requests;
          Say(t + kPainSendDelayS, "pain", false);
          break;
        }
      }
      break;
    case EventType::kAbortStarted:
      pending_.clear();
      break;
    case EventType::kStateChanged:
      if (IsTerminal(e.As<ev::StateChanged>()->state)) {
        finished_ = true;
        pending_.clear();
      }
      break;
    default:
      break;
  }
}

void SimulatedParticipant::OnProgress(double time_s, double path_share) {
  if (finished_) return;
  for (std::size_t i = 0; i < trial_.pain.size(); ++i) {
    const PainSpec& p = trial_.pain[i];
    if (pain_done_[i] || p.at_waypoint >= 0) continue;
    const double at = p.where.PathShare(segment_lengths_m_);
    if (path_share >= at && last_progress_ < at + 1e-12) {
      pain_done_[i] = true;
      current_pain_ = static_cast<int>(i);
      gentler_left_ = p.gentler_requests;
      Say(time_s + kPainSendDelayS, "pain", false);
      break;
    }
  }
  last_progress_ = std::max(last_progress_, path_share);
}

void SimulatedParticipant::OnForce(double time_s, double force_n) {
  if (finished_ || estop_pressed_ || trial_.mode != StrategyMode::kBaseline) return;
  if (force_n <= trial_.participant.force_tolerance_n) {
    above_since_s_ = -1.0;
    return;
  }
  if (above_since_s_ < 0.0) above_since_s_ = time_s;
  if (time_s - above_since_s_ >= trial_.participant.tolerance_time_s) {
    estop_pressed_ = true;
    ParticipantAction a;
    a.kind = ParticipantAction::Kind::kPressEmergencyStop;
    a.time_s = time_s;
    Schedule(a);
  }
}

std::string SimulatedParticipant::Discomfort(const Feeling& f) const {
  const ComfortSpec& c = trial_.participant.comfort;
  const RegionForces tolerance = c.tolerance_n.AsArray();
  for (int r = 0; r < kBodyRegionCount; ++r) {
    if (f.force_n[r] > tolerance[r]) {
      return std::string(kBodyRegions[r].name) + " " + FormatFixed(f.force_n[r], 1) + " N over " +
             ShortestNumber(tolerance[r]) + " N";
    }
  }
  // The sleeve slides on the skin only where it touches the arm.
  if (c.comfortable_speed_mps > 0.0 && TotalForce(f.force_n) >= kTouchN &&
      f.sleeve_speed_mps > c.comfortable_speed_mps) {
    return "sleeve at " + FormatFixed(f.sleeve_speed_mps, 3) + " m/s over " +
           ShortestNumber(c.comfortable_speed_mps) + " m/s";
  }
  if (c.max_push_rad > 0.0 && f.push_rad > c.max_push_rad) {
    return "arm pushed " + FormatFixed(f.push_rad, 2) + " rad over " +
           ShortestNumber(c.max_push_rad) + " rad";
  }
  return {};
}

void SimulatedParticipant::OnFeel(const Feeling& f) {
  last_felt_n_ = f.force_n;
  if (finished_ || !trial_.participant.comfort.enabled) return;
  const std::string cause = Discomfort(f);
  // Contacts come and go from one period to the next: a sensation outlasts a gap shorter than
  // kFeltGapS, so a dwell is not broken by it.
  const bool bridged = last_hurt_s_ >= 0.0 && f.time_s - last_hurt_s_ <= kFeltGapS + 1e-6;
  if (cause.empty()) {
    hurts_now_ = bridged;
    if (!bridged) uncomfortable_since_s_ = -1.0;
    return;
  }
  hurts_now_ = true;
  if (uncomfortable_since_s_ < 0.0 || !bridged) uncomfortable_since_s_ = f.time_s;
  last_hurt_s_ = f.time_s;
  const bool exchange_running = current_pain_ != -1 || f.time_s < felt_quiet_until_s_;
  // 1 µs of slack so that a dwell of whole control periods is met on its last period.
  const double felt_s = f.time_s - uncomfortable_since_s_ + 1e-6;
  if (exchange_running || felt_s < trial_.participant.comfort.dwell_s) {
    return;
  }
  current_pain_ = kFeltPain;
  ParticipantAction a;
  a.kind = ParticipantAction::Kind::kSay;
  a.situation = "pain";
  a.text = Type("pain");
  a.cause = cause;
  a.time_s = f.time_s + static_cast<double>(a.text.size()) / trial_.participant.typing_speed_cps;
  felt_quiet_until_s_ = a.time_s;
  Schedule(std::move(a));
}

std::vector<ParticipantAction> SimulatedParticipant::Poll(double time_s) {
  std::vector<ParticipantAction> due;
  auto it = pending_.begin();
  while (it != pending_.end() && it->time_s <= time_s) ++it;
  due.assign(std::make_move_iterator(pending_.begin()), std::make_move_iterator(it));
  pending_.erase(pending_.begin(), it);
  return due;
}

}  // namespace rad::scenarios
