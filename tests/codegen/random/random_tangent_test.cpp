// Differential test of frontier-ad on the random corpus: every generated tangent rf_N_d<double> must agree with
// Richardson-extrapolated central differences of the original rf_N, and must compute the same primal values.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "kink_probe.hpp"
#include "random_function.hpp"

namespace {

// Finite differences. D(h) = (f(x + h s) - f(x - h s)) / 2h has error c2 h^2 + c4 h^4 + ...; the Richardson
// value R(h) = (4 D(h/2) - D(h)) / 3 cancels the h^2 term, leaving O(h^4) truncation (1e-12 relative for
// smooth bounded functions at h = 1e-3) plus rounding of about eps |f| / h (1e-12 |f| at h/4). The reference
// is R(h/2), from D(h/2) and D(h/4).
constexpr double kStep = 1e-3;
// A tangent passes when |tangent - R| <= kTolerance * (1 + |R|): far above the error of R, far below any
// wrong partial derivative.
constexpr double kTolerance = 1e-6;
// The reference is trusted only if R(h) agrees with it to this relative accuracy, well below kTolerance:
// where they differ more, c4 h^4 is not small at the point (a function curved on the scale of the step), and
// another point is drawn. bench/random-ad-corpus found two correct tangents of seed 20240603 (rf_718,
// rf_1232) that R(h) missed by 7e-6 and 4e-5 while it agreed with D(h/2) to 1e-4, the earlier test. A wrong
// tangent cannot hide behind this: it is only about the reference being well defined.
constexpr double kTrust = 1e-8;
// Test points keep at least this distance between every kink argument and its kink (kink_probe.hpp), and every
// point of the stencil must take the same sides of the same kinks as the centre.
constexpr double kKinkMargin = 1e-3;
// The primal results of the tangent routine against the original: the same expressions, up to reassociation by
// the generator's temporaries.
constexpr double kPrimalTolerance = 1e-12;

constexpr int kPointsPerFunction = 2;
constexpr int kMaxDraws = 40;  // draws per function before giving up on finding smooth points
constexpr std::uint64_t kSeed = 0x5eed'f00d'cafe'0001ull;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// The line of `void NAME_d(` in the generated header, to point at the generated code of a failing function.
std::string generated_location(const std::string& name) {
  std::ifstream in(FRONTIER_RANDOM_GENERATED);
  std::string line;
  const std::string needle = " " + name + "_d(";
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find(needle) != std::string::npos) return std::string(FRONTIER_RANDOM_GENERATED) + ":" + std::to_string(n);
  }
  return std::string(FRONTIER_RANDOM_GENERATED) + " (no " + name + "_d found)";
}

std::string vector_text(const std::vector<double>& v) {
  std::ostringstream s;
  s.precision(17);
  s << "{";
  for (std::size_t i = 0; i < v.size(); ++i) s << (i ? ", " : "") << v[i];
  s << "}";
  return s.str();
}

struct ProbeResult {
  bool finite;
  rprobe::KinkRecord kinks;
};

ProbeResult probe(const RandomFunction& f, const std::vector<double>& x) {
  std::vector<double> y(static_cast<std::size_t>(f.ny));
  rprobe::reset_kinks();
  f.probe(x.data(), y.data());
  bool finite = true;
  for (double v : y) finite = finite && std::isfinite(v);
  return {finite, rprobe::kink_record()};
}

std::vector<double> evaluate(const RandomFunction& f, const std::vector<double>& x) {
  std::vector<double> y(static_cast<std::size_t>(f.ny));
  f.original(x.data(), y.data());
  return y;
}

std::vector<double> shifted(const std::vector<double>& x, const std::vector<double>& s, double t) {
  std::vector<double> out(x);
  for (std::size_t i = 0; i < x.size(); ++i) out[i] += t * s[i];
  return out;
}

class RandomTangent : public ::testing::TestWithParam<int> {};

