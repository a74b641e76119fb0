// The controller's side of a frame: the one mapping from the tick's telemetry to the signals of
// signals.h, used by the online monitor (DressingController) and by the runner's time series.
#pragma once

#include "rad/common/body_regions.h"
#include "rad/controller/dressing_controller.h"
#include "rad/verification/signals.h"

namespace rad::verification {

// Sets the time and every signal of `frame` (not its events or requests) from `telemetry` and the
// force on the person `person_force_n` [N] (NaN where unknown).
void FillFrame(const ControllerTelemetry& telemetry, const RegionForces& person_force_n,
               Frame* frame);

}  // namespace rad::verification
