// Fuzz target: armbench-rt's hardware configuration reader (hw/config/rt.yaml, hw::load_hw_config),
// with the actuator file it may point to. Oracle: fuzz_support.hpp (only ConfigErrors naming a
// file); an accepted configuration has at least one axis, each with finite, non-zero counts per unit.
// Not six: the reader takes any axis count on purpose (a bench with fewer axes wired can still be
// self-tested and zeroed); running a case refuses a count other than six (rt_run.cpp), and the card
// one above its own (pci8136_hardware.cpp).
#include <cmath>

#include "fuzz_support.hpp"
#include "hw_config.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armbench::fuzz::ScratchInput input("hw/config", "rt.yaml");
  const std::string& file = input.write(data, size);
  armbench::hw::HwConfig hw;
  if (!armbench::fuzz::expect_only_config_errors([&] { hw = armbench::hw::load_hw_config(file); })) return 0;
  if (hw.axes.empty()) armbench::fuzz::finding("an accepted rt.yaml without an axis");
  for (const armbench::hw::AxisConfig& a : hw.axes)
    if (!(std::isfinite(a.counts_per_unit) && a.counts_per_unit != 0.0))
      armbench::fuzz::finding("an accepted rt.yaml with counts_per_unit zero or not finite");
  return 0;
}