TEST_P(RandomTangent, MatchesFiniteDifferences) {
  const RandomFunction& f = random_functions()[static_cast<std::size_t>(GetParam())];
  const auto nx = static_cast<std::size_t>(f.nx), ny = static_cast<std::size_t>(f.ny);
  SCOPED_TRACE(std::string(f.name) + ": source " + FRONTIER_RANDOM_CORPUS + ":" + std::to_string(f.source_line) +
               ", tangent " + generated_location(f.name));
  // Each function has its own stream, so that its points do not depend on which tests run.
  std::mt19937_64 rng(kSeed ^ (0x9e3779b97f4a7c15ull * static_cast<std::uint64_t>(GetParam() + 1)));

  int tested = 0, rejected_kink = 0, rejected_fd = 0;
  for (int draw = 0; draw < kMaxDraws && tested < kPointsPerFunction; ++draw) {
    const int nbdirs = 2 + static_cast<int>(rng() % 2);
    const auto nd = static_cast<std::size_t>(nbdirs);
    std::vector<double> x(nx);
    for (double& v : x) v = uniform(rng, -1, 1);
    std::vector<std::vector<double>> seeds(nd, std::vector<double>(nx));
    for (auto& s : seeds) {
      for (double& v : s) v = uniform(rng, -1, 1);
    }

    // Smoothness: the centre away from every kink, and the whole stencil on the same sides of the kinks.
    const ProbeResult centre = probe(f, x);
    ASSERT_TRUE(centre.finite) << "non-finite output at x = " << vector_text(x);
    bool smooth = centre.kinks.margin >= kKinkMargin;
    for (std::size_t k = 0; k < nd && smooth; ++k) {
      for (double t : {-kStep, -kStep / 2, -kStep / 4, kStep / 4, kStep / 2, kStep}) {
        const ProbeResult p = probe(f, shifted(x, seeds[k], t));
        smooth = smooth && p.finite && p.kinks.signature == centre.kinks.signature;
      }
    }
    if (!smooth) {
      ++rejected_kink;
      continue;
    }

    // The tangent, seeded with xd[i * nbdirs + k] = seeds[k][i].
    std::vector<double> xd(nx * nd), y(ny), yd(ny * nd, 0.0);
    for (std::size_t i = 0; i < nx; ++i) {
      for (std::size_t k = 0; k < nd; ++k) xd[i * nd + k] = seeds[k][i];
    }
    f.tangent(x.data(), xd.data(), y.data(), yd.data(), nbdirs);
    const std::vector<double> y0 = evaluate(f, x);

    // Richardson values per direction, and whether every one of them can be trusted.
    std::vector<std::vector<double>> richardson(nd, std::vector<double>(ny));
    bool trusted = true;
    for (std::size_t k = 0; k < nd; ++k) {
      const auto yp = evaluate(f, shifted(x, seeds[k], kStep)), ym = evaluate(f, shifted(x, seeds[k], -kStep));
      const auto yp2 = evaluate(f, shifted(x, seeds[k], kStep / 2)), ym2 = evaluate(f, shifted(x, seeds[k], -kStep / 2));
      const auto yp4 = evaluate(f, shifted(x, seeds[k], kStep / 4)),
                 ym4 = evaluate(f, shifted(x, seeds[k], -kStep / 4));
      for (std::size_t j = 0; j < ny; ++j) {
        const double d1 = (yp[j] - ym[j]) / (2 * kStep), d2 = (yp2[j] - ym2[j]) / kStep;
        const double d4 = (yp4[j] - ym4[j]) / (kStep / 2);
        const double coarse = (4 * d2 - d1) / 3;
        richardson[k][j] = (4 * d4 - d2) / 3;
        trusted =
            trusted && std::fabs(richardson[k][j] - coarse) <= kTrust * (1 + std::fabs(richardson[k][j]));
      }
    }
    if (!trusted) {
      ++rejected_fd;
      continue;
    }

    ++tested;
    for (std::size_t j = 0; j < ny; ++j) {
      EXPECT_NEAR(y[j], y0[j], kPrimalTolerance * (1 + std::fabs(y0[j])))
          << "primal y[" << j << "] of " << f.name << "_d differs from " << f.name << " at x = " << vector_text(x);
      for (std::size_t k = 0; k < nd; ++k) {
        const double ad = yd[j * nd + k], fd = richardson[k][j];
        EXPECT_NEAR(ad, fd, kTolerance * (1 + std::fabs(fd)))
            << "d y[" << j << "] along direction " << k << " (nbdirs " << nbdirs << ") at x = " << vector_text(x)
            << ", seed " << vector_text(seeds[k]);
      }
    }
  }
  if (tested < kPointsPerFunction) {
    GTEST_SKIP() << f.name << ": only " << tested << " smooth points in " << kMaxDraws << " draws (" << rejected_kink
                 << " near a kink, " << rejected_fd << " too curved for the step)";
  }
}

// Tests are named after their function, so that ctest and the failure report say which one failed.
INSTANTIATE_TEST_SUITE_P(Random, RandomTangent,
                         ::testing::Range(0, static_cast<int>(random_functions().size())),
                         [](const ::testing::TestParamInfo<int>& param) {
                           return std::string(random_functions()[static_cast<std::size_t>(param.param)].name);
                         });

}  // namespace
