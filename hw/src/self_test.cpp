#include "self_test.hpp"

#include <cstdio>
#include <ostream>

#include "exit_codes.hpp"
#include "pci8136_errors.h"
#include "pci8136_hardware.hpp"

namespace armbench::hw {

int run_self_test(const HwConfig& config, std::ostream& out, std::ostream& err) {
  Pci8136Hardware hw(config);
  try {
    hw.open();
  } catch (const CardError& e) {
    err << "armbench-rt: self-test: " << e.what() << "\n";
    if (e.kind() == CardError::Kind::NotFound) return kExitNoCard;
    return e.kind() == CardError::Kind::BadConfig ? kExitBadInput : kExitCardInit;
  }
  out << "self-test: card " << config.card << " open (" << hw.cards_found() << " PCI-8136 found)\n";
  JointReadings r;
  if (const I16 rc = hw.read(r)) {
    err << "armbench-rt: self-test: reading the card failed: " << pci8136_error_name(rc) << " (" << rc << ")\n";
    hw.close();
    return kExitCardIo;
  }
  bool ok = true;
  char line[200];
  for (std::size_t i = 0; i < hw.num_axes(); ++i) {
    const AxisConfig& a = config.axes[i];
    std::snprintf(line, sizeof line, "  %-4s encoder %d: count %11d  position %12.4f  ORG %d  +EL %d  -EL %d\n",
                  a.name.c_str(), a.encoder, r.raw_count[i], r.position[i], int(r.origin[i]), int(r.plus_limit[i]),
                  int(r.minus_limit[i]));
    out << line;
    if (r.plus_limit[i] || r.minus_limit[i]) {
      err << "armbench-rt: self-test: axis " << a.name << " is on an end-limit switch\n";
      ok = false;
    }
  }
  out << "  ALM " << int(r.alarm) << "\n";
  if (r.alarm) {
    err << "armbench-rt: self-test: the servo amplifier alarm input is active\n";
    ok = false;
  }
  if (const I16 rc = hw.write_zero()) {
    err << "armbench-rt: self-test: writing 0 V failed: " << pci8136_error_name(rc) << " (" << rc << ")\n";
    hw.close();
    return kExitCardIo;
  }
  out << "  D/A channels 0.." << PCI8136_NUM_DA - 1 << " set to 0 V\n";
  hw.close();
  out << "self-test: " << (ok ? "PASS" : "FAIL") << "\n";
  return ok ? kExitOk : kExitSelfTestFailed;
}

}  // namespace armbench::hw
