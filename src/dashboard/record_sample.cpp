#include "dashboard/record_sample.hpp"

#include "experiment/reference.hpp"

namespace armbench::dashboard {

telemetry::LiveSample live_sample(const experiment::CycleRecord& rec, std::size_t samples_per_cycle) {
  telemetry::LiveSample s;
  const std::size_t k = rec.size() - 1;
  s.set_controller(rec.controller);
  s.cycle = rec.cycle;
  s.k = static_cast<std::uint32_t>(k);
  s.samples = static_cast<std::uint32_t>(samples_per_cycle);
  s.t = rec.t[k];
  s.reference = rec.reference.back();
  s.position = rec.measured.back();
  s.fuzzy = rec.fuzzy.back();
  s.network = rec.network.back();
  s.total = rec.command.back();
  const bool recorded = !rec.tool_measured.empty();
  s.has_tool = true;
  s.tool_reference = recorded ? rec.tool_reference.back() : experiment::tool_point_mm(rec.reference.back());
  s.tool_measured = recorded ? rec.tool_measured.back() : experiment::tool_point_mm(rec.measured.back());
  return s;
}

}  // namespace armbench::dashboard
