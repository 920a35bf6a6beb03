#pragma once
// The simulator's records as the telemetry channels take them (telemetry/live_sample.hpp).
//
// Inputs : a CycleRecord being filled by the runner (its last sample is the live one) and the
//          samples in its cycle.
// Outputs: the LiveSample of that last sample, its tool points always set (a joint-space case,
//          Case 1, records none: forward kinematics of both, as the renderer does).
#include <cstddef>

#include "experiment/cycle_record.hpp"
#include "telemetry/live_sample.hpp"

namespace armbench::dashboard {

telemetry::LiveSample live_sample(const experiment::CycleRecord& rec, std::size_t samples_per_cycle);

}  // namespace armbench::dashboard
