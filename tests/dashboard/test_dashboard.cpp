// armbench serve's parts without a network: a record's live sample, and the run request's
// validation (the parameter schema's message for a bad value, nothing written, unknown fields
// refused). The protocol parts (files, framing, schemas) are tested in tests/telemetry.
#include <gtest/gtest.h>

#include <algorithm>

#include <nlohmann/json.hpp>

#include "../experiment/test_support.hpp"
#include "dashboard/record_sample.hpp"
#include "dashboard/run_request.hpp"
#include "experiment/case_config.hpp"
#include "experiment/reference.hpp"
#include "telemetry/live_payloads.hpp"

namespace armbench::dashboard {
namespace {

namespace fs = std::filesystem;
using experiment::testing::scratch;
using experiment::testing::source_dir;
using experiment::testing::write_text;
using nlohmann::json;

TEST(RecordSample, TheLastSampleOfARecordWithItsErrorAndForwardKinematicsToolPoints) {
  experiment::CycleRecord rec;
  rec.controller = "sofc";
  rec.cycle = 2;
  rec.t = {0.0, 0.005};
  rec.reference = {{}, {1, 2, 3, 4, 5, 6}};
  rec.measured = {{}, {1, 1, 1, 1, 1, 1}};
  rec.command = rec.fuzzy = rec.network = rec.measured;
  const telemetry::LiveSample s = live_sample(rec, 10);
  EXPECT_EQ(s.controller_name(), "sofc");
  EXPECT_EQ(s.cycle, 2);
  EXPECT_EQ(s.k, 1u);
  EXPECT_EQ(s.samples, 10u);
  EXPECT_EQ(s.t, 0.005);
  EXPECT_EQ(json::parse(telemetry::tracking_error_payload(s))["error"][5], 5.0);  // e = theta_r - theta_y
  // Case 1 records no tool point: both come from forward kinematics of the joints.
  ASSERT_TRUE(s.has_tool);
  EXPECT_EQ(s.tool_reference, experiment::tool_point_mm(rec.reference.back()));
  EXPECT_EQ(s.tool_measured, experiment::tool_point_mm(rec.measured.back()));
  EXPECT_NE(s.tool_reference, s.tool_measured);
}

ServeDirs dirs(const fs::path& runs) {
  return {source_dir() / "experiments", source_dir() / "results", runs, source_dir() / "web"};
}

RequestError refused(const json& body, const ServeDirs& d) {
  try {
    plan_run(body, d, 1);
  } catch (const RequestError& e) {
    return e;
  }
  ADD_FAILURE() << "accepted: " << body.dump();
  return RequestError("", "");
}

TEST(RunRequest, AnInvalidParameterNamesItsFieldAndBoundAndLeavesNothing) {
  const fs::path runs = scratch("request_invalid") / "runs";
  const RequestError e =
      refused({{"case", "case2"}, {"parameters", {{"sofc.gamma", {-1, 0.7, 0.7, 0.7, 0.7}}}}}, dirs(runs));
  EXPECT_EQ(e.field(), "sofc.gamma");
  EXPECT_NE(std::string(e.what()).find("[0, inf)"), std::string::npos) << e.what();
  EXPECT_TRUE(!fs::exists(runs) || fs::is_empty(runs));
}

TEST(RunRequest, RefusesUnknownFieldsBadNamesAndCrossFieldViolations) {
  const fs::path runs = scratch("request_refused") / "runs";
  const ServeDirs d = dirs(runs);
  EXPECT_EQ(refused({{"case", "case2"}, {"sped", 10}}, d).field(), "sped");
  EXPECT_EQ(refused({{"case", "../experiments/case2"}}, d).field(), "case");
  EXPECT_EQ(refused({{"case", "nosuchcase"}}, d).field(), "case");
  EXPECT_EQ(refused({{"case", "case2"}, {"speed", 0}}, d).field(), "speed");
  EXPECT_EQ(refused({{"case", "case2"}, {"controllers", {"sofc", "sofc"}}}, d).field(), "controllers");
  EXPECT_EQ(refused({{"case", "case2"}, {"parameters", {{"sofc.nosuch", 1}}}}, d).field(), "sofc.nosuch");
  EXPECT_EQ(refused({{"case", "case2"}, {"parameters", {{"sofc.gamma", "abc"}}}}, d).field(), "sofc.gamma");
  EXPECT_EQ(refused({{"case", "case2"}, {"initial_state", "run:../x"}}, d).field(), "initial_state");
  // mu_initial outside [mu_min, mu_max]: a rule across fields, found by the case reader.
  const RequestError cross = refused({{"case", "case2"}, {"parameters", {{"rbfn.mu_initial", 1e9}}}}, d);
  EXPECT_NE(std::string(cross.what()).find("mu"), std::string::npos) << cross.what();
  EXPECT_TRUE(!fs::exists(runs) || fs::is_empty(runs));
}

TEST(RunRequest, AValidRequestWritesACaseFileThatArmbenchRunReadsBack) {
  const fs::path runs = scratch("request_valid") / "runs";
  const RunPlan plan = plan_run({{"case", "case2"},
                                 {"controllers", {"sfrbfnc"}},
                                 {"speed", 10},
                                 {"cycles", 2},
                                 {"parameters", {{"sofc.gamma", {0.5, 0.6, 0.7, 0.8, 0.9}}, {"rbfn.eta", 5}}}},
                                dirs(runs), 1);
  EXPECT_EQ(plan.id, "case2-0001");
  EXPECT_EQ(plan.speed, 10.0);
  EXPECT_EQ(plan.options.cycles, 2);
  EXPECT_FALSE(plan.options.initial_state_dir);
  const experiment::CaseConfig cfg = experiment::load_case(plan.case_file, plan.options.overrides);
  const auto& c = cfg.find("sfrbfnc")->config;
  EXPECT_EQ(c.sofc.gamma, (std::vector<double>{0.5, 0.6, 0.7, 0.8, 0.9}));
  EXPECT_EQ(c.rbfn.eta, 5.0);
  EXPECT_TRUE(cfg.initial_state_from.empty());
  EXPECT_EQ(plan.options.argv[1], "run");  // the manifest's argv repeats it with armbench run --set
  EXPECT_NE(std::find(plan.options.argv.begin(), plan.options.argv.end(), "parameters.rbfn.eta=5"),
            plan.options.argv.end());
  // The next request gets the next free id.
  EXPECT_EQ(plan_run({{"case", "case2"}}, dirs(runs), 1).id, "case2-0002");
}

// Issue 15: the paper's parameters per controller. controllers.<name>.<key> is that controller's
// own value (it wins over the case-wide one), checked by the schema under the request's key.
TEST(RunRequest, APerControllerParameterReachesOnlyThatController) {
  const fs::path runs = scratch("request_own") / "runs";
  const RunPlan plan = plan_run(
      {{"case", "case2"},
       {"controllers", {"sofc", "sfrbfnc"}},
       {"parameters",
        {{"sofc.gamma", {0.5, 0.5, 0.5, 0.5, 0.5}}, {"controllers.sfrbfnc.sofc.gamma", {0.9, 0.8, 0.7, 0.6, 0.5}}}}},
      dirs(runs), 1);
  const experiment::CaseConfig cfg = experiment::load_case(plan.case_file, plan.options.overrides);
  EXPECT_EQ(cfg.find("sfrbfnc")->config.sofc.gamma, (std::vector<double>{0.9, 0.8, 0.7, 0.6, 0.5}));
  EXPECT_EQ(cfg.find("sofc")->config.sofc.gamma, (std::vector<double>{0.5, 0.5, 0.5, 0.5, 0.5}));
  EXPECT_NE(std::find(plan.options.argv.begin(), plan.options.argv.end(),
                      "controllers.sfrbfnc.sofc.gamma=[0.9, 0.8, 0.7, 0.6, 0.5]"),
            plan.options.argv.end())
      << "the shortest form of each number";
  const ServeDirs d = dirs(scratch("request_own_bad") / "runs");
  const RequestError bound = refused({{"case", "case2"}, {"parameters", {{"controllers.sofc.sofc.gamma", -1}}}}, d);
  EXPECT_EQ(bound.field(), "controllers.sofc.sofc.gamma");
  EXPECT_NE(std::string(bound.what()).find("[0, inf)"), std::string::npos) << bound.what();
  EXPECT_EQ(refused({{"case", "case2"}, {"parameters", {{"controllers.nosuch.sofc.gamma", 1}}}}, d).field(),
            "controllers.nosuch.sofc.gamma");
  EXPECT_EQ(refused({{"case", "case2"}, {"parameters", {{"controllers.sofc", 1}}}}, d).field(), "controllers.sofc");
}

TEST(RunRequest, TheFormOffersEachControllerTheParametersItsKindUses) {
  const json d = case_description(dirs(scratch("describe_own") / "runs"), "case2");
  auto keys = [&](const std::string& controller) {
    std::vector<std::string> k;
    for (const json& p : d["controller_parameters"][controller]) k.push_back(p["key"]);
    return k;
  };
  auto has = [](const std::vector<std::string>& k, const char* key) {
    return std::find(k.begin(), k.end(), key) != k.end();
  };
  EXPECT_TRUE(has(keys("sfrbfnc"), "rbfn.eta") && has(keys("sfrbfnc"), "sofc.gamma"));
  EXPECT_FALSE(has(keys("sofc"), "rbfn.eta"));
  EXPECT_TRUE(has(keys("sofc"), "sofc.varsigma") && has(keys("sofc"), "flc.beta_error"));
  EXPECT_FALSE(has(keys("pid"), "sofc.gamma") || has(keys("pid"), "flc.beta_error"));
  EXPECT_TRUE(has(keys("pid"), "pid.kp"));
  EXPECT_EQ(d["parameters"].size(), 13u) << "the case-wide table keeps every form key";
}

}  // namespace
}  // namespace armbench::dashboard
