#pragma once
// Estimates of one quantity that may disagree beyond their sigmas: the static method's
// stationary segments, the factor graph's two halves of a flight. Their chi-square about the
// inverse-variance mean, and where it exceeds its 1 % point a random-effects combination
// (DerSimonian-Laird): the between-estimate variance tau^2 from the excess of the chi-square
// joins each estimate's variance, so the combined sigma carries the scatter.
#include <vector>

namespace driftlab {

/// Chi-square with 1, 2, 3... degrees of freedom at 1 %.
double Chi2At1Percent(int dof);

struct RandomEffects {
  double chi2 = 0.0;  ///< of the estimates about their inverse-variance mean
  int dof = 0;        ///< estimates - 1
  bool inconsistent = false;
  double tau2 = 0.0;  ///< between-estimate variance (0 where consistent)
  /// The inverse-variance mean and sigma, or where inconsistent the random-effects ones.
  double mean = 0.0, sigma = 0.0;
};

/// Two or more estimates with positive sigmas (same units).
RandomEffects CombineRandomEffects(const std::vector<double>& value,
                                   const std::vector<double>& sigma);

}  // namespace driftlab
