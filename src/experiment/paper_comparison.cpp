#include "experiment/paper_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>

#include "experiment/results_format.hpp"

namespace armbench::experiment {

namespace {

const std::vector<std::string> kLearningChannels = {"J1", "J2", "J3", "J4", "J5"};

std::string num(double v, const char* fmt = "%.6f") {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

const CaseRun* find_run(const std::vector<CaseRun>& runs, const std::string& name) {
  for (const CaseRun& r : runs)
    if (r.case_name == name) return &r;
  return nullptr;
}

int reported_cycle(const CaseRun& run, const std::string& controller) {
  auto it = run.reported_cycles.find(controller);
  return it == run.reported_cycles.end() ? 1 : it->second;
}

const MetricsRow* reported_metric(const CaseRun& run, const std::string& controller, const std::string& channel) {
  return find_metric(run.rows, controller, reported_cycle(run, controller), channel);
}

int max_cycle(const std::vector<MetricsRow>& rows, const std::string& controller) {
  int m = 0;
  for (const MetricsRow& r : rows)
    if (r.controller == controller) m = std::max(m, r.cycle);
  return m;
}

}  // namespace

const std::vector<PaperValue>& paper_results() {
  static const std::vector<PaperValue> v = {
      {"case1", "J3", "deg", "sofc", 5, 0.0781, 0.0215}, {"case1", "J3", "deg", "sfrbfnc", 2, 0.0178, 0.0068},
      {"case2", "J1", "mm", "sofc", 1, 0.0171, 0.0095},  {"case2", "J1", "mm", "sfrbfnc", 1, 0.0105, 0.0021},
      {"case2", "J2", "deg", "sofc", 1, 0.0614, 0.0167}, {"case2", "J2", "deg", "sfrbfnc", 1, 0.0131, 0.0049},
      {"case3", "J4", "deg", "sofc", 1, 0.2485, 0.0480}, {"case3", "J4", "deg", "sfrbfnc", 1, 0.1370, 0.0186},
      {"case3", "J5", "deg", "sofc", 1, 0.2998, 0.0629}, {"case3", "J5", "deg", "sfrbfnc", 1, 0.2258, 0.0239},
      {"case3", "X", "mm", "sofc", 1, 1.1508, 0.2012},   {"case3", "X", "mm", "sfrbfnc", 1, 0.4690, 0.0727},
      {"case3", "Y", "mm", "sofc", 1, 0.3418, 0.0525},   {"case3", "Y", "mm", "sfrbfnc", 1, 0.1538, 0.0212},
      {"case3", "Z", "mm", "sofc", 1, 1.2507, 0.1680},   {"case3", "Z", "mm", "sfrbfnc", 1, 0.3665, 0.0629},
  };
  return v;
}

const std::map<std::string, int>& paper_cycle_counts() {
  static const std::map<std::string, int> m = {{"sofc", 5}, {"sfrbfnc", 2}};
  return m;
}

std::optional<int> cycles_to_reasonable(const std::vector<MetricsRow>& rows, const std::string& controller,
                                        const std::vector<std::string>& channels, double tolerance) {
  const int n = max_cycle(rows, controller);
  if (n < 2) return std::nullopt;
  std::map<std::string, double> best;
  for (const std::string& ch : channels) {
    double b = std::numeric_limits<double>::infinity();
    for (int c = 1; c <= n; ++c)
      if (const MetricsRow* r = find_metric(rows, controller, c, ch)) b = std::min(b, r->rms_error);
    best[ch] = b;
  }
  for (int c = 1; c <= n; ++c) {
    bool ok = true;
    for (const std::string& ch : channels) {
      const MetricsRow* r = find_metric(rows, controller, c, ch);
      if (r == nullptr || r->rms_error > (1.0 + tolerance) * best[ch]) ok = false;
    }
    if (ok) return c;
  }
  return n;
}

std::vector<ComparisonRow> compare_with_paper(const std::vector<CaseRun>& runs) {
  std::vector<ComparisonRow> out;
  for (const PaperValue& p : paper_results()) {
    const CaseRun* run = find_run(runs, p.case_name);
    const MetricsRow* m = run ? find_metric(run->rows, p.controller, p.cycle, p.channel) : nullptr;
    for (int which = 0; which < 2; ++which) {
      ComparisonRow r{p.case_name,
                      p.channel,
                      p.unit,
                      p.controller,
                      which == 0 ? "max_abs_error" : "rms_error",
                      which == 0 ? p.max_abs_error : p.rms_error,
                      std::nullopt,
                      std::nullopt};
      if (m) {
        r.ours = which == 0 ? m->max_abs_error : m->rms_error;
        r.ratio = *r.ours / r.paper;
      }
      out.push_back(r);
    }
  }
  if (const CaseRun* c1 = find_run(runs, "case1")) {
    for (const auto& [controller, paper_cycles] : paper_cycle_counts()) {
      ComparisonRow r{
          "case1",      "J1-J5",     "cycles", controller, "cycles_to_reasonable", static_cast<double>(paper_cycles),
          std::nullopt, std::nullopt};
      if (auto c = cycles_to_reasonable(c1->rows, controller, kLearningChannels)) {
        r.ours = *c;
        r.ratio = *c / r.paper;
      }
      out.push_back(r);
    }
  }
  return out;
}

namespace {

ClaimResult claim_header(std::string id, const std::string& case_name, const std::string& channel, std::string metric,
                         std::string statement) {
  ClaimResult c;
  c.id = std::move(id);
  c.case_name = case_name;
  c.channel = channel;
  c.metric = std::move(metric);
  c.statement = std::move(statement);
  return c;
}

/// "case.channel.what": the id of a claim on one channel.
std::string claim_id(const std::string& case_name, const std::string& channel, const std::string& what) {
  return case_name + "." + channel + "." + what;
}

/// "SFRBFNC <what> < SOFC <what> (case channel)": the statement of a claim on one channel.
std::string channel_statement(const std::string& what, const std::string& case_name, const std::string& channel) {
  return "SFRBFNC " + what + " < SOFC " + what + " (" + case_name + " " + channel + ")";
}

/// Fills the verdict "SFRBFNC's number < SOFC's" and the numbers behind it.
void compare_numbers(ClaimResult& c, double sofc, double sfrbfnc, int sofc_cycle, int sfrbfnc_cycle) {
  c.evaluated = true;
  c.holds = sfrbfnc < sofc;
  c.sofc = sofc;
  c.sfrbfnc = sfrbfnc;
  c.sofc_cycle = sofc_cycle;
  c.sfrbfnc_cycle = sfrbfnc_cycle;
}

// Claim 1: SFRBFNC beats SOFC on max and RMS error for every channel the paper reports.
void error_claims(const std::vector<CaseRun>& runs, std::vector<ClaimResult>& out) {
  std::set<std::pair<std::string, std::string>> channels;
  for (const PaperValue& p : paper_results()) channels.insert({p.case_name, p.channel});
  for (const auto& [case_name, channel] : channels) {
    const CaseRun* run = find_run(runs, case_name);
    const MetricsRow* s = run ? reported_metric(*run, "sofc", channel) : nullptr;
    const MetricsRow* f = run ? reported_metric(*run, "sfrbfnc", channel) : nullptr;
    for (int which = 0; which < 2; ++which) {
      const std::string metric = which == 0 ? "max" : "rms";
      ClaimResult c = claim_header(claim_id(case_name, channel, metric), case_name, channel,
                                   which == 0 ? "max_abs_error" : "rms_error",
                                   channel_statement(metric + " error", case_name, channel));
      if (s && f) {
        const double vs = which == 0 ? s->max_abs_error : s->rms_error;
        const double vf = which == 0 ? f->max_abs_error : f->rms_error;
        compare_numbers(c, vs, vf, s->cycle, f->cycle);
        c.unit = s->unit;
        c.numbers = "sfrbfnc " + num(vf) + " vs sofc " + num(vs) + " " + s->unit + " (cycles " +
                    std::to_string(f->cycle) + " / " + std::to_string(s->cycle) + ")";
      } else {
        c.numbers = "missing in this run";
      }
      out.push_back(c);
    }
  }
}

// Claim 2: SFRBFNC needs fewer learning cycles than SOFC (Case 1). The cycles of the numbers are
// the cycles run (the criterion looks at the whole run).
ClaimResult cycles_claim(const std::vector<CaseRun>& runs) {
  ClaimResult c =
      claim_header("case1.cycles", "case1", "J1-J5", "cycles_to_reasonable",
                   "SFRBFNC needs fewer learning cycles than SOFC to reach reasonable performance (Case 1)");
  c.unit = "cycles";
  const CaseRun* run = find_run(runs, "case1");
  const std::vector<std::string> ch = {"J1", "J2", "J3", "J4", "J5"};
  const auto cs = run ? cycles_to_reasonable(run->rows, "sofc", ch) : std::nullopt;
  const auto cf = run ? cycles_to_reasonable(run->rows, "sfrbfnc", ch) : std::nullopt;
  if (cs && cf) {
    const int ns = max_cycle(run->rows, "sofc"), nf = max_cycle(run->rows, "sfrbfnc");
    compare_numbers(c, *cs, *cf, ns, nf);
    c.numbers = "sfrbfnc " + std::to_string(*cf) + " of " + std::to_string(nf) + " vs sofc " + std::to_string(*cs) +
                " of " + std::to_string(ns) + " cycles (first cycle with every J1..J5 RMS within 10 % of its best)";
  } else {
    c.numbers = "needs a multi-cycle Case 1 run of both controllers";
  }
  return c;
}

// Claim 3: SFRBFNC's control voltage varies less (control_tv) on the joints the paper plots.
void control_tv_claims(const std::vector<CaseRun>& runs, std::vector<ClaimResult>& out) {
  const std::vector<std::pair<std::string, std::string>> tv_channels = {
      {"case1", "J3"}, {"case2", "J1"}, {"case2", "J2"}, {"case3", "J4"}, {"case3", "J5"}};
  for (const auto& [case_name, channel] : tv_channels) {
    ClaimResult c = claim_header(claim_id(case_name, channel, "control_tv"), case_name, channel, "control_tv",
                                 channel_statement("control_tv", case_name, channel));
    c.unit = "V";
    const CaseRun* run = find_run(runs, case_name);
    const MetricsRow* s = run ? reported_metric(*run, "sofc", channel) : nullptr;
    const MetricsRow* f = run ? reported_metric(*run, "sfrbfnc", channel) : nullptr;
    if (s && f && s->control_tv && f->control_tv) {
      compare_numbers(c, *s->control_tv, *f->control_tv, s->cycle, f->cycle);
      c.numbers = "sfrbfnc " + num(*f->control_tv, "%.4f") + " V vs sofc " + num(*s->control_tv, "%.4f") + " V";
    } else {
      c.numbers = "missing in this run";
    }
    out.push_back(c);
  }
}

std::string comparison_table_markdown(const std::vector<ComparisonRow>& rows) {
  std::string s = "### Paper vs this reproduction\n\n";
  s += "Paper numbers: the paper's text and Table 3 (Case 1 after 5 SOFC / 2 SFRBFNC cycles; Cases 2-3 one "
       "cycle from Case 1's learned state). Ours: the same cycle of our run. Ratio = ours / paper.\n\n";
  s += "| case | channel | controller | metric | paper | ours | ratio |\n|---|---|---|---|---|---|---|\n";
  for (const ComparisonRow& r : rows) {
    const char* fmt = r.metric == "cycles_to_reasonable" ? "%.0f" : "%.4f";
    s += "| " + r.case_name + " | " + r.channel + " (" + r.unit + ") | " + r.controller + " | " + r.metric + " | " +
         num(r.paper, fmt) + " | " + (r.ours ? num(*r.ours, fmt) : "-") + " | " +
         (r.ratio ? num(*r.ratio, "%.2f") : "-") + " |\n";
  }
  return s;
}

// One row per controller of Case 1: cycles run, cycles to reasonable performance, J3's RMS history.
std::string learning_cycles_markdown(const CaseRun& c1) {
  std::string s = "\n### Learning cycles (Case 1)\n\n";
  s += "\"Cycles to reasonable performance\" = the first cycle whose RMS error is within 10 % of the best RMS "
       "of the whole run, on every channel J1..J5 at once (and on J3 alone, the joint of the paper's Fig. 6).\n\n";
  s += "| controller | cycles run | cycles to reasonable (J1..J5) | (J3 only) | J3 RMS per cycle (deg) |\n"
       "|---|---|---|---|---|\n";
  std::set<std::string> seen;
  for (const MetricsRow& r : c1.rows) {
    if (!seen.insert(r.controller).second) continue;
    const int n = max_cycle(c1.rows, r.controller);
    const auto all = cycles_to_reasonable(c1.rows, r.controller, kLearningChannels);
    const auto j3 = cycles_to_reasonable(c1.rows, r.controller, {"J3"});
    std::string hist;
    for (int c = 1; c <= n; ++c)
      if (const MetricsRow* m = find_metric(c1.rows, r.controller, c, "J3"))
        hist += (hist.empty() ? "" : ", ") + num(m->rms_error, "%.4f");
    s += "| " + r.controller + " | " + std::to_string(n) + " | " + (all ? std::to_string(*all) : "-") + " | " +
         (j3 ? std::to_string(*j3) : "-") + " | " + hist + " |\n";
  }
  return s;
}

std::string claims_markdown(const std::vector<ClaimResult>& claims) {
  std::string s = "\n### The paper's claims in this model\n\n| claim | result | numbers |\n|---|---|---|\n";
  for (const ClaimResult& c : claims) {
    s += "| " + c.statement + " | " + (c.evaluated ? (c.holds ? "holds" : "**does not hold**") : "not evaluated") +
         " | " + c.numbers + " |\n";
  }
  return s;
}

}  // namespace

std::vector<ClaimResult> evaluate_claims(const std::vector<CaseRun>& runs) {
  std::vector<ClaimResult> out;
  error_claims(runs, out);
  out.push_back(cycles_claim(runs));
  control_tv_claims(runs, out);
  return out;
}

std::string comparison_csv(const std::vector<ComparisonRow>& rows) {
  std::string s = std::string(kPaperComparisonHeader) + "\n";
  for (const ComparisonRow& r : rows) {
    s += r.case_name + "," + r.channel + "," + r.unit + "," + r.controller + "," + r.metric + "," +
         num(r.paper, "%.4f") + "," + (r.ours ? num(*r.ours) : "") + "," + (r.ratio ? num(*r.ratio, "%.3f") : "") +
         "\n";
  }
  return s;
}

std::string claims_csv(const std::vector<ClaimResult>& claims) {
  // Missing numbers are empty cells (NaN to pandas); holds is empty when the claim was not evaluated.
  auto value = [](const std::optional<double>& v) { return v ? num(*v) : std::string(); };
  auto cycle = [](const std::optional<int>& c) { return c ? std::to_string(*c) : std::string(); };
  std::string s = std::string(kClaimsHeader) + "\n";
  for (const ClaimResult& c : claims) {
    s += c.id + "," + c.case_name + "," + c.channel + "," + c.metric + ",\"" + c.statement + "\"," + c.unit + "," +
         value(c.sofc) + "," + value(c.sfrbfnc) + "," + cycle(c.sofc_cycle) + "," + cycle(c.sfrbfnc_cycle) + "," +
         (c.evaluated ? (c.holds ? "true" : "false") : "") + "\n";
  }
  return s;
}

std::string comparison_markdown(const std::vector<CaseRun>& runs, const std::vector<ComparisonRow>& rows,
                                const std::vector<ClaimResult>& claims) {
  std::string s = comparison_table_markdown(rows);
  if (const CaseRun* c1 = find_run(runs, "case1")) s += learning_cycles_markdown(*c1);
  return s + claims_markdown(claims);
}

}  // namespace armbench::experiment
