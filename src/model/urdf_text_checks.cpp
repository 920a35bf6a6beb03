#include "model/urdf_text_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <map>
#include <optional>
#include <set>
#include <string_view>
#include <utility>
#include <vector>

#include "common/config_error.hpp"

namespace armbench::model {
namespace {

// Comments, declarations and CDATA are markup; "<a/>" does not nest.
enum class XmlTag { open, close, self_closing, markup, unterminated };

// The tag starting with '<' at `i` and where it ends (comments, CDATA, declarations are markup).
XmlTag classify_tag(const std::string& text, std::size_t i, std::size_t& end) {
  const char next = i + 1 < text.size() ? text[i + 1] : '\0';
  if (next == '!' || next == '?') {
    const char* close = text.compare(i, 4, "<!--") == 0 ? "-->" : text.compare(i, 9, "<![CDATA[") == 0 ? "]]>" : ">";
    end = text.find(close, i + 2);
    return end == std::string::npos ? XmlTag::unterminated : XmlTag::markup;
  }
  end = text.find('>', i + 1);
  if (end == std::string::npos) return XmlTag::unterminated;
  if (next == '/') return XmlTag::close;
  return text[end - 1] == '/' ? XmlTag::self_closing : XmlTag::open;
}

// visit(tag, begin, end, line) for every tag in order ('<' at begin, its '>' at end, line of the
// '<'); stops at an unterminated tag (urdfdom reports it).
template <class Visit>
void for_each_tag(const std::string& text, Visit&& visit) {
  int line = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (text[i] == '\n') ++line;
    if (text[i] != '<') continue;
    std::size_t end = 0;
    const XmlTag tag = classify_tag(text, i, end);
    if (tag == XmlTag::unterminated) return;
    visit(tag, i, end, line);
    for (std::size_t k = i + 1; k < end; ++k) line += text[k] == '\n';
    i = end;
  }
}

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Whether the tag at `begin` is a <name ...> element.
bool tag_is(const std::string& text, std::size_t begin, std::string_view name) {
  const std::size_t after = begin + 1 + name.size();
  return text.compare(begin + 1, name.size(), name) == 0 && after < text.size() &&
         (is_space(text[after]) || text[after] == '/' || text[after] == '>');
}

// The value of attribute `name` of the tag text [begin, end), or nullopt.
std::optional<std::string> attribute(const std::string& text, std::size_t begin, std::size_t end,
                                     std::string_view name) {
  for (std::size_t at = text.find(name, begin); at != std::string::npos && at < end; at = text.find(name, at + 1)) {
    if (!is_space(text[at - 1])) continue;
    std::size_t k = at + name.size();
    while (k < end && is_space(text[k])) ++k;
    if (k >= end || text[k] != '=') continue;
    ++k;
    while (k < end && is_space(text[k])) ++k;
    if (k >= end || (text[k] != '"' && text[k] != '\'')) continue;
    const std::size_t close = text.find(text[k], k + 1);
    if (close == std::string::npos || close > end) return std::nullopt;
    return text.substr(k + 1, close - k - 1);
  }
  return std::nullopt;
}

bool is_finite_number(const std::string& s) {
  const char* begin = s.c_str();
  char* stop = nullptr;
  const double v = std::strtod(begin, &stop);
  while (*stop != '\0' && is_space(*stop)) ++stop;
  return stop != begin && *stop == '\0' && std::isfinite(v);
}

}  // namespace

void check_xml_depth(const std::string& text, const std::string& path, int max_depth) {
  int depth = 0;
  for_each_tag(text, [&](XmlTag tag, std::size_t, std::size_t, int line) {
    if (tag == XmlTag::close && depth > 0) --depth;
    if (tag == XmlTag::open && ++depth > max_depth)
      throw ConfigError(
          path, line, "", "",
          "XML elements nested deeper than " + std::to_string(max_depth) + " levels (a URDF nests about 4)");
  });
}

void check_mass_values(const std::string& text, const std::string& path) {
  std::string link = "?";
  for_each_tag(text, [&](XmlTag tag, std::size_t begin, std::size_t end, int line) {
    if (tag != XmlTag::open && tag != XmlTag::self_closing) return;
    if (tag_is(text, begin, "link")) {
      link = attribute(text, begin, end, "name").value_or("?");
    } else if (tag_is(text, begin, "mass")) {
      const std::optional<std::string> value = attribute(text, begin, end, "value");
      if (value && !is_finite_number(*value))
        throw ConfigError(path, line, "link[" + link + "]/inertial/mass", *value, "mass must be a finite number");
    }
  });
}

namespace {

// The links and joints of the text: link names, and per child link the joints naming it with
// their parent link (a joint's <parent link> and <child link>, read inside its element).
struct JointGraph {
  std::set<std::string> links;
  std::map<std::string, std::vector<std::pair<std::string, std::string>>> parents;  ///< child -> (joint, parent)
};

JointGraph read_joint_graph(const std::string& text) {
  JointGraph g;
  std::string joint, parent, child;
  bool in_joint = false;
  for_each_tag(text, [&](XmlTag tag, std::size_t begin, std::size_t end, int) {
    if (tag == XmlTag::close && tag_is(text, begin + 1, "joint") && in_joint) {
      if (!child.empty()) g.parents[child].emplace_back(joint, parent);
      in_joint = false;
    }
    if (tag != XmlTag::open && tag != XmlTag::self_closing) return;
    if (tag_is(text, begin, "link") && !in_joint) g.links.insert(attribute(text, begin, end, "name").value_or(""));
    if (tag_is(text, begin, "joint") && tag == XmlTag::open) {
      in_joint = true;
      joint = attribute(text, begin, end, "name").value_or("");
      parent.clear();
      child.clear();
    }
    if (in_joint && tag_is(text, begin, "parent")) parent = attribute(text, begin, end, "link").value_or("");
    if (in_joint && tag_is(text, begin, "child")) child = attribute(text, begin, end, "link").value_or("");
  });
  return g;
}

}  // namespace

void check_joint_graph(const std::string& text, const std::string& path) {
  const JointGraph g = read_joint_graph(text);
  for (const auto& [child, joints] : g.parents)
    if (joints.size() > 1)
      throw ConfigError(path, 0, "link[" + child + "]", "",
                        "the child of two joints ('" + joints[0].first + "' and '" + joints[1].first +
                            "'): a kinematic loop (a URDF is a tree: every link has one parent joint)");
  // One parent each: following parents from any link must end at a root, not come back.
  std::map<std::string, int> state;  // 1: on the current walk, 2: leads to a root
  for (const std::string& start : g.links) {
    std::vector<std::string> walk;
    for (std::string link = start; state[link] == 0;) {
      state[link] = 1;
      walk.push_back(link);
      const auto it = g.parents.find(link);
      if (it == g.parents.end()) break;
      link = it->second.front().second;
      if (state[link] == 1)
        throw ConfigError(path, 0, "link[" + link + "]", "",
                          "kinematic cycle: following the parent joints from it comes back to it (a URDF is a tree)");
    }
    for (const std::string& l : walk) state[l] = 2;
  }
}

}  // namespace armbench::model
