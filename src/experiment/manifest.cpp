#include "experiment/manifest.hpp"

#include <openssl/crypto.h>

#include <Eigen/Core>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/cli_support.hpp"
#include "experiment/provenance.hpp"

#ifndef ARMBENCH_SOURCE_DIR
#define ARMBENCH_SOURCE_DIR "."
#endif
#ifndef ARMBENCH_YAMLCPP_VERSION
#define ARMBENCH_YAMLCPP_VERSION "unknown"
#endif
#ifndef ARMBENCH_URDFDOM_VERSION
#define ARMBENCH_URDFDOM_VERSION "unknown"
#endif
#ifndef ARMBENCH_BULLET_VERSION
#define ARMBENCH_BULLET_VERSION "unknown"
#endif

namespace armbench::experiment {

std::string sha256_file(const std::filesystem::path& file) {
  // The inputs are small text files (case YAML, URDF, actuators, learned state): read whole.
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + file.string() + " to hash it");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  if (in.bad()) throw std::runtime_error("error reading " + file.string() + " to hash it");
  return sha256_bytes(bytes.str());
}

std::map<std::string, std::string> build_library_versions() {
  return {
    {"eigen", std::to_string(EIGEN_WORLD_VERSION) + "." + std::to_string(EIGEN_MAJOR_VERSION) + "." +
                  std::to_string(EIGEN_MINOR_VERSION)},
        {"yaml-cpp", ARMBENCH_YAMLCPP_VERSION}, {"urdfdom", ARMBENCH_URDFDOM_VERSION},
        {"bullet (pkg-config)", ARMBENCH_BULLET_VERSION}, {"openssl", OpenSSL_version(OPENSSL_VERSION)},
#if defined(__clang__)
        {"compiler", "clang " __clang_version__},
#elif defined(__GNUC__)
        {"compiler", "gcc " __VERSION__},
#endif
  };
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

/// The source tree's git state, asked once per process (provenance.hpp): it describes the tree a
/// command was started in, and each of its four `git` calls stats the whole work tree. Asked per
/// manifest (one per case and one for the reproduction) it cost 11 % of a numbers-only
/// reproduction's CPU and 20 % of its wall time (issue 12's side-by-side measurement).
static const nlohmann::json& source_git_state() {
  static const nlohmann::json state = git_state(ARMBENCH_SOURCE_DIR);
  return state;
}

nlohmann::json make_manifest(const ManifestInputs& in) {
  nlohmann::json j;
  j["tool"] = "armbench";
  j["format_version"] = kManifestFormatVersion;
  j["armbench_version"] = armbench_version();
  j["case"] = in.case_name;
  j["argv"] = in.argv;
  if (!in.argv.empty()) j["command_line"] = join_command_line(in.argv);
  j["git"] = source_git_state();
  j["git_commit"] = j["git"]["commit"];
  j["build"] = build_info();
  j["machine"] = machine_info();
  nlohmann::json files = nlohmann::json::array();
  for (const auto& f : in.input_files) {
    files.push_back({{"path", f.string()}, {"sha256", sha256_file(f)}});
  }
  j["input_files"] = files;
  j["seed"] = in.seed;
  auto versions = build_library_versions();
  for (const auto& [k, v] : in.extra_versions) versions[k] = v;
  j["library_versions"] = versions;
  j["controllers"] = in.controllers;
  j["resolved_configuration"] = in.resolved_configuration;
  j["wall_time_s"] = in.wall_time_s;
  j["simulated_time_s"] = in.simulated_time_s;
  j["real_time_factor"] = in.wall_time_s > 0 ? in.simulated_time_s / in.wall_time_s : 0.0;
  j["finished_utc"] = utc_now();
  return j;
}

}  // namespace armbench::experiment
