// The runner's live view (experiment/run_monitor.hpp): a monitor that watches but does not stop
// changes no number (byte-identical outputs), sees every sample and cycle; a monitor that stops
// mid-run leaves a complete output directory of the completed cycles, as `armbench run` writes it.
#include <gtest/gtest.h>

#include <atomic>
#include <nlohmann/json.hpp>

#include "../experiment/test_support.hpp"
#include "experiment/case_runner.hpp"
#include "experiment/metrics.hpp"
#include "experiment/output_policy.hpp"

namespace armbench::experiment {
namespace {

using testing::read_text;
using testing::scratch;

class CountingMonitor final : public RunMonitor {
 public:
  explicit CountingMonitor(std::size_t stop_after) : stop_after_(stop_after) {}
  bool on_sample(const CycleRecord& rec, std::size_t samples_per_cycle) override {
    EXPECT_EQ(rec.t.size(), rec.measured.size());
    EXPECT_LE(rec.size(), samples_per_cycle);
    per_cycle_ = samples_per_cycle;
    return ++samples_ < stop_after_;
  }
  void on_cycle(const CycleRecord& rec, const std::vector<MetricsRow>& rows) override {
    EXPECT_EQ(rec.size(), per_cycle_);
    EXPECT_FALSE(rows.empty());
    ++cycles_;
  }
  std::atomic<std::size_t> samples_{0}, cycles_{0};
  std::size_t per_cycle_ = 0;

 private:
  std::size_t stop_after_;
};

// Case 2 from the controllers' initial state (the committed file starts from Case 1's).
std::filesystem::path fresh_case2(const std::filesystem::path& dir) {
  std::string t = testing::case_text("case2");
  testing::replace_once(t, "initial_state_from: case1", "");
  testing::write_text(dir / "case2.yaml", t);
  return dir / "case2.yaml";
}

RunOptions options(const std::filesystem::path& out) {
  RunOptions o;
  o.controllers = {"sofc", "sfrbfnc"};
  o.cycles = 2;
  o.quiet = true;
  o.out = out;
  return o;
}

TEST(RunMonitor, WatchingChangesNoNumberAndSeesEverySample) {
  const auto dir = scratch("monitor_watch");
  const auto case2 = fresh_case2(dir);
  run_case(case2, options(dir / "plain"));
  CountingMonitor m(static_cast<std::size_t>(-1));
  RunOptions o = options(dir / "watched");
  o.monitor = &m;
  const CaseResult r = run_case(case2, o);
  EXPECT_FALSE(r.stopped_early);
  EXPECT_EQ(read_text(dir / "plain/metrics.csv"), read_text(dir / "watched/metrics.csv"));
  EXPECT_EQ(read_text(dir / "plain/learned_sfrbfnc.txt"), read_text(dir / "watched/learned_sfrbfnc.txt"));
  EXPECT_EQ(m.cycles_, 4u);                  // 2 controllers x 2 cycles
  EXPECT_EQ(m.samples_, 4u * m.per_cycle_);  // every sample of every cycle
  EXPECT_FALSE(nlohmann::json::parse(read_text(dir / "watched/manifest.json")).contains("stopped_early"));
}

TEST(RunMonitor, StopMidRunWritesTheCompletedCyclesAsArmbenchRunDoes) {
  const auto dir = scratch("monitor_stop");
  const auto case2 = fresh_case2(dir);
  CountingMonitor probe(static_cast<std::size_t>(-1));
  RunOptions o = options(dir / "probe");
  o.controllers = {"sofc"};
  o.cycles = 1;
  o.monitor = &probe;
  run_case(case2, o);
  // One controller, stopped in the middle of its second cycle.
  CountingMonitor stopper(probe.per_cycle_ + probe.per_cycle_ / 2);
  o = options(dir / "stopped");
  o.controllers = {"sofc"};
  o.cycles = 3;
  o.monitor = &stopper;
  const CaseResult r = run_case(case2, o);
  EXPECT_TRUE(r.stopped_early);
  EXPECT_EQ(stopper.cycles_, 1u);
  const nlohmann::json manifest = nlohmann::json::parse(read_text(dir / "stopped/manifest.json"));
  EXPECT_EQ(manifest["armbench_output"], "run");
  EXPECT_TRUE(manifest["stopped_early"].get<bool>());
  EXPECT_EQ(manifest["completed_cycles"]["sofc"], 1);
  const std::vector<MetricsRow> rows = read_metrics_csv(dir / "stopped/metrics.csv");
  ASSERT_FALSE(rows.empty());
  for (const MetricsRow& row : rows) EXPECT_EQ(row.cycle, 1);
  EXPECT_TRUE(std::filesystem::is_regular_file(dir / "stopped/timeseries_sofc_c1.csv"));
  EXPECT_FALSE(std::filesystem::exists(dir / "stopped/timeseries_sofc_c2.csv"));
  // The learned state is the one after cycle 1: what a one-cycle run writes.
  o = options(dir / "one_cycle");
  o.controllers = {"sofc"};
  o.cycles = 1;
  run_case(case2, o);
  EXPECT_EQ(read_text(dir / "one_cycle/learned_sofc.txt"), read_text(dir / "stopped/learned_sofc.txt"));
  EXPECT_EQ(read_text(dir / "one_cycle/timeseries_sofc_c1.csv"), read_text(dir / "stopped/timeseries_sofc_c1.csv"));
  EXPECT_EQ(recognise_output(dir / "stopped"), OutputKind::run);  // `--force` may replace it, as a run's
}

}  // namespace
}  // namespace armbench::experiment
