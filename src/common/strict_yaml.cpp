#include "common/strict_yaml.hpp"

#include "common/input_file.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace armbench {

namespace {
std::string child_path(const std::string& parent, std::string_view key) {
  return parent.empty() ? std::string(key) : parent + "." + std::string(key);
}

int mark_line(const YAML::Node& n) { return n.Mark().is_null() ? 0 : n.Mark().line + 1; }

/// The flow nesting depth after character c outside quotes and comments.
int flow_depth_after(char c, int depth) {
  if (c == '[' || c == '{') return depth + 1;
  if (c == ']' || c == '}') return depth > 0 ? depth - 1 : 0;
  return depth;
}

/// Flow nesting ([ and { outside quotes and comments) deeper than kMaxYamlDepth would make the
/// recursive parser of yaml-cpp run out of stack; found before it parses.
void check_flow_depth(const std::string& text, const std::string& name) {
  int depth = 0, line = 1;
  char quote = 0;  // the open quote character, or 0
  bool comment = false;
  for (char c : text) {
    if (c == '\n') {
      ++line;
      comment = false;
      quote = 0;  // an apostrophe of a plain scalar ("Lian's") must not hide the next lines
    } else if (comment || (quote && c != quote)) {
      continue;
    } else if (quote) {
      quote = 0;
    } else if (c == '"' || c == '\'') {
      quote = c;
    } else if (c == '#') {
      comment = true;
    } else {
      depth = flow_depth_after(c, depth);
      if (depth > kMaxYamlDepth)
        throw ConfigError(name, line, "", "", "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels");
    }
  }
}

constexpr long kMaxYamlNodes = 1'000'000;  // aliases can make a small text a huge tree

void check_tree(const YAML::Node& n, const std::string& file, const std::string& path, int depth, long& visited) {
  if (++visited > kMaxYamlNodes)
    throw ConfigError(file, mark_line(n), path, "",
                      "more than " + std::to_string(kMaxYamlNodes) + " nodes (anchors and aliases expanded)");
  if (depth > kMaxYamlDepth)
    throw ConfigError(file, mark_line(n), path, "", "nesting deeper than " + std::to_string(kMaxYamlDepth) + " levels");
  if (n.IsSequence()) {
    for (std::size_t i = 0; i < n.size(); ++i)
      check_tree(n[i], file, path + "[" + std::to_string(i) + "]", depth + 1, visited);
  } else if (n.IsMap()) {
    std::vector<std::string> seen;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw ConfigError(file, mark_line(kv.first), path, "",
                          "a mapping key must be a plain scalar, not a "
                          "sequence or mapping");
      const std::string key = kv.first.Scalar();
      if (std::find(seen.begin(), seen.end(), key) != seen.end())
        throw ConfigError(file, mark_line(kv.first), child_path(path, key), "", "duplicate key");
      seen.push_back(key);
      check_tree(kv.second, file, child_path(path, key), depth + 1, visited);
    }
  }
}
}  // namespace

YamlNode YamlNode::load_file(const std::string& path) {
  return parse(read_input_file(path, kMaxYamlBytes), path);  // regular files only, size-capped
}

YamlNode YamlNode::parse(const std::string& text, const std::string& name) {
  if (text.size() > kMaxYamlBytes)
    throw ConfigError(name, 0, "", "", "larger than " + std::to_string(kMaxYamlBytes) + " bytes");
  check_flow_depth(text, name);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name, e.mark.is_null() ? 0 : e.mark.line + 1, "", "", "YAML syntax error: " + e.msg);
  }
  long visited = 0;
  check_tree(root, name, "", 0, visited);
  return YamlNode(root, name, "");
}

YamlNode::YamlNode(const YAML::Node& node, std::string file, std::string path)
    : node_(node), file_(std::move(file)), path_(std::move(path)) {}

int YamlNode::line() const {
  if (!node_.IsDefined()) return 0;
  const YAML::Mark m = node_.Mark();
  return m.is_null() ? 0 : m.line + 1;
}

std::string YamlNode::scalar_text() const {
  if (node_.IsScalar()) return node_.Scalar();
  if (node_.IsSequence()) return "<sequence>";
  if (node_.IsMap()) return "<mapping>";
  return "";
}

ConfigError YamlNode::error(const std::string& problem) const {
  return ConfigError(file_, line(), path_, scalar_text(), problem);
}

bool YamlNode::has(std::string_view key) const { return node_.IsMap() && node_[std::string(key)].IsDefined(); }

