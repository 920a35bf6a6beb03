#pragma once
// manifest.json of a run directory: what produced these numbers.
//
// Inputs : the input files (case YAML, URDF, actuator YAML, learned-state files read), the seed,
//          the wall time, and extra library versions known only to the caller (Bullet's
//          btGetVersion() at run time, from the simulator layer).
// Output : JSON with the git commit (`git rev-parse HEAD` in the source tree, "unknown" when git
//          or the repository is unavailable), SHA-256 (OpenSSL EVP) of every input file, the seed,
//          library versions (Eigen from its headers; yaml-cpp, urdfdom, Bullet from pkg-config at
//          configure time), and the wall time. Wall time lives only here, never in metrics.csv.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace armbench::experiment {

/// Hex SHA-256 of a file's bytes; throws std::runtime_error when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);
/// `git rev-parse HEAD` run in `dir` (stderr discarded); "unknown" if that fails.
std::string git_commit(const std::filesystem::path& dir);
/// Versions fixed at build time: eigen, yaml-cpp, urdfdom, bullet (pkg-config), compiler.
std::map<std::string, std::string> build_library_versions();

struct ManifestInputs {
  std::string case_name;
  std::vector<std::filesystem::path> input_files;
  std::uint64_t seed = 0;
  double wall_time_s = 0.0;
  double simulated_time_s = 0.0;
  std::map<std::string, std::string> extra_versions;
  std::vector<std::string> controllers;
  std::string command_line;
};

nlohmann::json make_manifest(const ManifestInputs& in);

}  // namespace armbench::experiment
