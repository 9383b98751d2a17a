#include "driftlab/estimators/random_effects.h"

#include <algorithm>
#include <cmath>

namespace driftlab {

double Chi2At1Percent(int dof) {
  static const double t[] = {6.63, 9.21, 11.34, 13.28, 15.09, 16.81, 18.48, 20.09};
  return dof <= 8 ? t[dof - 1] : dof + 2.33 * std::sqrt(2.0 * dof);
}

RandomEffects CombineRandomEffects(const std::vector<double>& value,
                                   const std::vector<double>& sigma) {
  RandomEffects r;
  r.dof = static_cast<int>(value.size()) - 1;
  double sw = 0.0, sw2 = 0.0, swx = 0.0;
  for (size_t k = 0; k < value.size(); ++k) {
    const double w = 1.0 / (sigma[k] * sigma[k]);
    sw += w;
    sw2 += w * w;
    swx += w * value[k];
  }
  r.mean = swx / sw;
  r.sigma = std::sqrt(1.0 / sw);
  for (size_t k = 0; k < value.size(); ++k)
    r.chi2 += std::pow(value[k] - r.mean, 2) / (sigma[k] * sigma[k]);
  if (r.dof < 1 || r.chi2 <= Chi2At1Percent(r.dof)) return r;
  r.inconsistent = true;
  r.tau2 = std::max(0.0, (r.chi2 - r.dof) / (sw - sw2 / sw));
  double wr = 0.0, wrx = 0.0;
  for (size_t k = 0; k < value.size(); ++k) {
    const double w = 1.0 / (sigma[k] * sigma[k] + r.tau2);
    wr += w;
    wrx += w * value[k];
  }
  r.mean = wrx / wr;
  r.sigma = std::sqrt(1.0 / wr);
  return r;
}

}  // namespace driftlab