YamlNode YamlNode::at(std::string_view key) const {
  if (!node_.IsMap()) throw error("expected a mapping with key '" + std::string(key) + "'");
  YAML::Node child = node_[std::string(key)];
  if (!child.IsDefined()) {
    throw ConfigError(file_, line(), child_path(path_, key), "", "required field is missing");
  }
  return YamlNode(child, file_, child_path(path_, key));
}

YamlNode YamlNode::operator[](std::size_t index) const {
  if (!node_.IsSequence()) throw error("expected a sequence");
  if (index >= node_.size()) throw error("has no element " + std::to_string(index));
  return YamlNode(node_[index], file_, path_ + "[" + std::to_string(index) + "]");
}

std::vector<YamlNode> YamlNode::items() const {
  if (!node_.IsSequence()) throw error("expected a sequence");
  std::vector<YamlNode> out;
  for (std::size_t i = 0; i < node_.size(); ++i) out.push_back((*this)[i]);
  return out;
}

std::vector<std::string> YamlNode::keys() const {
  if (!node_.IsMap()) throw error("expected a mapping");
  std::vector<std::string> out;
  for (const auto& kv : node_) out.push_back(kv.first.as<std::string>());
  return out;
}

double YamlNode::number() const {
  if (!node_.IsScalar()) throw error("expected a number");
  double v = 0.0;
  try {
    v = node_.as<double>();
  } catch (const YAML::Exception&) {
    throw error("expected a number");
  }
  if (!std::isfinite(v)) throw error("must be a finite number");
  return v;
}

double YamlNode::number_or(std::string_view key, double fallback) const {
  return has(key) ? at(key).number() : fallback;
}

double YamlNode::positive(std::string_view key) const {
  YamlNode n = at(key);
  const double v = n.number();
  if (!(v > 0.0)) throw n.error("must be positive");
  return v;
}

double YamlNode::non_negative(std::string_view key) const {
  YamlNode n = at(key);
  const double v = n.number();
  if (v < 0.0) throw n.error("must not be negative");
  return v;
}

long YamlNode::integer() const {
  if (!node_.IsScalar()) throw error("expected an integer");
  try {
    return node_.as<long>();
  } catch (const YAML::Exception&) {
    throw error("expected an integer");
  }
}

long YamlNode::integer_or(std::string_view key, long fallback) const { return has(key) ? at(key).integer() : fallback; }

bool YamlNode::boolean() const {
  if (!node_.IsScalar()) throw error("expected true or false");
  try {
    return node_.as<bool>();
  } catch (const YAML::Exception&) {
    throw error("expected true or false");
  }
}

bool YamlNode::boolean_or(std::string_view key, bool fallback) const { return has(key) ? boolean(key) : fallback; }

std::string YamlNode::string() const {
  if (!node_.IsScalar()) throw error("expected a string");
  return node_.Scalar();
}

std::string YamlNode::string_or(std::string_view key, const std::string& fallback) const {
  return has(key) ? at(key).string() : fallback;
}

std::vector<double> YamlNode::numbers(std::string_view key) const {
  YamlNode n = at(key);
  if (!n.is_sequence()) throw n.error("expected a sequence of numbers");
  std::vector<double> out;
  for (const YamlNode& item : n.items()) out.push_back(item.number());
  return out;
}

std::vector<double> YamlNode::numbers(std::string_view key, std::size_t expected_size) const {
  std::vector<double> out = numbers(key);
  if (out.size() != expected_size) {
    throw at(key).error("expected " + std::to_string(expected_size) + " numbers, got " + std::to_string(out.size()));
  }
  return out;
}

namespace {
template <class Names>
std::string name_list(const Names& names) {
  std::string list;
  for (const auto& a : names) {
    if (!list.empty()) list.append(", ");
    list.append(a);
  }
  return list;
}
}  // namespace

template <class Names>
void YamlNode::check_keys(const Names& allowed) const {
  if (!node_.IsMap()) throw error("expected a mapping");
  for (const auto& kv : node_) {
    const std::string key = kv.first.as<std::string>();
    if (std::find(allowed.begin(), allowed.end(), key) == allowed.end()) {
      const YAML::Mark m = kv.first.Mark();
      throw ConfigError(file_, m.is_null() ? 0 : m.line + 1, child_path(path_, key), "",
                        "unknown key (allowed: " + name_list(allowed) + ")");
    }
  }
}

void YamlNode::only_keys(std::initializer_list<std::string_view> allowed) const { check_keys(allowed); }
void YamlNode::only_keys(std::span<const std::string> allowed) const { check_keys(allowed); }

}  // namespace armbench
