// Fuzz target: the actuator-file reader (models/*.actuators.yaml, model::load_actuators). Oracle:
// fuzz_support.hpp (only ConfigErrors naming a file); an accepted set written back by
// actuator_yaml() reads back to the same text (the writer's promise: the same set bit for bit).
#include "fuzz_support.hpp"
#include "model/actuator_model.hpp"
#include "model/actuator_writer.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static armbench::fuzz::ScratchInput input("models_fuzz", "fuzz.actuators.yaml");
  const std::string& file = input.write(data, size);
  armbench::model::ActuatorSet set;
  if (!armbench::fuzz::expect_only_config_errors([&] { set = armbench::model::load_actuators(file); })) return 0;
  const std::string text = armbench::model::actuator_yaml(set, {});
  std::string again;
  try {
    again = armbench::model::actuator_yaml(armbench::model::parse_actuators(text, "written"), {});
  } catch (const std::exception& e) {
    armbench::fuzz::finding(std::string("an accepted actuator set does not read back: ") + e.what());
  }
  if (again != text) armbench::fuzz::finding("an accepted actuator set reads back differently");
  return 0;
}
