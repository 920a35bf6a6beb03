#include "next_run.hpp"

#include <chrono>
#include <ostream>

#include "common/config_error.hpp"
#include "exit_codes.hpp"
#include "experiment/case_config.hpp"
#include "experiment/output_policy.hpp"
#include "rt_run.hpp"
#include "rt_telemetry.hpp"

namespace armbench::hw {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxParameters = 64;

// JSON is YAML's flow syntax: each value is handed to the case reader as the override's text.
experiment::Overrides overrides_of(const json& body) {
  if (!body.is_object()) throw RunRefused(400, "", "the request body must be a JSON object");
  for (const auto& [key, value] : body.items())
    if (key != "parameters") throw RunRefused(400, key, "unknown field '" + key + "' (only 'parameters')");
  experiment::Overrides overrides;
  if (!body.contains("parameters")) return overrides;
  const json& p = body["parameters"];
  if (!p.is_object() || p.size() > kMaxParameters)
    throw RunRefused(400, "parameters", "parameters must be an object of at most 64 schema keys");
  for (const auto& [key, value] : p.items()) {
    if (!value.is_number() && !value.is_boolean() && !value.is_string() && !value.is_array())
      throw RunRefused(400, key, key + ": expected a number, true/false, a name or a list");
    overrides.push_back({"parameters." + key, value.dump()});
  }
  return overrides;
}

// Codes after which the next run may start: completed, bad input, a supervisor trip. Not a card
// error, a stuck output, a stop signal or a crash.
bool may_continue(int code) {
  return code == kExitOk || code == kExitBadInput || (code >= kExitSoftLimit && code <= kExitControllerFault);
}

}  // namespace

json NextRunGate::offer(const json& body) {
  const experiment::Overrides overrides = overrides_of(body);
  std::lock_guard<std::mutex> lock(mutex_);
  if (busy_ || pending_) throw RunRefused(409, "", kRunInProgress);
  try {
    experiment::Overrides all = base_;
    all.insert(all.end(), overrides.begin(), overrides.end());
    (void)experiment::load_case(case_file_, all);
  } catch (const ConfigError& e) {
    const std::string field = e.field().starts_with("parameters.") ? e.field().substr(11) : e.field();
    throw RunRefused(400, field, e.what());
  }
  const std::filesystem::path out = out_.string() + "-" + std::to_string(serial_ + 1);
  try {
    experiment::check_output_target(out, experiment::OutputKind::rt, false, {});
  } catch (const experiment::OutputRefused& e) {
    throw RunRefused(409, "", e.what());
  }
  ++serial_;
  pending_ = NextRun{overrides, out};
  busy_ = true;
  wake_.notify_all();
  return {{"out", out.string()}};
}

std::optional<NextRun> NextRunGate::wait(const volatile std::sig_atomic_t& stop) {
  std::unique_lock<std::mutex> lock(mutex_);
  while (!pending_ && stop == 0) wake_.wait_for(lock, std::chrono::milliseconds(100));
  if (stop != 0) return std::nullopt;
  std::optional<NextRun> next = std::move(pending_);
  pending_.reset();
  return next;
}

void NextRunGate::run_ended() {
  std::lock_guard<std::mutex> lock(mutex_);
  busy_ = false;
}

bool NextRunGate::busy() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return busy_;
}

int hold_for_runs(const RtRunOptions& first, RtTelemetry& live, NextRunGate& gate, int code,
                  const volatile std::sig_atomic_t& stop, std::ostream& err) {
  gate.run_ended();
  while (may_continue(code)) {
    const std::optional<NextRun> next = gate.wait(stop);
    if (!next) return code;
    RtRunOptions opt = first;
    opt.overrides.insert(opt.overrides.end(), next->overrides.begin(), next->overrides.end());  // after --set: wins
    opt.out = next->out;
    opt.force = false;
    try {
      code = run_case_on_hardware(opt, stop, err);
    } catch (const std::exception& e) {  // bad input found before the card was opened: nothing moved
      err << "armbench-rt: error: " << e.what() << "\n";
      live.run_ended("failed", e.what(), {});
      code = kExitBadInput;
    }
    gate.run_ended();
  }
  return code;
}

}  // namespace armbench::hw
