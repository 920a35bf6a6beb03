#pragma once
// The parts of the identification spec reader (identify_spec.hpp), one function per block.
#include "common/strict_yaml.hpp"
#include "identify/identify_spec.hpp"
#include "identify/plant_keys.hpp"

namespace armbench::identify::spec_detail {

std::vector<FitParameter> read_parameters_block(const YamlNode& list, const PlantValues& start);
std::vector<Experiment> read_experiments_block(const YamlNode& list, const std::filesystem::path& dir,
                                               const experiment::Overrides& overrides);
std::vector<Target> read_targets_block(const YamlNode& list, const std::vector<Experiment>& experiments,
                                       const std::filesystem::path& dir);
/// A path of the spec, relative to its directory.
std::filesystem::path spec_path(const YamlNode& node, const std::filesystem::path& dir);

}  // namespace armbench::identify::spec_detail
