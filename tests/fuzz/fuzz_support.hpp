#pragma once
// Shared by the fuzz targets of tests/fuzz (one LLVMFuzzerTestOneInput per fuzz_<name>.cpp).
//
// ScratchInput: the loaders read files (regular files only, size-capped), so each input is written
// to a file of a per-process scratch tree, removed when the process exits:
//   $TMPDIR/armbench-fuzz-<pid>/models -> <source tree>/models   (so the committed inputs' relative
//                                                                 model paths resolve)
//   $TMPDIR/armbench-fuzz-<pid>/<dir>/<name>                      the input
// `dir` is "experiments" for case files (../models/...) and "hw/config" for rt.yaml (../../models/...).
//
// expect_only_config_errors(): the oracle every target shares. A bad input must end in the documented error
// (ConfigError naming the file for a configuration file); any other exception escaping a loader
// (std::bad_alloc, std::out_of_range, a yaml-cpp or urdfdom exception, ...) is a finding: the user
// would see a bare library message. It aborts, so libFuzzer records the input as a crash.
#include <unistd.h>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <system_error>

#include "common/config_error.hpp"

#ifndef ARMBENCH_SOURCE_DIR
#error "ARMBENCH_SOURCE_DIR must name the source tree (tests/fuzz/CMakeLists.txt)"
#endif

namespace armbench::fuzz {

class ScratchInput {
 public:
  ScratchInput(const std::string& dir, const std::string& name) {
    namespace fs = std::filesystem;
    std::error_code ec;
    const char* tmp = std::getenv("TMPDIR");
    root_ = fs::path(tmp && *tmp ? tmp : "/tmp") / ("armbench-fuzz-" + std::to_string(::getpid()));
    fs::create_directories(root_ / dir, ec);
    fs::create_directory_symlink(fs::path(ARMBENCH_SOURCE_DIR) / "models", root_ / "models", ec);
    file_ = (root_ / dir / name).string();
  }
  ~ScratchInput() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);  // the symlink only, never what it points to
  }
  ScratchInput(const ScratchInput&) = delete;
  ScratchInput& operator=(const ScratchInput&) = delete;

  /// Writes the input (truncating the previous one) and returns the file's path.
  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(file_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    return file_;
  }
  const std::string& file() const { return file_; }

 private:
  std::filesystem::path root_;
  std::string file_;
};

[[noreturn]] inline void finding(std::string_view what) {
  std::fprintf(stderr, "fuzz finding: %.*s\n", static_cast<int>(what.size()), what.data());
  std::abort();
}

/// Runs `load`; a ConfigError naming a file (the input, or a file it refers to) is the documented
/// outcome of a bad input, any other exception a finding. Returns whether `load` succeeded.
template <class Load>
bool expect_only_config_errors(Load&& load) {
  try {
    load();
    return true;
  } catch (const ConfigError& e) {
    if (e.file().empty()) finding(std::string("a ConfigError that names no file: ") + e.what());
  } catch (const std::exception& e) {
    finding(std::string("an exception that is not a ConfigError: ") + e.what());
  } catch (...) {
    finding("an exception of no std type");
  }
  return false;
}

}  // namespace armbench::fuzz
