// The evaluation cache and its checkpoint file (see evaluation_cache.hpp).
#include "identify/evaluation_cache.hpp"

#include <bit>
#include <cinttypes>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>

#include "experiment/staging_dir.hpp"

namespace armbench::identify {

namespace {
constexpr const char* kMagic = "armbench-identify-checkpoint 1";
}

std::string fnv1a_hex(const std::string& bytes) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016" PRIx64, h);
  return buf;
}

EvaluationCache::EvaluationCache(std::filesystem::path file, const std::string& spec_text)
    : file_(std::move(file)), spec_hash_(fnv1a_hex(spec_text)) {}

std::string EvaluationCache::key(std::size_t combination, std::span<const double> x) {
  std::string k = std::to_string(combination);
  char buf[24];
  for (double v : x) {
    std::snprintf(buf, sizeof buf, ":%016" PRIx64, std::bit_cast<std::uint64_t>(v));
    k += buf;
  }
  return k;
}

std::size_t EvaluationCache::load() {
  std::ifstream in(file_);
  if (!in) return 0;
  std::string magic, spec_line;
  std::getline(in, magic);
  std::getline(in, spec_line);
  if (magic != kMagic || spec_line != "spec " + spec_hash_) {
    std::cerr << "armbench identify: warning: " << file_.string()
              << " is not a checkpoint of this spec; starting afresh (it is replaced at the first checkpoint)\n";
    return 0;
  }
  std::lock_guard lock(mutex_);
  std::string k, v;
  while (in >> k >> v) points_[k] = std::strtod(v.c_str(), nullptr);
  return points_.size();
}

std::optional<double> EvaluationCache::find(std::size_t combination, std::span<const double> x) const {
  const std::string k = key(combination, x);
  std::lock_guard lock(mutex_);
  const auto it = points_.find(k);
  if (it == points_.end()) return std::nullopt;
  return it->second;
}

void EvaluationCache::insert(std::size_t combination, std::span<const double> x, double objective) {
  const std::string k = key(combination, x);
  std::lock_guard lock(mutex_);
  points_[k] = objective;
}

void EvaluationCache::save() const {
  std::lock_guard save_lock(save_mutex_);
  std::string text = std::string(kMagic) + "\nspec " + spec_hash_ + "\n";
  {
    std::lock_guard lock(mutex_);
    char buf[40];
    for (const auto& [k, v] : points_) {
      std::snprintf(buf, sizeof buf, " %a\n", v);
      text += k + buf;
    }
  }
  experiment::write_file_atomically(file_, text);
}

void EvaluationCache::remove_file() const {
  std::error_code ec;
  std::filesystem::remove(file_, ec);
}

std::size_t EvaluationCache::size() const {
  std::lock_guard lock(mutex_);
  return points_.size();
}

}  // namespace armbench::identify
