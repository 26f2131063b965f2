// The generator's two standard normals against the distribution they are for.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "core/rng.h"

namespace vgrasp {
namespace {

double phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

// Kolmogorov-Smirnov distance of the sorted sample from the standard normal.
double ks_distance(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double n = static_cast<double>(v.size());
  double d = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double F = phi(v[i]);
    d = std::max({d, F - static_cast<double>(i) / n, static_cast<double>(i + 1) / n - F});
  }
  return d;
}

TEST(RngZiggurat, TheTablesCloseAtTheTop) {
  // Each layer has the area kV: the last recursion step lands on f = 1 (x = 0).
  const detail::ZigguratNormal& z = detail::kZiggurat;
  const int top = detail::ZigguratNormal::kLayers - 1;
  EXPECT_NEAR(detail::ZigguratNormal::kV / z.x[top] + z.f[top], 1.0, 1e-9);
  for (int i = 0; i < detail::ZigguratNormal::kLayers; ++i) ASSERT_GT(z.x[i], z.x[i + 1]) << i;
  EXPECT_EQ(z.f[detail::ZigguratNormal::kLayers], 1.0);
}

TEST(RngZiggurat, DrawsAreStandardNormal) {
  for (const bool ziggurat : {true, false}) {
    Rng rng(12345);
    const int n = 1000000;
    std::vector<double> v(static_cast<std::size_t>(n));
    double sum = 0, sum2 = 0, sum4 = 0;
    int beyond[4] = {0, 0, 0, 0};  // |x| > 1, 2, 3, and the ziggurat's tail start R
    for (double& x : v) {
      x = ziggurat ? rng.normal_ziggurat() : rng.normal();
      ASSERT_TRUE(std::isfinite(x));
      sum += x;
      sum2 += x * x;
      sum4 += x * x * x * x;
      const double a = std::abs(x);
      beyond[0] += a > 1.0;
      beyond[1] += a > 2.0;
      beyond[2] += a > 3.0;
      beyond[3] += a > detail::ZigguratNormal::kR;
    }
    SCOPED_TRACE(ziggurat ? "ziggurat" : "polar");
    EXPECT_NEAR(sum / n, 0.0, 5e-3);   // 5 standard errors
    EXPECT_NEAR(sum2 / n, 1.0, 7e-3);  // var of x^2 is 2
    EXPECT_NEAR(sum4 / n, 3.0, 0.05);  // kurtosis
    const double p[4] = {2 * (1 - phi(1.0)), 2 * (1 - phi(2.0)), 2 * (1 - phi(3.0)),
                         2 * (1 - phi(detail::ZigguratNormal::kR))};
    for (int k = 0; k < 4; ++k) {
      const double se = std::sqrt(p[k] * (1 - p[k]) / n);
      EXPECT_NEAR(static_cast<double>(beyond[k]) / n, p[k], 5 * se) << "tail " << k;
    }
    EXPECT_GT(beyond[3], 0);  // the tail's own branch ran
    // KS at 1e6 draws: 1.95 / sqrt(n) is the 0.1 % critical value.
    EXPECT_LT(ks_distance(v), 1.95 / std::sqrt(static_cast<double>(n)));
  }
}

TEST(RngZiggurat, SameSeedSameSequence) {
  Rng a(7), b(7), c(8);
  bool differs = false;
  for (int i = 0; i < 1000; ++i) {
    const double x = a.normal_ziggurat();
    ASSERT_EQ(x, b.normal_ziggurat());
    differs |= x != c.normal_ziggurat();
  }
  EXPECT_TRUE(differs);
}

}  // namespace
}  // namespace vgrasp
