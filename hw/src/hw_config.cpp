#include "hw_config.hpp"

#include <filesystem>
#include <numbers>
#include <optional>
#include <set>

#include "common/strict_yaml.hpp"
#include "common/units.hpp"
#include "model/actuator_model.hpp"

namespace armbench::hw {

namespace {

// The card's channel counts (pci8136.h; this layer does not include the vendor header).
constexpr long kCardDaChannels = 6;
constexpr long kCardAdChannels = 6;

long integer_in(const YamlNode& n, const char* key, long lo, long hi, long fallback) {
  if (!n.has(key)) return fallback;
  const YamlNode c = n.at(key);
  const long v = c.integer();
  if (v < lo || v > hi) {
    std::string range = "must be in ";
    range.append(std::to_string(lo)).append(" .. ").append(std::to_string(hi));
    throw c.error(range);
  }
  return v;
}

// card, actuators (resolved against the config's directory), multiplier, watchdog, realtime.
std::optional<model::ActuatorSet> read_card_keys(const YamlNode& root, const std::string& path, HwConfig& c) {
  c.card = static_cast<int>(integer_in(root, "card", 0, 3, 0));
  std::optional<model::ActuatorSet> actuators;
  if (root.has("actuators")) {
    const std::filesystem::path p(root.string("actuators"));
    c.actuators = (p.is_absolute() ? p : std::filesystem::absolute(path).parent_path() / p).lexically_normal().string();
    actuators = model::load_actuators(c.actuators);
  }
  c.encoder_multiplier = static_cast<int>(integer_in(root, "encoder_multiplier", 1, 4, 4));
  if (c.encoder_multiplier == 3) throw root.at("encoder_multiplier").error("must be 1, 2 or 4");
  c.clear_counters_at_start = root.boolean_or("clear_counters_at_start", false);
  c.max_consecutive_overruns = static_cast<int>(integer_in(root, "max_consecutive_overruns", 1, 1000000, 5));
  if (root.has("realtime")) {
    const YamlNode rt = root.at("realtime");
    rt.only_keys({"priority", "lock_memory"});
    c.rt_priority = static_cast<int>(integer_in(rt, "priority", 1, 99, 80));
    c.lock_memory = rt.boolean_or("lock_memory", true);
  }
  return actuators;
}

// readback: {ad_channels: 6 A/D inputs or -1, each used once; tolerance > 0}.
void read_readback(const YamlNode& root, HwConfig& c) {
  if (!root.has("readback")) return;
  const YamlNode rb = root.at("readback");
  rb.only_keys({"ad_channels", "tolerance"});
  const YamlNode channels = rb.at("ad_channels");
  const std::vector<YamlNode> items = channels.items();
  if (static_cast<long>(items.size()) != kCardDaChannels)
    throw channels.error("needs one entry per D/A channel (" + std::to_string(kCardDaChannels) + ", -1 = not wired)");
  std::set<long> used;
  for (const YamlNode& item : items) {
    const long ad = item.integer();
    if (ad < -1 || ad >= kCardAdChannels)
      throw item.error("must be an A/D input 0 .. " + std::to_string(kCardAdChannels - 1) + " or -1");
    if (ad >= 0 && !used.insert(ad).second) throw item.error("A/D input used twice");
    c.readback_ad.push_back(static_cast<int>(ad));
  }
  if (rb.has("tolerance")) c.readback_tolerance = rb.positive("tolerance");
}

// start_tolerance: one value for every axis, or one per axis.
std::vector<double> read_start_tolerance(const YamlNode& root, std::size_t axes) {
  std::vector<double> start_tol;
  if (!root.has("start_tolerance")) return start_tol;
  const YamlNode st = root.at("start_tolerance");
  if (st.is_sequence()) {
    start_tol = root.numbers("start_tolerance", axes);
  } else {
    start_tol.assign(axes, root.positive("start_tolerance"));
  }
  for (double v : start_tol)
    if (v <= 0) throw st.error("must be > 0");
  return start_tol;
}

// Counts per joint unit = encoder counts per motor radian x motor radians per joint unit (gear
// ratio, or 2 pi N / lead for the slide), converted to mm / deg, at our multiplier.
double counts_from_actuator(const model::ActuatorSpec& s, int multiplier) {
  const double per_si = s.counts_per_motor_rad() * s.ratio() * multiplier / s.quadrature;
  return per_si * units::si_per_controller_unit(s.kind);
}

AxisConfig read_axis(const YamlNode& a, std::size_t i, const std::optional<model::ActuatorSet>& actuators,
                     int multiplier) {
  a.only_keys({"name", "encoder", "dac", "counts_per_unit", "encoder_zero", "volt_sign", "soft_lower", "soft_upper",
               "max_tracking_error", "max_speed"});
  AxisConfig ax;
  std::string default_name = "J";
  default_name.append(std::to_string(i + 1));  // (append: GCC 12 -Wrestrict false positive on operator+)
  ax.name = a.string_or("name", default_name);
  ax.encoder = static_cast<int>(a.integer("encoder"));
  ax.dac = static_cast<int>(a.integer("dac"));
  if (a.has("counts_per_unit")) {
    ax.counts_per_unit = a.positive("counts_per_unit");
  } else if (actuators && i < actuators->size()) {
    ax.counts_per_unit = counts_from_actuator((*actuators)[i], multiplier);
  } else {
    throw a.error("needs counts_per_unit (or a top-level 'actuators' file to derive it from)");
  }
  ax.encoder_zero = a.number_or("encoder_zero", 0.0);
  ax.volt_sign = a.number_or("volt_sign", 1.0);
  if (ax.volt_sign != 1.0 && ax.volt_sign != -1.0) throw a.at("volt_sign").error("must be 1 or -1");
  ax.soft_lower = a.number("soft_lower");
  ax.soft_upper = a.number("soft_upper");
  if (ax.soft_lower >= ax.soft_upper) throw a.at("soft_upper").error("must be greater than soft_lower");
  ax.max_tracking_error = a.positive("max_tracking_error");
  ax.max_speed = a.positive("max_speed");
  return ax;
}

}  // namespace

HwConfig load_hw_config(const std::string& path) { return read_hw_config(YamlNode::load_file(path), path); }

HwConfig read_hw_config(const YamlNode& root, const std::string& path) {
  if (!root.is_map()) throw root.error("expected a mapping");
  root.only_keys({"card", "actuators", "encoder_multiplier", "clear_counters_at_start", "start_tolerance",
                  "max_consecutive_overruns", "realtime", "readback", "axes"});
  HwConfig c;
  c.source_file = path;
  const std::optional<model::ActuatorSet> actuators = read_card_keys(root, path, c);
  read_readback(root, c);
  const YamlNode axes = root.at("axes");
  const std::vector<YamlNode> items = axes.items();
  if (items.empty()) throw axes.error("needs one entry per joint");
  const std::vector<double> start_tol = read_start_tolerance(root, items.size());
  // The axis count is NOT limited here: a config for more axes than the card has is rejected by
  // the hardware seam once the card is open (before any voltage is written), with the card's counts.
  for (std::size_t i = 0; i < items.size(); ++i) {
    AxisConfig ax = read_axis(items[i], i, actuators, c.encoder_multiplier);
    if (!start_tol.empty()) ax.start_tolerance = start_tol[i];
    c.axes.push_back(ax);
  }
  return c;
}

}  // namespace armbench::hw
