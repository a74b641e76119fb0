#include "rad/render/hud.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "hud_layout.h"

namespace rad::render {
namespace {

constexpr int kMaxHudChars = 240;  // longer lines are cut before measuring

// Layout unit: 1 px at 480 rows and the 100% font, growing with the font scale.
double LayoutScale(int image_height) { return FontScaleFor(image_height) / 100.0; }

std::string Format(const char* format, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, format, value);
  return buffer;
}

}  // namespace

ForceBand ClassifyForce(double force_n) {
  if (!(force_n <= kSevereForceLimitN)) return ForceBand::kSevere;  // NaN counts as severe
  if (force_n <= kSafeForceLimitN) return ForceBand::kSafe;
  return ForceBand::kPotential;
}

std::array<float, 3> BandColour(ForceBand band) {
  switch (band) {
    case ForceBand::kSafe:
      return {0.10f, 0.75f, 0.20f};
    case ForceBand::kPotential:
      return {1.00f, 0.70f, 0.00f};
    case ForceBand::kSevere:
      return {0.90f, 0.08f, 0.08f};
  }
  return {1.0f, 1.0f, 1.0f};
}

PixelRect HudForceSwatch(int image_width, int image_height) {
  const double u = LayoutScale(image_height);
  PixelRect rect;
  rect.width = static_cast<int>(std::lround(150 * u));
  rect.height = static_cast<int>(std::lround(30 * u));
  rect.left = image_width - rect.width - static_cast<int>(std::lround(8 * u));
  rect.top = static_cast<int>(std::lround(8 * u));
  return rect;
}

std::string HudPrintable(const std::string& utf8) {
  std::string out;
  out.reserve(std::min<std::size_t>(utf8.size(), kMaxHudChars));
  for (unsigned char c : utf8) {
    if (out.size() >= kMaxHudChars) break;
    if ((c & 0xC0) == 0x80) continue;  // UTF-8 continuation byte: its lead byte gave the '?'
    if (c == '\t' || c == '\n' || c == '\r') {
      out.push_back(' ');
    } else if (c >= 32 && c < 127) {
      out.push_back(static_cast<char>(c));
    } else {
      out.push_back('?');
    }
  }
  return out;
}

int FontScaleFor(int image_height) {
  if (image_height < 700) return mjFONTSCALE_100;
  if (image_height < 1000) return mjFONTSCALE_150;
  return mjFONTSCALE_200;
}

std::string FitText(const std::string& text, int max_px, const mjrContext& con) {
  auto width_of = [&con](char c) {
    const int index = static_cast<unsigned char>(c);
    return index < 127 ? con.charWidth[index] : con.charWidth[static_cast<int>('?')];
  };
  int total = 0;
  for (char c : text) total += width_of(c);
  if (total <= max_px) return text;
  const int ellipsis = 3 * width_of('.');
  std::string out;
  int used = 0;
  for (char c : text) {
    if (used + width_of(c) + ellipsis > max_px) break;
    out.push_back(c);
    used += width_of(c);
  }
  return out + "...";
}

void DrawHud(const HudInfo& hud, int width, int height, const mjrContext& con) {
  const double u = LayoutScale(height);
  const mjrRect full{0, 0, width, height};
  const PixelRect swatch = HudForceSwatch(width, height);

  // Top left: time and controller state, clear of the force swatch at the top right.
  const int text_px = std::max(1, swatch.left - static_cast<int>(std::lround(40 * u)));
  const std::string state = FitText(HudPrintable(hud.state.empty() ? "-" : hud.state),
                                    text_px - con.charWidth[static_cast<int>('W')] * 6, con);
  const std::string values =
      Format("%.2f s", hud.time_s) + "\n" + state + "\n" + Format("%.1f N", hud.person_force_n);
  mjr_overlay(mjFONT_NORMAL, mjGRID_TOPLEFT, full, "Time\nState\nPerson", values.c_str(), &con);

  // Top right: the force on a swatch in the colour of its band.
  const ForceBand band = ClassifyForce(hud.force_n);
  const std::array<float, 3> colour = BandColour(band);
  const float text = band == ForceBand::kSevere ? 1.0f : 0.0f;  // white on red, else black
  const std::string force =
      std::isfinite(hud.force_n) ? Format("Force %.1f N", hud.force_n) : std::string("Force ? N");
  const mjrRect swatch_gl{swatch.left, height - swatch.top - swatch.height, swatch.width,
                          swatch.height};
  mjr_label(swatch_gl, mjFONT_NORMAL, force.c_str(), colour[0], colour[1], colour[2], 1.0f, text,
            text, text, &con);

  // Bottom left: the last chat line, cut to the image width.
  if (!hud.chat_line.empty()) {
    const int chat_px = width - static_cast<int>(std::lround(80 * u));
    const std::string chat = FitText(HudPrintable(hud.chat_line), chat_px, con);
    mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, full, "Chat", chat.c_str(), &con);
  }
}

}  // namespace rad::render
