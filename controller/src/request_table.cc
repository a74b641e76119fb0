#include "rad/controller/request_table.h"

#include <utility>
#include <vector>

namespace rad {

const RequestRow* FindRequestRow(Request r, ControllerState state,
                                 const RequestConditions& conditions) {
  for (const RequestRow& row : kRequestTable) {
    if (row.request != r || !row.states.Contains(state)) continue;
    if ((row.needs & kNeedsListener) != 0 && !conditions.listening) continue;
    if ((row.needs & kNeedsPain) != 0 && !conditions.pain_enabled) continue;
    if ((row.needs & kNeedsMotion) != 0 && !conditions.moving) continue;
    return &row;
  }
  return nullptr;
}

std::string RequestTableMarkdown() {
  // Per state: "a or b → next; c → next", requests with the same outcome joined.
  std::vector<std::pair<std::string, std::string>> lines;  // (states, requests)
  for (int i = 0; i < kNumControllerStates; ++i) {
    const auto state = static_cast<ControllerState>(i);
    std::vector<std::pair<std::string, std::string>> entries;  // (requests, next)
    for (const RequestRow& row : kRequestTable) {
      if (row.action == RequestAction::kEmergencyStop || !row.states.Contains(state)) continue;
      std::string next(row.next_doc.empty() ? ToString(row.next) : row.next_doc);
      const std::string request(ToString(row.request));
      bool merged = false;
      for (auto& [requests, to] : entries) {
        if (to == next) {
          requests += " or " + request;
          merged = true;
        }
      }
      if (!merged) entries.emplace_back(request, std::move(next));
    }
    if (entries.empty()) continue;
    std::string text;
    for (const auto& [requests, to] : entries) {
      text.append(text.empty() ? "" : "; ").append(requests).append(" → ").append(to);
    }
    bool grouped = false;
    for (auto& [states, requests] : lines) {
      if (requests == text) {
        states += ", " + std::string(ToString(state));
        grouped = true;
      }
    }
    if (!grouped) lines.emplace_back(std::string(ToString(state)), std::move(text));
  }
  std::string out = "| state | request → next state |\n|---|---|\n";
  for (const auto& [states, requests] : lines) {
    out.append("| ").append(states).append(" | ").append(requests).append(" |\n");
  }
  return out;
}

}  // namespace rad
