#pragma once
// Where a run's numbers came from, beyond its inputs: the source tree's git state, the build and
// the machine. Read by manifest.cpp only; none of it may reach metrics.csv or a time series (those
// stay byte-identical across machines and checkouts).
//
// Outputs:
//   git_state(dir)   {"commit": `git rev-parse HEAD`, "describe": `git describe --always --dirty
//                    --abbrev=12`, "dirty": true when tracked files differ from HEAD,
//                    "diff_sha256": SHA-256 of `git diff HEAD --binary` (empty when clean),
//                    "untracked_files": count of untracked, not ignored files}; every field
//                    "unknown" / absent when git or the repository is unavailable (an installed
//                    binary run outside its source tree).
//   build_info()     {"armbench_version", "build_type", "cxx_flags" (CMAKE_CXX_FLAGS and the
//                    build type's flags), "compiler"}
//   machine_info()   {"cpu_model" (/proc/cpuinfo), "logical_cores", "os" (uname: sysname release
//                    machine)}
//   sha256_bytes()   hex SHA-256 of a byte string (OpenSSL EVP).
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>
#include <string_view>

namespace armbench::experiment {

/// The version `armbench --version` prints (CMake's PROJECT_VERSION).
std::string armbench_version();

nlohmann::json git_state(const std::filesystem::path& dir);
nlohmann::json build_info();
nlohmann::json machine_info();
std::string sha256_bytes(std::string_view bytes);

}  // namespace armbench::experiment
