#include "experiment/provenance.hpp"

#include <openssl/evp.h>
#include <sys/utsname.h>

#include <cstdio>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <thread>

#ifndef ARMBENCH_VERSION
#define ARMBENCH_VERSION "unknown"
#endif
#ifndef ARMBENCH_BUILD_TYPE
#define ARMBENCH_BUILD_TYPE "unknown"
#endif
#ifndef ARMBENCH_CXX_FLAGS
#define ARMBENCH_CXX_FLAGS "unknown"
#endif

namespace armbench::experiment {

namespace {

struct CommandOutput {
  std::string out;
  bool ok = false;
};

/// Runs a shell command (stderr discarded) and returns its stdout.
CommandOutput run(const std::string& cmd) {
  FILE* p = ::popen((cmd + " 2>/dev/null").c_str(), "r");
  if (p == nullptr) return {};
  CommandOutput r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, p)) > 0) r.out.append(buf, n);
  r.ok = ::pclose(p) == 0;
  return r;
}

std::string trimmed(std::string s) {
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' ')) s.pop_back();
  s.erase(0, s.find_first_not_of(' '));
  return s;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return trimmed(line.substr(line.find_first_not_of(' ', colon + 1)));
    }
  }
  return "unknown";
}

}  // namespace

std::string armbench_version() { return ARMBENCH_VERSION; }

std::string sha256_bytes(std::string_view bytes) {
  std::unique_ptr<EVP_MD_CTX, decltype(&EVP_MD_CTX_free)> ctx(EVP_MD_CTX_new(), &EVP_MD_CTX_free);
  unsigned char md[EVP_MAX_MD_SIZE];
  unsigned int len = 0;
  if (!ctx || EVP_DigestInit_ex(ctx.get(), EVP_sha256(), nullptr) != 1 ||
      EVP_DigestUpdate(ctx.get(), bytes.data(), bytes.size()) != 1 || EVP_DigestFinal_ex(ctx.get(), md, &len) != 1)
    throw std::runtime_error("OpenSSL SHA-256 failed");
  static constexpr char kHex[] = "0123456789abcdef";
  std::string hex;
  for (unsigned int i = 0; i < len; ++i) {
    hex.push_back(kHex[md[i] >> 4]);
    hex.push_back(kHex[md[i] & 0xF]);
  }
  return hex;
}

nlohmann::json git_state(const std::filesystem::path& dir) {
  const std::string git = "git -C '" + dir.string() + "' ";
  const CommandOutput head = run(git + "rev-parse HEAD");
  const std::string commit = trimmed(head.out);
  if (!head.ok || commit.size() != 40) return {{"commit", "unknown"}, {"describe", "unknown"}};
  const CommandOutput describe = run(git + "describe --always --dirty --abbrev=12");
  const CommandOutput diff = run(git + "diff HEAD --binary");
  const CommandOutput untracked = run(git + "ls-files --others --exclude-standard");
  std::size_t untracked_count = 0;
  for (char c : untracked.out) untracked_count += c == '\n';
  const bool dirty = !diff.out.empty();
  return {{"commit", commit},
          {"describe", describe.ok ? trimmed(describe.out) : "unknown"},
          {"dirty", dirty},
          {"diff_sha256", dirty ? sha256_bytes(diff.out) : ""},
          {"untracked_files", untracked_count}};
}

nlohmann::json build_info() {
  return {
    {"armbench_version", armbench_version()}, {"build_type", ARMBENCH_BUILD_TYPE},
        {"cxx_flags", trimmed(ARMBENCH_CXX_FLAGS)},
#if defined(__clang__)
        {"compiler", "clang " __clang_version__}
#elif defined(__GNUC__)
        {"compiler", "gcc " __VERSION__}
#else
    {
      "compiler", "unknown"
    }
#endif
  };
}

nlohmann::json machine_info() {
  utsname u{};
  std::string os = "unknown";
  if (::uname(&u) == 0) os = std::string(u.sysname) + " " + u.release + " " + u.machine;
  return {{"cpu_model", cpu_model()}, {"logical_cores", std::thread::hardware_concurrency()}, {"os", os}};
}

}  // namespace armbench::experiment
