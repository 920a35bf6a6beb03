// make_controller(): names, defaults (Table 2), and configuration errors naming the field.
#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

#include "control/controller_factory.hpp"

using namespace armbench::control;

namespace {
std::string error_of(const ControllerConfig& cfg) {
  try {
    validate(cfg);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(Factory, NamesRoundTrip) {
  for (const char* n : {"flc", "sofc", "sfrbfnc", "pid", "hfnc"}) {
    const auto kind = parse_controller_kind(n);
    ASSERT_TRUE(kind.has_value()) << n;
    EXPECT_EQ(to_string(*kind), n);
    ControllerConfig cfg;
    cfg.kind = *kind;
    auto c = make_controller(cfg);
    EXPECT_EQ(c->name(), n);
    EXPECT_EQ(c->num_joints(), 6u);
  }
  EXPECT_FALSE(parse_controller_kind("SOFC").has_value());
}

TEST(Factory, DefaultsAreThePapersValues) {
  const ControllerConfig cfg;
  EXPECT_EQ(cfg.flc.beta_error, (std::vector<double>{100, 10, 50, 10, 10}));
  EXPECT_EQ(cfg.flc.beta_error_change, (std::vector<double>{1, 0.5, 0.8, 2, 2}));
  EXPECT_EQ(cfg.flc.beta_output, (std::vector<double>{0.5, 0.5, 0.5, 0.3, 1}));
  EXPECT_EQ(cfg.sofc.gamma, (std::vector<double>{0.7}));
  EXPECT_EQ(cfg.sofc.varsigma, (std::vector<double>{0.5}));
  EXPECT_EQ(cfg.sofc.forward_gain, 1.0);
  EXPECT_EQ(cfg.rbfn.hidden, 40u);
  EXPECT_EQ(cfg.rbfn.initial_centre, 25.0);
  EXPECT_EQ(cfg.rbfn.initial_width, 20.0);
  EXPECT_EQ(cfg.rbfn.initial_weight, 0.2);
  EXPECT_EQ(cfg.rbfn.mu_initial, 0.01);
  EXPECT_EQ(cfg.rbfn.eta, 10.0);
  EXPECT_EQ(cfg.sample_period, 0.005);
}

TEST(Factory, InconsistentConfigurationsNameTheField) {
  ControllerConfig cfg;
  cfg.flc.beta_error = {1, 2, 3};
  EXPECT_NE(error_of(cfg).find("flc.beta_error"), std::string::npos) << error_of(cfg);
  cfg = {};
  cfg.sofc.varsigma = {0.5, 0.5, 1.5, 0.5, 0.5};
  EXPECT_NE(error_of(cfg).find("sofc.varsigma[2]"), std::string::npos) << error_of(cfg);
  cfg = {};
  cfg.rbfn.eta = 1.0;
  EXPECT_NE(error_of(cfg).find("rbfn.eta"), std::string::npos);
  cfg = {};
  cfg.paper_joints = 7;
  EXPECT_NE(error_of(cfg).find("paper_joints"), std::string::npos);
  cfg = {};
  cfg.safety.voltage_max = -20;
  EXPECT_NE(error_of(cfg).find("safety.voltage_max"), std::string::npos);
  cfg = {};
  cfg.pid.kp = {1, 1, 1, 1, 1};  // 5 values for 6 joints
  EXPECT_NE(error_of(cfg).find("pid.kp"), std::string::npos);
  cfg = {};
  cfg.flc.beta_output[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(error_of(cfg).find("flc.beta_output[0]"), std::string::npos);
  EXPECT_THROW(make_controller(cfg), std::invalid_argument);
}
