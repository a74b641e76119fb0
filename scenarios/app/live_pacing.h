// Pacing shared by the commands that run a session against the wall clock (rad chat, rad ros).
#pragma once

namespace rad::app {

inline constexpr double kChunkS = 0.01;       // simulated time advanced between clock checks [s]
inline constexpr double kAbortGraceS = 60.0;  // after the time limit: time for the abort [s]

}  // namespace rad::app
