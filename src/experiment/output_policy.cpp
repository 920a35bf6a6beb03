#include "experiment/output_policy.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <initializer_list>
#include <string_view>
#include <system_error>

#include "experiment/provenance.hpp"
#include "experiment/results_format.hpp"
#include "experiment/staging_dir.hpp"

namespace armbench::experiment {

namespace fs = std::filesystem;

namespace {

constexpr std::uintmax_t kMaxManifestBytes = 1 << 20;  // a manifest is a few kB; do not read a huge file

std::optional<nlohmann::json> read_manifest(const fs::path& dir) {
  const fs::path file = dir / kManifestFileName;
  std::error_code ec;
  if (!fs::is_regular_file(fs::symlink_status(file, ec)) || fs::file_size(file, ec) > kMaxManifestBytes)
    return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  nlohmann::json j = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return std::nullopt;
  return j;
}

/// A run's manifest without the "armbench_output" key: main's identification ("tool": "armbench",
/// manifest.hpp) or, before that existed, its provenance fields.
bool is_legacy_run_manifest(const nlohmann::json& j) {
  if (!j.contains("case")) return false;
  const auto tool = j.find("tool");
  if (tool != j.end() && tool->is_string() && *tool == "armbench") return true;
  return j.contains("git_commit") && j.contains("input_files");
}

/// An output without a manifest (written before it had one), recognised by its files.
bool has_files(const fs::path& dir, std::initializer_list<std::string_view> names) {
  std::error_code ec;
  for (std::string_view name : names)
    if (!fs::is_regular_file(fs::symlink_status(dir / name, ec))) return false;
  return true;
}

/// Absolute, with "." and ".." resolved and symbolic links of the existing part followed.
fs::path resolved(const fs::path& p) {
  std::error_code ec;
  fs::path r = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : r;
}

/// True when `dir` is `p` or one of its ancestors.
bool is_same_or_ancestor(const fs::path& dir, const fs::path& p) {
  auto d = dir.begin(), q = p.begin();
  for (; d != dir.end(); ++d, ++q) {
    if (d->empty()) continue;  // a trailing separator
    if (q == p.end() || *d != *q) return false;
  }
  return true;
}

[[noreturn]] void refuse(const fs::path& out, const std::string& why) {
  throw OutputRefused("--out " + out.string() + ": " + why + "; nothing was written or removed");
}

void check_not_a_protected_place(const fs::path& out, const fs::path& real, const std::vector<fs::path>& inputs) {
  if (real == real.root_path()) refuse(out, "is the root directory");
  if (const char* home = std::getenv("HOME"); home != nullptr && *home != '\0') {
    if (is_same_or_ancestor(real, resolved(home))) refuse(out, "is the home directory or one of its ancestors");
  }
  if (is_same_or_ancestor(real, resolved(fs::current_path())))
    refuse(out, "is the working directory or one of its ancestors");
  for (const fs::path& input : inputs) {
    if (input.empty()) continue;
    if (is_same_or_ancestor(real, resolved(input)))
      refuse(out, "holds the input " + input.string() + " (choose a directory of its own)");
  }
}

}  // namespace

const char* output_kind_name(OutputKind kind) {
  switch (kind) {
    case OutputKind::run:
      return "run";
    case OutputKind::reproduce:
      return "reproduce";
    case OutputKind::render:
      return "render";
    case OutputKind::sweep:
      return "sweep";
    case OutputKind::exported:
      return "export";
    case OutputKind::rt:
      return "rt";
    case OutputKind::identify:
      return "identify";
    case OutputKind::readings:
      return "readings";
  }
  return "unknown";
}

std::optional<OutputKind> recognise_output(const fs::path& dir) {
  const std::optional<nlohmann::json> j = read_manifest(dir);
  if (j) {
    const auto it = j->find("armbench_output");
    if (it != j->end() && it->is_string()) {
      for (OutputKind k : {OutputKind::run, OutputKind::reproduce, OutputKind::render, OutputKind::sweep,
                           OutputKind::exported, OutputKind::rt, OutputKind::identify, OutputKind::readings})
        if (*it == output_kind_name(k)) return k;
      return std::nullopt;
    }
    if (is_legacy_run_manifest(*j)) return OutputKind::run;
    return std::nullopt;
  }
  if (has_files(dir, {kPaperComparisonFileName, kClaimsFileName})) {
    const std::optional<nlohmann::json> case1 = read_manifest(dir / "case1");
    if (case1 && is_legacy_run_manifest(*case1)) return OutputKind::reproduce;
  }
  if (has_files(dir,
                {kIdentifyReportFileName, kIdentifyParametersFileName, kIdentifyHistoryFileName, kIdentifyFitFileName}))
    return OutputKind::identify;
  if (has_files(dir, {kReadingsCsvFileName, kReadingsMarkdownFileName})) return OutputKind::readings;
  return std::nullopt;
}

void write_output_manifest(const fs::path& dir, OutputKind kind, const std::string& input_key, const fs::path& input) {
  nlohmann::json m;
  m["tool"] = "armbench";
  m["armbench_output"] = output_kind_name(kind);  // what recognise_output() reads
  m["armbench_version"] = armbench_version();
  m[input_key] = fs::absolute(input).lexically_normal().string();
  write_file_atomically(dir / kManifestFileName, m.dump(2) + "\n");
}

void check_output_target(const fs::path& out, OutputKind kind, bool force, const std::vector<fs::path>& inputs) {
  if (out.empty()) refuse(out, "is empty");
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(out, ec);
  const fs::path real = resolved(out);
  check_not_a_protected_place(out, real, inputs);
  if (st.type() == fs::file_type::not_found) return;
  if (ec) refuse(out, "cannot be inspected: " + ec.message());
  if (fs::is_symlink(st)) refuse(out, "is a symbolic link (give the directory it points to, or a new path)");
  if (fs::is_regular_file(st)) refuse(out, "is an existing file, not a results directory");
  if (!fs::is_directory(st)) refuse(out, "is a device, FIFO or socket, not a results directory");
  if (fs::is_empty(out, ec) && !ec) return;
  const std::optional<OutputKind> found = recognise_output(out);
  if (!found) refuse(out, "is a non-empty directory that is not an armbench output (no armbench manifest.json)");
  if (*found != kind)
    refuse(out, std::string("holds an armbench ") + output_kind_name(*found) + " output, not a " +
                    output_kind_name(kind) + " output; choose another directory");
  if (!force)
    refuse(out,
           std::string("holds a previous armbench ") + output_kind_name(kind) + " output; pass --force to replace it");
}

}  // namespace armbench::experiment
