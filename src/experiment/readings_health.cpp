#include "experiment/readings_health.hpp"

#include <algorithm>
#include <cmath>

namespace armbench::experiment {
namespace {

// The thresholds of docs/readings.md, protocol step 3 (fixed before any candidate was run).
constexpr double kActiveGaussian = 1e-6;
constexpr double kMinActiveFraction = 0.99;
constexpr double kSaturationShare = 0.95;
constexpr double kMaxSaturatedFraction = 0.05;
constexpr double kMaxMuAtMaxFraction = 0.05;
constexpr double kMinChange = 1e-3;     // V
constexpr double kMinVariation = 0.10;  // std / RMS
constexpr double kMinRms = 0.01;        // V
constexpr double kMaxPinned = 0.25;

double max_table_difference(const std::vector<control::RuleTable>& a, const std::vector<control::RuleTable>& b) {
  double d = 0.0;
  for (std::size_t t = 0; t < a.size() && t < b.size(); ++t)
    for (std::size_t i = 0; i < a[t].size(); ++i)
      for (std::size_t j = 0; j < a[t][i].size(); ++j) d = std::max(d, std::abs(a[t][i][j] - b[t][i][j]));
  return d;
}

}  // namespace

std::string network_verdict(const HealthFigures& h) {
  if (!h.has_network) return "-";
  std::string failed;
  if (h.active_fraction < kMinActiveFraction) failed += " H1";
  if (h.saturated_fraction > kMaxSaturatedFraction) failed += " H2";
  if (h.widths_at_min > 0) failed += " H3";
  if (h.mu_at_max_fraction > kMaxMuAtMaxFraction) failed += " H4";
  if (h.change_first_last < kMinChange || h.variation_last < kMinVariation) failed += " H5";
  if (h.rms_last < kMinRms) failed += " H6";
  return failed.empty() ? "pass" : "fail" + failed;
}

std::string rules_verdict(const HealthFigures& h) {
  std::string failed;
  if (h.pinned_consequents > kMaxPinned) failed += " S1";
  if (h.table_change_last > h.table_change_first) failed += " S2";
  return failed.empty() ? "pass" : "fail" + failed;
}

HealthRecorder::HealthRecorder(const control::ControllerConfig& cfg, bool has_network)
    : joints_(cfg.paper_joints),
      hidden_(cfg.rbfn.hidden),
      network_(has_network),
      bound_(cfg.rbfn.output_bound),
      mu_max_(cfg.rbfn.mu_max),
      min_width_(cfg.rbfn.min_width),
      consequent_limit_(cfg.sofc.consequent_limit > 0.0 ? cfg.sofc.consequent_limit : cfg.flc.universe_limit) {}

void HealthRecorder::add_sample(const double* u_R, double activity, double mu) {
  ++samples_;
  if (activity > kActiveGaussian) ++active_;
  if (mu >= mu_max_) ++mu_at_max_;
  bool saturated = false;
  for (std::size_t j = 0; j < joints_; ++j) {
    saturated = saturated || std::abs(u_R[j]) >= kSaturationShare * bound_;
    current_.push_back(u_R[j]);
  }
  if (saturated) ++saturated_;
  mu_final_ = mu;
}

void HealthRecorder::end_cycle(const control::NetworkState& network, const std::vector<control::RuleTable>& tables) {
  cycles_.push_back(std::move(current_));
  current_.clear();
  tables_.push_back(tables);
  const auto P = static_cast<std::size_t>(network.theta.size());
  widths_.clear();
  for (std::size_t i = P >= hidden_ ? P - hidden_ : P; i < P; ++i)
    widths_.push_back(network.theta[static_cast<Eigen::Index>(i)]);
}

// H5, H6: the compensation's change from the first cycle to the last, its variation and size.
void HealthRecorder::output_figures(HealthFigures& h) const {
  if (cycles_.empty()) return;
  const std::vector<double>& first = cycles_.front();
  const std::vector<double>& last = cycles_.back();
  double d2 = 0.0;
  for (std::size_t k = 0; k < last.size() && k < first.size(); ++k) d2 += (last[k] - first[k]) * (last[k] - first[k]);
  h.change_first_last = last.empty() ? 0.0 : std::sqrt(d2 / static_cast<double>(last.size()));
  const std::size_t K = joints_ > 0 ? last.size() / joints_ : 0;
  for (std::size_t j = 0; j < joints_ && K > 0; ++j) {
    double sum = 0.0, sum2 = 0.0;
    for (std::size_t k = 0; k < K; ++k) {
      sum += last[k * joints_ + j];
      sum2 += last[k * joints_ + j] * last[k * joints_ + j];
    }
    const double mean = sum / static_cast<double>(K), rms = std::sqrt(sum2 / static_cast<double>(K));
    const double var = std::max(0.0, sum2 / static_cast<double>(K) - mean * mean);
    h.rms_last += rms / static_cast<double>(joints_);
    h.variation_last += (rms > 0.0 ? std::sqrt(var) / rms : 0.0) / static_cast<double>(joints_);
  }
}

// S1, S2: pinned consequents after the last cycle, the table's change in the second and last cycle.
void HealthRecorder::table_figures(HealthFigures& h) const {
  if (tables_.empty()) return;
  std::size_t pinned = 0, total = 0;
  for (const control::RuleTable& t : tables_.back())
    for (const auto& row : t)
      for (double v : row) {
        ++total;
        pinned += std::abs(v) >= consequent_limit_ * (1.0 - 1e-9) ? 1 : 0;
      }
  h.pinned_consequents = total > 0 ? static_cast<double>(pinned) / static_cast<double>(total) : 0.0;
  if (tables_.size() < 2) return;
  h.table_change_first = max_table_difference(tables_[1], tables_[0]);
  h.table_change_last = max_table_difference(tables_.back(), tables_[tables_.size() - 2]);
}

HealthFigures HealthRecorder::figures() const {
  HealthFigures h;
  h.has_network = network_;
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  h.active_fraction = static_cast<double>(active_) / n;
  h.saturated_fraction = static_cast<double>(saturated_) / n;
  h.mu_at_max_fraction = static_cast<double>(mu_at_max_) / n;
  h.mu_final = mu_final_;
  h.min_width = widths_.empty() ? 0.0 : *std::min_element(widths_.begin(), widths_.end());
  for (double w : widths_) h.widths_at_min += w <= min_width_ * (1.0 + 1e-9) ? 1 : 0;
  output_figures(h);
  table_figures(h);
  return h;
}

}  // namespace armbench::experiment
