// Drawing of the HUD with MuJoCo's 2D overlay calls, shared by the renderer and its tests.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include "rad/render/hud.h"

namespace rad::render {

// MuJoCo font scale (mjtFontScale) that keeps the HUD readable at this image height (pixels).
int FontScaleFor(int image_height);

// Keeps `text` no wider than `max_px` in the normal font, ending in "..." when cut.
std::string FitText(const std::string& text, int max_px, const mjrContext& con);

// Draws the HUD into the current MuJoCo buffer, after mjr_render.
void DrawHud(const HudInfo& hud, int width, int height, const mjrContext& con);

}  // namespace rad::render
