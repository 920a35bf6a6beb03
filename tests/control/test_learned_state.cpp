// Learned state: save then load into a fresh controller reproduces the next outputs exactly;
// malformed text is rejected without changing anything.
#include <gtest/gtest.h>

#include <array>
#include <sstream>

#include "control/controller_factory.hpp"
#include "controller_fixtures.hpp"

using namespace armbench::control;
using namespace armbench::control::test_support;

class LearnedStateTest : public ::testing::TestWithParam<ControllerKind> {};

TEST_P(LearnedStateTest, SaveLoadRoundTripReproducesTheNextOutputsExactly) {
  const ControllerConfig cfg = config_for(GetParam());
  auto a = make_controller(cfg);
  std::array<double, 6> r{}, y{}, ua{}, ub{};
  for (std::int64_t k = 0; k < 500; ++k) {
    stream_sample(k, r, y);
    a->update(k, r, y, ua);
  }
  const std::string text = saved_state(*a);
  auto b = make_controller(cfg);
  std::istringstream in(text);
  b->load_learned_state(in);
  EXPECT_EQ(saved_state(*b), text);
  a->reset();  // a new cycle on both: same learned state, same dynamic state
  b->reset();
  for (std::int64_t k = 0; k < 300; ++k) {
    stream_sample(k + 77, r, y);
    a->update(k, r, y, ua);
    b->update(k, r, y, ub);
    for (int i = 0; i < 6; ++i) ASSERT_EQ(ua[i], ub[i]) << "k " << k << " joint " << i;
  }
}

TEST_P(LearnedStateTest, LearningChangesTheStateForLearningKinds) {
  const ControllerConfig cfg = config_for(GetParam());
  auto a = make_controller(cfg);
  const std::string initial = saved_state(*a);
  std::array<double, 6> r{}, y{}, u{};
  for (std::int64_t k = 0; k < 50; ++k) {
    stream_sample(k, r, y);
    a->update(k, r, y, u);
  }
  EXPECT_EQ(saved_state(*a) != initial, learns(GetParam()));
}

TEST_P(LearnedStateTest, MalformedTextThrowsAndChangesNothing) {
  const ControllerConfig cfg = config_for(GetParam());
  auto a = make_controller(cfg);
  std::array<double, 6> r{}, y{}, u{};
  for (std::int64_t k = 0; k < 50; ++k) {
    stream_sample(k, r, y);
    a->update(k, r, y, u);
  }
  const std::string good = saved_state(*a);
  auto b = make_controller(cfg);
  const std::string pristine = saved_state(*b);
  // Truncated, a value replaced by "nan", wrong header.
  const std::string bad[] = {good.substr(0, good.size() / 2), std::string("bogus ") + good,
                             good.substr(0, good.rfind(' ', good.size() - 6)) + " nan\nend\n"};
  for (const std::string& text : bad) {
    std::istringstream in(text);
    EXPECT_THROW(b->load_learned_state(in), std::runtime_error);
    EXPECT_EQ(saved_state(*b), pristine);
  }
  // Another controller kind's state is refused.
  auto other =
      make_controller(config_for(GetParam() == ControllerKind::Sofc ? ControllerKind::Sfrbfnc : ControllerKind::Sofc));
  std::istringstream in(saved_state(*other));
  EXPECT_THROW(b->load_learned_state(in), std::runtime_error);
}

INSTANTIATE_TEST_SUITE_P(AllKinds, LearnedStateTest, ::testing::ValuesIn(kAllKinds),
                         [](const auto& info) { return std::string(to_string(info.param)); });

