#include "least_squares.hpp"

#include <algorithm>
#include <stdexcept>

namespace tin::cli::experiments {

LineFit fit_line(std::span<const double> x, std::span<const double> y) {
  if (x.size() != y.size()) throw std::invalid_argument("fit_line: x and y differ in length");
  if (x.size() < 2) throw std::invalid_argument("fit_line: needs at least two points");
  const double count = double(x.size());
  double mean_x = 0.0, mean_y = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) mean_x += x[i], mean_y += y[i];
  mean_x /= count;
  mean_y /= count;
  // Centred sums: the textbook sum(x*y) - n*mean_x*mean_y loses every digit
  // when x is around 10^6 and the slope is wanted to four places.
  double sxx = 0.0, sxy = 0.0, syy = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double dx = x[i] - mean_x, dy = y[i] - mean_y;
    sxx += dx * dx;
    sxy += dx * dy;
    syy += dy * dy;
  }
  if (sxx == 0.0) throw std::invalid_argument("fit_line: all x values are equal");
  LineFit fit;
  fit.slope = sxy / sxx;
  fit.intercept = mean_y - fit.slope * mean_x;
  double residual = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double r = y[i] - fit.at(x[i]);
    residual += r * r;
  }
  fit.r_squared = syy > 0.0 ? std::max(0.0, 1.0 - residual / syy) : 1.0;
  fit.points = x.size();
  fit.x_min = *std::min_element(x.begin(), x.end());
  fit.x_max = *std::max_element(x.begin(), x.end());
  return fit;
}

}  // namespace tin::cli::experiments
