// Campaign draws (moto/campaign/sampling.hpp) and report statistics (statistics.hpp):
//  - moments of 1e5 draws of every distribution within 5 standard errors of the exact ones
//    (a correct sampler fails this with probability ~6e-7 per check; a wrong mean, spread or
//    truncation by more than a few per mille of sigma fails it);
//  - truncation respected by every draw;
//  - a draw depends on (master seed, index) only;
//  - quantile and Spearman on samples with known values.
#define BOOST_TEST_MODULE campaign_sampling
#include <boost/test/unit_test.hpp>

#include <cmath>
#include <vector>

#include "moto/campaign/sampling.hpp"
#include "moto/campaign/statistics.hpp"

namespace {

using moto::io::Distribution;
using moto::io::DistributionKind;

constexpr int kN = 100000;

double phi(double x) { return std::exp(-0.5 * x * x) / std::sqrt(2.0 * 3.14159265358979323846); }
double Phi(double x) { return 0.5 * std::erfc(-x / std::sqrt(2.0)); }

/// Draws kN values of d from one generator and checks mean and variance against the exact ones:
/// SE(mean) = sqrt(var / n), SE(variance) = sqrt((mu4 - var^2) / n) with mu4 the sample's fourth
/// central moment (the large-sample standard error of the sample variance).
void check_moments(const Distribution& d, double mean, double var) {
  std::mt19937_64 g = moto::campaign::draw_generator(123, 4);
  std::vector<double> x(kN);
  for (double& v : x) {
    v = moto::campaign::sample(d, g);
    BOOST_TEST_REQUIRE((v >= d.lo && v <= d.hi));  // truncation (infinite for the others)
  }
  double m = 0;
  for (double v : x) m += v;
  m /= kN;
  double s2 = 0, m4 = 0;
  for (double v : x) {
    s2 += (v - m) * (v - m);
    m4 += std::pow(v - m, 4);
  }
  s2 /= kN - 1;
  m4 /= kN;
  BOOST_TEST(std::abs(m - mean) < 5.0 * std::sqrt(var / kN), moto::io::to_string(d.kind) << " mean " << m << " vs " << mean);
  BOOST_TEST(std::abs(s2 - var) < 5.0 * std::sqrt((m4 - s2 * s2) / kN),
             moto::io::to_string(d.kind) << " variance " << s2 << " vs " << var);
}

}  // namespace

BOOST_AUTO_TEST_CASE(uniform_moments) {
  Distribution d{DistributionKind::uniform, 0, 0, 0.8, 1.3};
  check_moments(d, 1.05, 0.5 * 0.5 / 12.0);
}

BOOST_AUTO_TEST_CASE(normal_moments) {
  Distribution d{DistributionKind::normal, 2.0, 0.3};
  check_moments(d, 2.0, 0.09);
}

BOOST_AUTO_TEST_CASE(truncated_normal_moments) {
  // Asymmetric truncation [mu - 0.5 sd, mu + 2 sd]: mean mu + sd (phi(a) - phi(b)) / Z,
  // variance sd^2 [1 + (a phi(a) - b phi(b)) / Z - ((phi(a) - phi(b)) / Z)^2], Z = Phi(b) - Phi(a).
  const double mu = 1.0, sd = 0.1, a = -0.5, b = 2.0;
  Distribution d{DistributionKind::truncated_normal, mu, sd, mu + a * sd, mu + b * sd};
  const double Z = Phi(b) - Phi(a), r = (phi(a) - phi(b)) / Z;
  check_moments(d, mu + sd * r, sd * sd * (1.0 + (a * phi(a) - b * phi(b)) / Z - r * r));
}

BOOST_AUTO_TEST_CASE(lognormal_moments) {
  const double mu = 0.1, s = 0.25;
  Distribution d{DistributionKind::lognormal, mu, s};
  check_moments(d, std::exp(mu + s * s / 2), (std::exp(s * s) - 1.0) * std::exp(2 * mu + s * s));
}

BOOST_AUTO_TEST_CASE(draw_depends_on_seed_and_index_only) {
  moto::io::Campaign c;
  c.seed = 99;
  c.parameters.push_back({0, "total_mass", moto::io::ApplyMode::factor, {DistributionKind::uniform, 0, 0, 0.9, 1.1}});
  c.parameters.push_back({0, "speed", moto::io::ApplyMode::offset, {DistributionKind::normal, 0.0, 1.0}});
  const auto a = moto::campaign::make_draw(c, 17);
  (void)moto::campaign::make_draw(c, 3);  // other draws computed in between change nothing
  const auto b = moto::campaign::make_draw(c, 17);
  BOOST_TEST(a.values == b.values);
  BOOST_TEST(a.noise_seed == b.noise_seed);
  BOOST_TEST(moto::campaign::make_draw(c, 18).values != a.values);
  c.seed = 100;
  BOOST_TEST(moto::campaign::make_draw(c, 17).values != a.values);
}

BOOST_AUTO_TEST_CASE(quantiles_and_spearman) {
  const std::vector<double> v{1, 2, 3, 4, 5};
  BOOST_TEST(moto::campaign::quantile(v, 0.5) == 3.0);
  BOOST_TEST(moto::campaign::quantile(v, 0.95) == 4.8);  // position 4 * 0.95 = 3.8
  BOOST_TEST(moto::campaign::quantile(v, 1.0) == 5.0);
  const std::vector<double> x{1, 2, 3, 4, 5}, y{10, 20, 25, 100, 1000}, z{5, 4, 3, 2, 1};
  BOOST_TEST(moto::campaign::spearman(x, y) == 1.0);   // monotone, not linear
  BOOST_TEST(moto::campaign::spearman(x, z) == -1.0);
  BOOST_TEST(moto::campaign::spearman(x, {1, 1, 1, 1, 1}) == 0.0);
  // Ties take their mean rank: ranks of {1, 2, 2, 3} are {1, 2.5, 2.5, 4}.
  const auto r = moto::campaign::ranks({1, 2, 2, 3});
  BOOST_TEST(r[1] == 2.5);
  BOOST_TEST(r[2] == 2.5);
  // x = (1,2,3,4), y = (1,3,2,4): rho = 1 - 6 sum d^2 / (n (n^2 - 1)) = 1 - 12/60 = 0.8.
  BOOST_TEST(std::abs(moto::campaign::spearman({1, 2, 3, 4}, {1, 3, 2, 4}) - 0.8) < 1e-15);
}
