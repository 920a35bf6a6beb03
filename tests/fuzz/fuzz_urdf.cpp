// Fuzz target: the URDF loader (models/rvm1_slide.urdf, model::load_urdf: size and XML depth checks,
// then urdfdom, then the model's own validation). Oracle: fuzz_support.hpp (only ConfigErrors
// naming a file); an accepted model has finite, non-negative masses and finite link frames at the
// zero pose.
#include <cmath>

#include "fuzz_support.hpp"
#include "model/robot_model.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armbench::fuzz::ScratchInput input("models_fuzz", "fuzz.urdf");
  const std::string& file = input.write(data, size);
  armbench::model::RobotModel model;
  if (!armbench::fuzz::expect_only_config_errors([&] { model = armbench::model::load_urdf(file); })) return 0;
  for (const armbench::model::LinkSpec& link : model.links)
    if (!(std::isfinite(link.mass) && link.mass >= 0.0))
      armbench::fuzz::finding("an accepted URDF with a mass that is negative or not finite");
  for (const Eigen::Isometry3d& frame : armbench::model::link_frames(model, {}))
    if (!frame.matrix().allFinite()) armbench::fuzz::finding("an accepted URDF with a link frame that is not finite");
  return 0;
}
