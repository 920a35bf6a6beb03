#pragma once
// Central-difference check of a network's analytic Jacobian G = du/dtheta, shared by the RBFN
// and HFNC coupling-network tests.
//
// Inputs : the network, its parameters theta (set on the network), the input x, G at (theta, x).
// Output : the worst |fd - G| / max(|G|, 1e-3) over all outputs and parameters (step 1e-6); the
//          network's parameters are theta again afterwards.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace armbench::control::test_support {

template <class Net>
double worst_central_difference_error(Net& net, const std::vector<double>& theta, const std::vector<double>& x,
                                      const Eigen::MatrixXd& G) {
  const double h = 1e-6;
  double worst = 0.0;
  for (std::size_t k = 0; k < theta.size(); ++k) {
    std::vector<double> tp = theta, tm = theta;
    tp[k] += h;
    tm[k] -= h;
    net.set_parameters(tp);
    const auto up = net.evaluate(x);
    const std::vector<double> uplus(up.begin(), up.end());
    net.set_parameters(tm);
    const auto um = net.evaluate(x);
    for (std::size_t j = 0; j < uplus.size(); ++j) {
      const double fd = (uplus[j] - um[j]) / (2 * h);
      const double an = G(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k));
      worst = std::max(worst, std::abs(fd - an) / std::max(std::abs(an), 1e-3));
    }
  }
  net.set_parameters(theta);
  return worst;
}

}  // namespace armbench::control::test_support
