#pragma once
// Strict reading of YAML configuration files on top of yaml-cpp.
//
// Every accessor names the file, the line and the dotted field path in the ConfigError it throws,
// so "case1.yaml:12: field 'controllers.sofc.gamma' = 'abc': expected a number" is all a user needs.
// Unknown keys are rejected by only_keys(): a misspelt key is an error, never silently ignored.
// Non-finite numbers (.nan, .inf) are rejected by every numeric accessor. Whole files are checked
// on load: only regular files of at most kMaxYamlBytes are read (a device, FIFO or /dev/zero is
// refused before it is opened), nesting is bounded by kMaxYamlDepth (checked before yaml-cpp's
// recursive parser sees the text), mapping keys must be plain scalars and appear once.
#include <yaml-cpp/yaml.h>

#include <initializer_list>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/config_error.hpp"

namespace armbench {

inline constexpr std::size_t kMaxYamlBytes = 4u << 20;  ///< the largest case file is a few kB
inline constexpr int kMaxYamlDepth = 64;                ///< the deepest schema nests 5 levels

class YamlNode {
 public:
  /// Loads and parses a file; a missing file or a syntax error is a ConfigError.
  static YamlNode load_file(const std::string& path);
  /// Parses text (tests, embedded defaults); `name` stands in for the file name in errors.
  static YamlNode parse(const std::string& text, const std::string& name);

  YamlNode(const YAML::Node& node, std::string file, std::string path);

  bool has(std::string_view key) const;
  bool is_map() const { return node_.IsMap(); }
  bool is_sequence() const { return node_.IsSequence(); }
  std::size_t size() const { return node_.size(); }

  /// Required child / optional child (a default-constructed, !valid() node when absent).
  YamlNode at(std::string_view key) const;
  YamlNode operator[](std::size_t index) const;
  std::vector<YamlNode> items() const;    ///< elements of a sequence
  std::vector<std::string> keys() const;  ///< keys of a mapping, in file order

  double number() const;
  double number(std::string_view key) const { return at(key).number(); }
  double number_or(std::string_view key, double fallback) const;
  double positive(std::string_view key) const;      ///< > 0
  double non_negative(std::string_view key) const;  ///< >= 0
  long integer() const;
  long integer(std::string_view key) const { return at(key).integer(); }
  long integer_or(std::string_view key, long fallback) const;
  bool boolean() const;
  bool boolean(std::string_view key) const { return at(key).boolean(); }
  bool boolean_or(std::string_view key, bool fallback) const;
  std::string string() const;
  std::string string(std::string_view key) const { return at(key).string(); }
  std::string string_or(std::string_view key, const std::string& fallback) const;
  std::vector<double> numbers(std::string_view key) const;  ///< a sequence of numbers
  std::vector<double> numbers(std::string_view key, std::size_t expected_size) const;

  /// Throws a ConfigError naming the first key of this mapping that is not in `allowed`.
  void only_keys(std::initializer_list<std::string_view> allowed) const;
  void only_keys(std::span<const std::string> allowed) const;

  /// A ConfigError pointing at this node (file, line, field path, value) with `problem`.
  ConfigError error(const std::string& problem) const;

  const std::string& file() const { return file_; }
  const std::string& path() const { return path_; }
  int line() const;  ///< 1-based line of this node in the file, 0 when unknown
  std::string scalar_text() const;
  const YAML::Node& raw() const { return node_; }

 private:
  template <class Names>
  void check_keys(const Names& allowed) const;

  YAML::Node node_;
  std::string file_;
  std::string path_;
};

}  // namespace armbench