// Values outside the ranges training keeps them in are refused, and nothing may follow `end`
// (issue 12): each doctored copy of a trained state throws naming the section and the range, and
// leaves the controller's state as it was.
namespace {

// `text` with the first value of section `tag` replaced by `value`.
std::string with_first_value(const std::string& text, const std::string& tag, const std::string& value) {
  std::istringstream in(text);
  std::ostringstream out;
  std::string word;
  bool replace_next = false, skip_count = false;
  while (in >> word) {
    if (skip_count) {
      skip_count = false;
      replace_next = true;
    } else if (replace_next) {
      word = value;
      replace_next = false;
    } else if (word == tag) {
      skip_count = true;
    }
    out << word << '\n';
  }
  return out.str();
}

std::string trained_state(ControllerKind kind) {
  auto a = make_controller(config_for(kind));
  std::array<double, 6> r{}, y{}, u{};
  for (std::int64_t k = 0; k < 200; ++k) {
    stream_sample(k, r, y);
    a->update(k, r, y, u);
  }
  return saved_state(*a);
}

void expect_refused(ControllerKind kind, const std::string& text, const std::string& fragment) {
  auto b = make_controller(config_for(kind));
  const std::string pristine = saved_state(*b);
  std::istringstream in(text);
  try {
    b->load_learned_state(in);
    ADD_FAILURE() << "accepted; expected an error containing '" << fragment << "'";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
  EXPECT_EQ(saved_state(*b), pristine);
}

}  // namespace

TEST(LearnedStateRanges, TheTrainedStatesThemselvesLoad) {
  for (ControllerKind kind : kAllKinds) {
    auto b = make_controller(config_for(kind));
    std::istringstream in(trained_state(kind) + "\n\n  \n");  // trailing white space is fine
    EXPECT_NO_THROW(b->load_learned_state(in)) << to_string(kind);
  }
}

TEST(LearnedStateRanges, AConsequentOutsideTheUniverseIsRefused) {
  // The default universe is +-1 (flc.universe_limit, sofc.consequent_limit 0).
  expect_refused(ControllerKind::Sofc, with_first_value(trained_state(ControllerKind::Sofc), "rule_table_J2", "1.5"),
                 "section 'rule_table_J2': value 0 = 1.5 is outside +-1");
  EXPECT_NO_THROW({
    auto b = make_controller(config_for(ControllerKind::Sofc));
    std::istringstream in(with_first_value(trained_state(ControllerKind::Sofc), "rule_table_J2", "-1"));
    b->load_learned_state(in);
  });
}

TEST(LearnedStateRanges, NetworkValuesOutsideTheirRangesAreRefused) {
  const std::string rbfn = trained_state(ControllerKind::Sfrbfnc);
  expect_refused(ControllerKind::Sfrbfnc, with_first_value(rbfn, "rbfn_theta", "1e300"),
                 "section 'rbfn_theta': value 0 = 1e300 is outside [-1e+06, 1e+06]");
  expect_refused(ControllerKind::Sfrbfnc, with_first_value(rbfn, "rbfn_mu", "1e9"),
                 "section 'rbfn_mu': value 0 = 1e9 is outside [1e-06, 1e+06]");
  expect_refused(ControllerKind::Sfrbfnc, with_first_value(rbfn, "rbfn_mu", "0"), "is outside [1e-06, 1e+06]");
  const std::string hfnc = trained_state(ControllerKind::Hfnc);
  expect_refused(ControllerKind::Hfnc, with_first_value(hfnc, "coupling_theta", "-2e6"), "is outside [-1e+06, 1e+06]");
}

TEST(LearnedStateRanges, AnRbfWidthBelowMinWidthIsRefused) {
  // theta = [weights s*n | centres s*m | widths s]: replace the last value (a width) by 1e-9.
  const std::string rbfn = trained_state(ControllerKind::Sfrbfnc);
  const std::size_t end = rbfn.rfind("end");
  const std::size_t last_value = rbfn.find_last_of(" \n", rbfn.find_last_not_of(" \n", end - 1)) + 1;
  const std::string text = rbfn.substr(0, last_value) + "1e-9\nend\n";
  expect_refused(ControllerKind::Sfrbfnc, text, "= 1e-9 is outside [0.001, 1e+06] (an RBF width, rbfn.min_width)");
}

TEST(LearnedStateRanges, AnythingAfterEndIsRefused) {
  for (ControllerKind kind : kAllKinds) expect_refused(kind, trained_state(kind) + "end\n", "'end' after 'end'");
  expect_refused(ControllerKind::Sofc, trained_state(ControllerKind::Sofc) + "  junk", "'junk' after 'end'");
}
