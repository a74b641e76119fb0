// The heads-up display drawn into each frame: sim time, end-effector force coloured by its band,
// the controller's state, the force on the person and the last chat line.
#pragma once

#include <array>
#include <string>

namespace rad::render {

// Band limits of the end-effector force, the same as the controller's (N).
inline constexpr double kSafeForceLimitN = 15.0;    // at or below: safe (green)
inline constexpr double kSevereForceLimitN = 35.0;  // above: severe (red); between: amber

struct HudInfo {
  double time_s = 0.0;          // simulation time (s)
  double force_n = 0.0;         // end-effector force magnitude (N)
  std::string state;            // controller state, e.g. "DRESSING"
  std::string chat_line;        // last line of the conversation, UTF-8 (non-ASCII shows as '?')
  double person_force_n = 0.0;  // force on the person, summed over the body regions (N)
};

enum class ForceBand { kSafe, kPotential, kSevere };

[[nodiscard]] ForceBand ClassifyForce(double force_n);
// RGB in [0, 1] of the band: green, amber, red.
[[nodiscard]] std::array<float, 3> BandColour(ForceBand band);

// A rectangle in pixels with `top` counted from the image's top row.
struct PixelRect {
  int left = 0;
  int top = 0;
  int width = 0;
  int height = 0;
};

// Where the HUD draws the force swatch (filled with the band colour) in an image of the given size.
[[nodiscard]] PixelRect HudForceSwatch(int image_width, int image_height);

// Text the HUD can draw: printable ASCII only, each other UTF-8 code point as '?'.
[[nodiscard]] std::string HudPrintable(const std::string& utf8);

}  // namespace rad::render
