#include "experiment/timeseries_csv.hpp"

#include <fstream>
#include <stdexcept>

#include "common/number_format.hpp"

namespace armbench::experiment {

namespace {
void append_fixed(std::string& line, double v) {
  line.push_back(',');
  append_fixed6(line, v);  // checked (common/number_format.hpp)
}
}  // namespace

void write_timeseries_csv(const std::filesystem::path& file, const CycleRecord& r) {
  std::string text = timeseries_header(r.cartesian) + "\n";
  text.reserve(r.size() * (r.cartesian ? 700 : 600));
  std::string line;
  for (std::size_t k = 0; k < r.size(); ++k) {
    line.clear();
    append_fixed6(line, r.t[k]);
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
  out.close();
  if (!out) throw std::runtime_error("error writing " + file.string() + " (disk full?)");
}

}  // namespace armbench::experiment
