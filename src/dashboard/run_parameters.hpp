#pragma once
// The paper's parameters in a dashboard run request (run_request.hpp): what the form offers and
// how a value becomes a --set override (experiment/overrides.hpp).
//
// Form   : form_parameters(cfg) = {"case_wide": [P...], "controllers": {"<name>": [P...]}}, each P
//          {key, unit, bounds, meaning, source, list, value}: the paper's parameters per joint
//          (gamma, varsigma, beta^1..3, the RBFN's mu_0, eta and initial centre/width/weight, the
//          PID gains). case_wide holds the values of the case's first controller; a controller's
//          list holds only the parameters its kind uses (flc.* with a fuzzy law, sofc.* when it
//          learns rule tables, rbfn.* with the RBFN, pid.* always: J6 runs the PID law) with its
//          own values.
// Request: "parameters": {"sofc.gamma": [...]} is case-wide (every controller that does not set it
//          itself): override parameters.sofc.gamma; {"controllers.sfrbfnc.sofc.gamma": [...]} is
//          that controller's own: override controllers.sfrbfnc.sofc.gamma (which wins over the
//          case-wide value). Each value is checked by the controller schema first (its bounds);
//          RequestError names the request's key; the case reader then checks the rest (a
//          controller not in the case, rules across fields) under the same key.
#include <nlohmann/json.hpp>

#include "experiment/case_config.hpp"
#include "experiment/overrides.hpp"

namespace armbench::dashboard {

nlohmann::json form_parameters(const experiment::CaseConfig& cfg);

/// The request's "parameters" object as overrides, in its key order; RequestError (run_request.hpp).
experiment::Overrides parameter_overrides(const nlohmann::json& parameters);

}  // namespace armbench::dashboard
