#pragma once
// manifest.json of a run directory: what produced these numbers (results/DATA.md lists every field).
//
// Inputs : the input files (case YAML, URDF, actuator YAML, learned-state files read), the seed,
//          the wall time, the program's argv, the resolved configuration (resolved_config.hpp),
//          and extra library versions known only to the caller (Bullet's btGetVersion() at run
//          time, from the simulator layer).
// Output : JSON with the stable identification "tool": "armbench" and "format_version" (kManifest-
//          FormatVersion; raised when a results file format changes), "armbench_version", the exact
//          "argv" and a shell-quoted "command_line", "git" (provenance.hpp: commit, describe
//          --dirty, the diff's hash; read once per process), "git_commit" (the same commit,
//          kept for older readers),
//          "build" (compiler, flags, build type), "machine" (CPU model, cores, OS), SHA-256 (OpenSSL
//          EVP) of every input file, the seed, library versions (Eigen from its headers; yaml-cpp,
//          urdfdom, Bullet from pkg-config at configure time), "resolved_configuration", the wall
//          time and "finished_utc". Machine, build and time live only here, never in metrics.csv
//          or a time series.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace armbench::experiment {

/// 1: the first manifest; 2: argv, git/build/machine provenance, resolved configuration, and the
/// results formats with units in the column names and metrics.csv's `reported` column.
inline constexpr int kManifestFormatVersion = 2;

/// Hex SHA-256 of a file's bytes; throws std::runtime_error when it cannot be read.
std::string sha256_file(const std::filesystem::path& file);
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
  std::vector<std::string> argv;          ///< as given to the program; empty: a library caller
  nlohmann::json resolved_configuration;  ///< resolved_config.hpp
};

nlohmann::json make_manifest(const ManifestInputs& in);

}  // namespace armbench::experiment
