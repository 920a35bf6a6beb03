// The declarations of every plant option (see plant_options_schema.hpp). One row per option; the
// default is the member initializer in plant_options.hpp.
#include "plant/plant_options_schema.hpp"

namespace armbench::plant {
namespace {

using params::field;
using PO = PlantOptions;

params::Schema<PO> build() {
  params::Schema<PO> s("plant options");
  s.add(field<PO, &PO::physics_dt>(
      {.key = "physics_dt",
       .unit = "s",
       .physical = params::closed(1e-5, 0.01),
       .source = "estimate: 2 kHz under the 200 Hz controller; stability in models/README.md section 4; "
                 "work limit: below 10 us a case runs for hours",
       .meaning = "fixed Bullet step; must divide the control period",
       .required = true}));
  s.add(field<PO, &PO::friction>({.key = "friction",
                                  .unit = "",
                                  .source = "the experiments: on",
                                  .meaning = "motor-side and joint-side friction"}));
  s.add(field<PO, &PO::gravity>(
      {.key = "gravity", .unit = "", .source = "the experiments: on", .meaning = "9.81 m/s^2 along -z"}));
  s.add(field<PO, &PO::actuators>({.key = "actuators",
                                   .unit = "",
                                   .source = "the experiments: on",
                                   .meaning = "the drive trains; false: links driven by external torques only"}));
  s.add(field<PO, &PO::self_collision>({.key = "self_collision",
                                        .unit = "",
                                        .source = "the experiments: off",
                                        .meaning = "link-link collision inside the arm"}));
  s.add(field<PO, &PO::encoder_noise_counts>(
      {.key = "encoder_noise_counts",
       .unit = "counts",
       .physical = params::closed(0.0, 1000.0),
       .source = "the paper's encoders: quantization only (0); bound: 1000 counts is already several "
                 "degrees of noise on every joint (estimate)",
       .meaning = "standard deviation of Gaussian measurement noise added to the encoder counts"}));
  s.add(field<PO, &PO::noise_seed>({.key = "noise_seed",
                                    .unit = "",
                                    .physical = params::non_negative(),
                                    .source = "any fixed seed (determinism)",
                                    .meaning = "seed of the measurement noise",
                                    .set_by = "the case's seed"}));
  s.add(field<PO, &PO::exact_joint_stiction>(
      {.key = "exact_joint_stiction",
       .unit = "",
       .source = "estimate: the smooth law is 3x cheaper (bench_plant) and creeps only without drives",
       .meaning = "joint-side Coulomb friction as exact velocity-motor constraints instead of the smooth law",
       .set_by = "code (tests, bench_plant)"}));
  return s;
}

}  // namespace

const params::Schema<PlantOptions>& plant_options_schema() {
  static const params::Schema<PlantOptions> schema = build();
  return schema;
}

}  // namespace armbench::plant
