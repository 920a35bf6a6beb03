#pragma once
// What a trained network learns and keeps across cycles: its parameter vector theta and the
// Levenberg-Marquardt damping mu (paper section 3.2: mu is adapted from sample to sample).
//
// Inputs : none (a value). The network bound to it (RbfNetwork, CouplingNetwork) sizes theta at
//          construction and is the only writer during update(); the learned-state file
//          (core/learned_state.hpp) reads and writes it.
// Outputs: none.
// The network's structure (sizes) and its per-sample caches are not learned state: they live in
// the network object. NetworkLayout names the structure for the learned-state file.
#include <array>
#include <cstddef>
#include <string_view>

#include <Eigen/Core>

namespace armbench::control {

struct NetworkState {
  double mu = 0.0;        ///< LM damping for the next sample
  Eigen::VectorXd theta;  ///< parameters, in the layout of the network's header
};

/// The structure a NetworkState belongs to: section prefix of the learned-state file ("rbfn",
/// "coupling") and (inputs, hidden, outputs); and the ranges its values keep in training, which a
/// learned-state file is checked against (core/learned_state_file.hpp).
struct NetworkLayout {
  std::string_view tag;
  std::array<std::size_t, 3> sizes{};
  double mu_min = 0.0, mu_max = 0.0;  ///< LM damping bounds (schema <group>.mu_min, <group>.mu_max)
  std::size_t width_begin = 0;        ///< theta[width_begin..P) are RBF widths, kept >= min_width
  double min_width = 0.0;             ///< (width_begin = P: the network has no widths)
};

/// Largest |theta| a learned-state file may hold. Training has no bound of its own; the largest
/// value in any committed learned state is 798 (HFNC, results/case3), the RBFN's 51, so 1e6 refuses
/// only values no run produced (an RBFN weight of 1e300 made O = sum w h overflow to inf).
inline constexpr double kMaxNetworkParameter = 1e6;

}  // namespace armbench::control
