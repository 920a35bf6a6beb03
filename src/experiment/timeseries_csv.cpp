#include "experiment/timeseries_csv.hpp"

#include <charconv>
#include <fstream>
#include <stdexcept>

namespace armbench::experiment {

namespace {
void append_fixed(std::string& line, double v) {
  char buf[64];
  const auto res = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, 6);
  line.push_back(',');
  line.append(buf, res.ptr);
}
}  // namespace

void write_timeseries_csv(const std::filesystem::path& file, const CycleRecord& r) {
  std::string text = timeseries_header(r.cartesian) + "\n";
  text.reserve(r.size() * (r.cartesian ? 700 : 600));
  std::string line;
  for (std::size_t k = 0; k < r.size(); ++k) {
    line.clear();
    char buf[64];
    const auto res = std::to_chars(buf, buf + sizeof buf, r.t[k], std::chars_format::fixed, 6);
    line.append(buf, res.ptr);
    for (std::size_t j = 0; j < kNumJoints; ++j) {
      append_fixed(line, r.reference[k][j]);
      append_fixed(line, r.measured[k][j]);
      append_fixed(line, r.reference[k][j] - r.measured[k][j]);
      append_fixed(line, r.command[k][j]);
      append_fixed(line, r.fuzzy[k][j]);
      append_fixed(line, r.network[k][j]);
    }
    if (r.cartesian) {
      for (std::size_t a = 0; a < 3; ++a) {
        append_fixed(line, r.tool_reference[k][a]);
        append_fixed(line, r.tool_measured[k][a]);
        append_fixed(line, r.tool_reference[k][a] - r.tool_measured[k][a]);
      }
    }
    text += line;
    text += '\n';
  }
  std::ofstream out(file, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << text;
  if (!out) throw std::runtime_error("error writing " + file.string());
}

}  // namespace armbench::experiment
