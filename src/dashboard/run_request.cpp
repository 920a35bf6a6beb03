#include "dashboard/run_request.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <regex>
#include <system_error>

#include "common/strict_yaml.hpp"
#include "dashboard/live_publisher.hpp"
#include "dashboard/run_parameters.hpp"
#include "experiment/case_config.hpp"
#include "experiment/cli_support.hpp"
#include "experiment/learned_state.hpp"
#include "experiment/output_policy.hpp"
#include "experiment/overrides.hpp"
#include "experiment/staging_dir.hpp"

namespace armbench::dashboard {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr std::size_t kMaxCaseText = std::size_t{32} * 1024;

bool plain_name(const std::string& s) {
  static const std::regex name("[A-Za-z0-9_-]{1,64}");
  return std::regex_match(s, name);
}

fs::path case_path(const ServeDirs& dirs, const std::string& name) {
  if (!plain_name(name)) throw RequestError("case", "case must be a name of 1..64 letters, digits, '_' or '-'");
  fs::path p = dirs.cases / (name + ".yaml");
  std::error_code ec;
  if (!fs::is_regular_file(p, ec)) throw RequestError("case", "no case file " + p.string());
  return p;
}

void check_fields(const json& body) {
  static const std::vector<std::string> known = {"case",   "case_text", "controllers", "initial_state",
                                                 "cycles", "speed",     "parameters"};
  if (!body.is_object()) throw RequestError("", "the request body must be a JSON object");
  for (const auto& [key, value] : body.items())
    if (std::find(known.begin(), known.end(), key) == known.end())
      throw RequestError(key, "unknown field '" + key + "'");
}

YAML::Node case_document(const json& body, const fs::path& case_file) {
  if (!body.contains("case_text")) return YAML::Clone(YamlNode::load_file(case_file.string()).raw());
  if (!body["case_text"].is_string() || body["case_text"].get<std::string>().size() > kMaxCaseText)
    throw RequestError("case_text", "case_text must be YAML text of at most 32 KiB");
  try {
    return YAML::Clone(YamlNode::parse(body["case_text"].get<std::string>(), "case_text").raw());
  } catch (const ConfigError& e) {
    throw RequestError("case_text", e.what());
  }
}

// Model paths absolute (the derived file lives elsewhere); learned state chosen by the request.
// Returns the case's initial_state_from (what "initial_state": "results" resolves in results/).
std::string rebase(YAML::Node& root, const fs::path& case_dir) {
  if (!root.IsMap()) throw RequestError("case_text", "a case file must be a mapping");
  if (root["model"].IsMap())
    for (const char* key : {"urdf", "actuators"})
      if (root["model"][key].IsScalar()) {
        fs::path p = root["model"][key].as<std::string>();
        if (p.is_relative()) root["model"][key] = (case_dir / p).lexically_normal().string();
      }
  std::string from = root["initial_state_from"].IsScalar() ? root["initial_state_from"].as<std::string>() : "";
  root.remove("initial_state_from");
  return from;
}

std::string free_id(const ServeDirs& dirs, const std::string& case_name, int serial) {
  for (int n = std::max(1, serial);; ++n) {
    char buf[16];
    std::snprintf(buf, sizeof buf, "%04d", n);
    std::string id = case_name + "-" + buf;
    std::error_code ec;
    if (!fs::exists(dirs.runs / id, ec) && !fs::exists(dirs.runs / (id + ".case.yaml"), ec)) return id;
  }
}

std::vector<std::string> controllers_of(const json& body, const experiment::CaseConfig& cfg) {
  std::vector<std::string> names;
  if (!body.contains("controllers")) return names;
  const json& c = body["controllers"];
  if (!c.is_array() || c.empty()) throw RequestError("controllers", "controllers must be a non-empty list of names");
  for (const json& n : c) {
    if (!n.is_string() || !cfg.find(n.get<std::string>()))
      throw RequestError("controllers", "controller " + n.dump() + " is not in case " + cfg.name);
    if (std::find(names.begin(), names.end(), n.get<std::string>()) != names.end())
      throw RequestError("controllers", "controller " + n.dump() + " named twice");
    names.push_back(n.get<std::string>());
  }
  return names;
}

std::optional<fs::path> state_dir_of(const json& body, const ServeDirs& dirs, const std::string& from) {
  if (body.contains("initial_state") && !body["initial_state"].is_string())
    throw RequestError("initial_state", "initial_state must be none, results or run:<id>");
  const std::string choice = body.value("initial_state", std::string("none"));
  if (choice == "none") return std::nullopt;
  if (choice == "results") {
    if (from.empty() || !plain_name(from)) throw RequestError("initial_state", "the case names no initial_state_from");
    return dirs.results / from;
  }
  if (choice.rfind("run:", 0) == 0 && plain_name(choice.substr(4))) {
    const fs::path dir = dirs.runs / choice.substr(4);
    if (experiment::recognise_output(dir) == experiment::OutputKind::run) return dir;
    throw RequestError("initial_state", "no earlier dashboard run " + choice.substr(4));
  }
  throw RequestError("initial_state", "initial_state must be none, results or run:<id>");
}

double number_in(const json& body, const char* field, double fallback, double lo, double hi) {
  if (!body.contains(field)) return fallback;
  const json& v = body[field];
  if (!v.is_number() || !(v.get<double>() > lo && v.get<double>() <= hi))
    throw RequestError(
        field, std::string(field) + " must be a number in (" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v.get<double>();
}

// What plan_run checks once the derived case file exists; RequestError on the first problem.
void check_plan(const json& body, const ServeDirs& dirs, const std::string& state_from, RunPlan& plan) {
  try {
    const experiment::CaseConfig cfg = experiment::load_case(plan.case_file, plan.options.overrides);
    experiment::validate_case_inputs(cfg);
    plan.case_name = cfg.name;
    plan.sample_period_s = cfg.sample_period();
    experiment::RunOptions& o = plan.options;
    o.controllers = controllers_of(body, cfg);
    if (body.contains("cycles")) {
      const json& c = body["cycles"];
      if (!c.is_number_integer() || c.get<long>() < 1 || c.get<long>() > 1000)
        throw RequestError("cycles", "cycles must be an integer in 1..1000");
      o.cycles = c.get<int>();
    }
    o.initial_state_dir = state_dir_of(body, dirs, state_from);
    const std::vector<std::string> names = o.controllers.empty() ? [&] {
      std::vector<std::string> all;
      for (const auto& r : cfg.controllers) all.push_back(r.name);
      return all;
    }() : o.controllers;
    if (o.initial_state_dir)
      for (const std::string& n : names) experiment::initial_state_file(cfg, *o.initial_state_dir, n);
    plan.controllers = names;
    o.jobs = static_cast<int>(std::min<std::size_t>(names.size(), 8));  // side by side, each paced
    experiment::check_output_target(o.out, experiment::OutputKind::run, false,
                                    experiment::case_input_paths(cfg, o.initial_state_dir));
  } catch (const ConfigError& e) {
    throw RequestError(e.field(), e.what());
  } catch (const experiment::OutputRefused& e) {
    throw RequestError("", e.what());
  }
}

std::vector<std::string> equivalent_argv(const RunPlan& plan) {
  std::vector<std::string> argv = {"armbench", "run", plan.case_file.string(), "--out", plan.options.out.string()};
  if (!plan.options.controllers.empty()) {
    std::string list;
    for (const std::string& c : plan.options.controllers) list += (list.empty() ? "" : ",") + c;
    argv.insert(argv.end(), {"--controllers", list});
  }
  if (plan.options.cycles) argv.insert(argv.end(), {"--cycles", std::to_string(*plan.options.cycles)});
  if (plan.options.initial_state_dir)
    argv.insert(argv.end(), {"--initial-state", plan.options.initial_state_dir->string()});
  for (const std::string& o : experiment::override_texts(plan.options.overrides)) argv.insert(argv.end(), {"--set", o});
  return argv;
}

}  // namespace

RunPlan plan_run(const json& body, const ServeDirs& dirs, int serial) {
  check_fields(body);
  if (!body.contains("case") || !body["case"].is_string()) throw RequestError("case", "case (a name) is required");
  const std::string case_name = body["case"];
  const fs::path case_file = case_path(dirs, case_name);
  RunPlan plan;
  plan.speed = number_in(body, "speed", 1.0, 0.0, kMaxSpeed);
  YAML::Node root = case_document(body, case_file);
  const std::string state_from = rebase(root, fs::absolute(case_file).parent_path());
  if (body.contains("parameters")) plan.options.overrides = parameter_overrides(body["parameters"]);
  std::error_code ec;
  fs::create_directories(dirs.runs, ec);
  if (ec) throw RequestError("", "cannot create the runs directory " + dirs.runs.string() + ": " + ec.message());
  plan.id = free_id(dirs, case_name, serial);
  plan.case_file = fs::absolute(dirs.runs / (plan.id + ".case.yaml"));
  plan.options.out = fs::absolute(dirs.runs / plan.id);
  YAML::Emitter out;
  out << root;
  experiment::write_file_atomically(plan.case_file,
                                    "# written by armbench serve for run " + plan.id + "\n" + out.c_str() + "\n");
  try {
    check_plan(body, dirs, state_from, plan);
  } catch (...) {
    fs::remove(plan.case_file, ec);  // ours: nothing is left behind by a refused request
    throw;
  }
  plan.options.quiet = true;
  plan.options.argv = equivalent_argv(plan);
  return plan;
}

json case_list(const ServeDirs& dirs) {
  json list = json::array();
  std::error_code ec;
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(dirs.cases, ec))
    if (e.path().extension() == ".yaml") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) {
    try {
      const experiment::CaseConfig cfg = experiment::load_case(f);
      json controllers = json::array();
      for (const auto& r : cfg.controllers) controllers.push_back(r.name);
      list.push_back({{"name", f.stem().string()}, {"description", cfg.description}, {"controllers", controllers}});
    } catch (const std::exception&) {
      // not a case file (thresholds.yaml, identification specs): not offered
    }
  }
  return list;
}

json case_description(const ServeDirs& dirs, const std::string& case_name) {
  const fs::path file = case_path(dirs, case_name);
  const experiment::CaseConfig cfg = experiment::load_case(file);
  const json form = form_parameters(cfg);
  json controllers = json::array();
  for (const auto& r : cfg.controllers) controllers.push_back(r.name);
  std::error_code ec;
  const std::string& from = cfg.initial_state_from;
  const bool has_results = !from.empty() && plain_name(from) && fs::is_directory(dirs.results / from, ec);
  return {{"name", case_name},
          {"results_from", from},
          {"description", cfg.description},
          {"controllers", controllers},
          {"paper_joints", cfg.controllers.front().config.paper_joints},
          {"results_state", has_results},
          {"text",
           [&] {
             std::ifstream in(file);
             return std::string(std::istreambuf_iterator<char>(in), {});
           }()},
          {"parameters", form["case_wide"]},
          {"controller_parameters", form["controllers"]}};
}

}  // namespace armbench::dashboard
