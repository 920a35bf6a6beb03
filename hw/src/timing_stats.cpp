#include "timing_stats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "experiment/results_format.hpp"

namespace armbench::hw {

TimingRecorder::TimingRecorder(std::size_t capacity, std::int64_t nominal_period_ns)
    : nominal_ns_(nominal_period_ns), wake_(capacity), latency_(capacity), exec_(capacity), overrun_(capacity) {}

bool TimingRecorder::record(std::int64_t wake_ns, std::int64_t end_ns, std::int64_t next_deadline_ns) noexcept {
  const bool overran = end_ns > next_deadline_ns;
  if (count_ < wake_.size()) {
    wake_[count_] = wake_ns;
    latency_[count_] = wake_ns - (next_deadline_ns - nominal_ns_);
    exec_[count_] = end_ns - wake_ns;
    overrun_[count_] = overran ? 1 : 0;
    ++count_;
  }
  return overran;
}

StatSummary summarize(std::vector<double> v) {
  StatSummary s;
  s.samples = v.size();
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / v.size();
  double ss = 0;
  for (double x : v) ss += (x - s.mean) * (x - s.mean);
  s.std = v.size() > 1 ? std::sqrt(ss / (v.size() - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  s.min = v.front();
  s.max = v.back();
  // Nearest rank: the smallest value with at least 99 % of the samples at or below it.
  const std::size_t rank = static_cast<std::size_t>(std::ceil(0.99 * v.size()));
  s.p99 = v[std::max<std::size_t>(rank, 1) - 1];
  return s;
}

TimingSummary TimingRecorder::summary() const {
  TimingSummary t;
  t.nominal_period_us = nominal_ns_ / 1e3;
  std::vector<double> period, jitter, latency, exec, rate;
  for (std::size_t k = 0; k < count_; ++k) {
    exec.push_back(exec_[k] / 1e3);
    latency.push_back(latency_[k] / 1e3);
    if (k > 0) {
      const double p = (wake_[k] - wake_[k - 1]) / 1e3;
      period.push_back(p);
      jitter.push_back(std::abs(p - t.nominal_period_us));
      rate.push_back(1e6 / p);
    }
  }
  t.period = summarize(period);
  t.jitter = summarize(jitter);
  t.latency = summarize(latency);
  t.execution = summarize(exec);
  t.rate = summarize(rate);
  std::size_t run = 0;
  for (std::size_t k = 0; k < count_; ++k) {
    if (overrun_[k]) {
      ++t.overruns;
      t.max_consecutive_overruns = std::max(t.max_consecutive_overruns, ++run);
    } else {
      run = 0;
    }
  }
  return t;
}

namespace {
void row(std::ofstream& out, const char* name, const StatSummary& s, std::size_t overruns, const char* unit = "us") {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s,%s,%zu,%.3f,%.3f,%.3f,%.3f,%.3f,%zu\n", name, unit, s.samples, s.mean, s.std,
                s.min, s.max, s.p99, overruns);
  out << buf;
}
}  // namespace

void TimingRecorder::write_summary_csv(const std::filesystem::path& file) const {
  const TimingSummary t = summary();
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << experiment::kTimingHeader << "\n";
  row(out, "period", t.period, t.overruns);
  row(out, "period_jitter_abs", t.jitter, t.overruns);
  row(out, "wake_latency", t.latency, t.overruns);
  row(out, "execution", t.execution, t.overruns);
  row(out, "rate", t.rate, t.overruns, "Hz");
}

void TimingRecorder::write_cycles_csv(const std::filesystem::path& file) const {
  std::ofstream out(file);
  if (!out) throw std::runtime_error("cannot write " + file.string());
  out << experiment::kTimingCyclesHeader << "\n";
  char buf[128];
  for (std::size_t k = 0; k < count_; ++k) {
    const double period = k > 0 ? (wake_[k] - wake_[k - 1]) / 1e3 : 0.0;
    std::snprintf(buf, sizeof buf, "%zu,%.6f,%.3f,%.3f,%.3f,%d\n", k, (wake_[k] - wake_[0]) / 1e9, period,
                  latency_[k] / 1e3, exec_[k] / 1e3, int(overrun_[k]));
    out << buf;
  }
}

}  // namespace armbench::hw
