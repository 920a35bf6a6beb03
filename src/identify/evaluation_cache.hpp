#pragma once
// The objective of every point evaluated so far, and its checkpoint file.
//
// A point is (combination, x) with x in [0, 1]^n; its key is the exact bits of the doubles, so a
// resumed identification, whose deterministic optimizer asks for the same points in the same
// order, gets the same objectives back without simulating them: it ends where the killed run
// would have ended, byte for byte.
//
// File (written atomically, a tmp file + rename):  line 1 "armbench-identify-checkpoint 1",
//   line 2 "spec <FNV-1a 64 of the spec file's bytes>", then "<key> <objective as %a>" per point.
//   A checkpoint of another spec is ignored (with a warning), never overwritten until the first
//   save of this run.
// Thread-safe.
#include <cstddef>
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <span>
#include <string>

namespace armbench::identify {

class EvaluationCache {
 public:
  EvaluationCache(std::filesystem::path file, const std::string& spec_text);

  /// Loads the checkpoint when it belongs to this spec; returns the number of points loaded.
  std::size_t load();
  std::optional<double> find(std::size_t combination, std::span<const double> x) const;
  void insert(std::size_t combination, std::span<const double> x, double objective);
  /// Writes the checkpoint file (all points so far).
  void save() const;
  void remove_file() const;
  std::size_t size() const;
  static std::string key(std::size_t combination, std::span<const double> x);

 private:
  std::filesystem::path file_;
  std::string spec_hash_;
  mutable std::mutex mutex_;
  mutable std::mutex save_mutex_;  ///< one writer of the file at a time
  std::map<std::string, double> points_;
};

/// FNV-1a 64 of the bytes, as 16 hex digits.
std::string fnv1a_hex(const std::string& bytes);

}  // namespace armbench::identify
