#include "experiment/thresholds.hpp"

#include <algorithm>
#include <cstdio>

#include "common/strict_yaml.hpp"
#include "control/controller_kinds.hpp"

namespace armbench::experiment {

namespace {
bool is_metrics_channel(const std::string& c) {
  for (const char* known : {"J1", "J2", "J3", "J4", "J5", "J6", "X", "Y", "Z"})
    if (c == known) return true;
  return false;
}
}  // namespace

Thresholds load_thresholds(const std::filesystem::path& yaml) {
  const YamlNode root = YamlNode::load_file(yaml.string());
  root.only_keys({"margin", "floor", "cases"});
  Thresholds t;
  t.file = yaml.string();
  t.margin = root.positive("margin");
  t.floor = root.non_negative("floor");
  const YamlNode cases = root.at("cases");
  for (const std::string& case_name : cases.keys()) {
    const YamlNode c = cases.at(case_name);
    if (case_name.empty() || case_name.size() > kMaxCaseNameLength)
      throw ConfigError(t.file, c.line(), "cases", case_name.substr(0, kMaxCaseNameLength),
                        "a case name of 1.." + std::to_string(kMaxCaseNameLength) + " characters");
    for (const std::string& controller : c.keys()) {
      const YamlNode e = c.at(controller);
      if (!control::parse_controller_kind(controller))
        throw e.error("unknown controller '" + controller + "' (one of " + control::kind_names() + ")");
      e.only_keys({"cycle", "channels"});
      const long cycle = e.integer("cycle");
      if (cycle < 1 || cycle > 1000) throw e.at("cycle").error("must be an integer in 1..1000 (as in case files)");
      const YamlNode chans = e.at("channels");
      for (const std::string& channel : chans.keys()) {
        const YamlNode b = chans.at(channel);
        if (!is_metrics_channel(channel)) throw b.error("unknown channel '" + channel + "' (J1..J6, X, Y, Z)");
        b.only_keys({"max", "rms"});
        t.entries.push_back(
            {case_name, controller, channel, static_cast<int>(cycle), b.non_negative("max"), b.non_negative("rms")});
      }
    }
  }
  return t;
}

std::vector<ThresholdCheck> check_thresholds(const Thresholds& t, const std::string& case_name,
                                             const std::vector<MetricsRow>& rows) {
  std::vector<ThresholdCheck> out;
  for (const ThresholdEntry& e : t.entries) {
    if (e.case_name != case_name) continue;
    ThresholdCheck c{e};
    if (const MetricsRow* r = find_metric(rows, e.controller, e.cycle, e.channel)) {
      c.found = true;
      c.max_value = r->max_abs_error;
      c.rms_value = r->rms_error;
    }
    out.push_back(c);
  }
  return out;
}

std::string format_threshold_table(const std::vector<ThresholdCheck>& checks) {
  std::string s;
  char buf[256];
  std::snprintf(buf, sizeof buf, "%-6s %-8s %5s %-4s %12s %12s %12s %12s  %s\n", "case", "ctrl", "cycle", "ch", "max",
                "max_bound", "rms", "rms_bound", "result");
  s += buf;
  for (const ThresholdCheck& c : checks) {
    if (!c.found) {
      std::snprintf(buf, sizeof buf, "%-6s %-8s %5d %-4s %12s %12.6f %12s %12.6f  FAIL (missing)\n",
                    c.entry.case_name.c_str(), c.entry.controller.c_str(), c.entry.cycle, c.entry.channel.c_str(), "-",
                    c.entry.max_bound, "-", c.entry.rms_bound);
    } else {
      std::snprintf(buf, sizeof buf, "%-6s %-8s %5d %-4s %12.6f %12.6f %12.6f %12.6f  %s\n", c.entry.case_name.c_str(),
                    c.entry.controller.c_str(), c.entry.cycle, c.entry.channel.c_str(), c.max_value, c.entry.max_bound,
                    c.rms_value, c.entry.rms_bound, c.pass() ? "PASS" : "FAIL");
    }
    s += buf;
  }
  return s;
}

std::string make_thresholds_yaml(const std::vector<CaseMetrics>& cases, double margin, double floor) {
  auto bound = [&](double v) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.6f", std::max(margin * v, floor));
    return std::string(buf);
  };
  char buf[128];
  std::string s =
      "# CI regression bounds (armbench reproduce --write-thresholds). Each bound is\n"
      "# max(margin x the value of an honest run, floor); the gated cycle is each controller's\n"
      "# reported cycle (Case 1: the paper's count, Cases 2-3: 1). Regenerate after an intended change\n"
      "# of the plant or the controllers, and say why in the commit.\n";
  std::snprintf(buf, sizeof buf, "margin: %.3f\nfloor: %.6f\ncases:\n", margin, floor);
  s += buf;
  for (const CaseMetrics& c : cases) {
    s += "  " + c.case_name + ":\n";
    for (const auto& [controller, cycle] : c.reported_cycles) {
      s += "    " + controller + ":\n      cycle: " + std::to_string(cycle) + "\n      channels:\n";
      for (const MetricsRow& r : c.rows) {
        if (r.controller != controller || r.cycle != cycle) continue;
        s += "        " + r.channel + ": {max: " + bound(r.max_abs_error) + ", rms: " + bound(r.rms_error) + "}\n";
      }
    }
  }
  return s;
}

}  // namespace armbench::experiment
