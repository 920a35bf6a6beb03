// Built against armbench-control.pc alone (tests/package): one FLC update of the installed core.
// Prints the command of J1 for a 1 mm error; exits 1 when it is not a finite, positive voltage.
#include <cmath>
#include <cstdio>

#include <control/controller_factory.hpp>

int main() {
  armbench::control::ControllerConfig cfg;
  cfg.kind = armbench::control::ControllerKind::Flc;
  auto c = armbench::control::make_controller(cfg);
  double ref[6] = {1, 0, 0, 0, 0, 0}, meas[6] = {}, u[6] = {};
  c->update(0, ref, meas, u);
  std::printf("flc u1 %.6f V\n", u[0]);
  return std::isfinite(u[0]) && u[0] > 0 ? 0 : 1;
}
