#pragma once
// A schema (parameter_schema.hpp) as a markdown table: the parameter reference docs/parameters.md
// and the `armbench params` listing are made of these.
//
// Inputs : a Schema<Config>, the Config whose values are shown (the defaults, or a model file's
//          values), optional extra column (heading + text per parameter), an optional key filter.
// Output : markdown; one row per parameter: key | value | unit | bounds | shape | source | meaning.
//          A PerJoint schema shows one value column per joint (J1..J6) instead of "value".
//          Bounds: the physical range, the work range of counts and durations, the allowed values.
//          Deterministic text (shortest round-trip numbers), so a committed copy can be compared.
#include <functional>
#include <string>

#include "common/parameter_schema.hpp"

namespace armbench::params {

template <class Config>
struct TableColumn {
  std::string heading;
  std::function<std::string(const Parameter<Config>&)> text;
};

namespace table_detail {
std::string cell(std::string_view text);  ///< escapes '|' and line breaks
std::string bounds_text(const Spec& spec, Type type);
std::string unit_text(const Spec& spec);
/// The heading and rule lines: key | (unit | J1..Jn) or (default | unit) | bounds | extra... | source | meaning.
std::string header(std::span<const std::string_view> joint_labels, const std::vector<std::string>& extra);
/// Appends " text |" (escaped) to a row.
void add_cell(std::string& row, std::string_view text);
/// The default column of a scalar or list parameter: value, which joints, set by, required.
std::string default_text(const Spec& spec, Shape shape, const std::string& value);
}  // namespace table_detail

template <class Config>
std::string markdown_table(const Schema<Config>& schema, const Config& values,
                           const std::vector<TableColumn<Config>>& extra = {}, std::string_view filter = {}) {
  using table_detail::add_cell;
  std::vector<std::string> headings;
  headings.reserve(extra.size());
  for (const auto& c : extra) headings.push_back(c.heading);
  std::string out = table_detail::header(schema.joint_labels(), headings);
  for (const Parameter<Config>& p : schema.parameters()) {
    if (!filter.empty() && p.spec.key.find(filter) == std::string::npos) continue;
    std::string row = "|";
    add_cell(row, "`" + p.spec.key + "`");
    if (p.shape == Shape::PerJoint) {
      add_cell(row, table_detail::unit_text(p.spec));
      const std::vector<double> v = p.get(values);
      for (std::size_t j = 0; j < v.size(); ++j)
        add_cell(row, p.applies(j) ? format_value(v[j], p.type, p.spec.choices) : std::string("-"));
    } else {
      add_cell(row, table_detail::default_text(p.spec, p.shape, schema.get_text(values, p.spec.key)));
      add_cell(row, p.spec.unit);
    }
    add_cell(row, table_detail::bounds_text(p.spec, p.type));
    for (const auto& c : extra) add_cell(row, c.text(p));
    add_cell(row, p.spec.source);
    add_cell(row, p.spec.meaning);
    out.append(row).append("\n");
  }
  return out;
}

}  // namespace armbench::params
