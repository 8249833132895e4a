// The extrinsic insertion's criterion and its screen on a whole stress
// tensor (include/fracas/laws/intact_strength.h), against the criterion
// evaluated plane by plane.
#include <fracas/laws/depth_stress.h>
#include <fracas/laws/intact_strength.h>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace fracas::laws;

namespace
{
  /// The law's defaults: C_I^p = 8 MPa, C_II^p = 29.5 MPa, f_s = 0.6.
  CohesiveParameters
  strengths()
  {
    return CohesiveParameters();
  }

  /// The largest of the criterion's two margins over planes at 0.05 degree
  /// steps: > 0 where some plane reaches the strength, as
  /// beyond_intact_strength() decides it.
  double
  worst_plane(const CohesiveParameters &c, double sxx, double syy, double sxy)
  {
    double worst = -1e300;
    for (int k = 0; k < 3600; ++k)
      {
        const double a  = M_PI * k / 3600;
        const double nx = std::cos(a), ny = std::sin(a);
        const double tx = sxx * nx + sxy * ny, ty = sxy * nx + syy * ny;
        const double normal = tx * nx + ty * ny, shear = tx * ny - ty * nx;
        worst = std::max({worst,
                          normal - c.tensile_strength,
                          std::abs(shear) - c.shear_strength -
                            c.static_friction * std::max(0.0, -normal)});
        EXPECT_EQ(beyond_intact_strength(c, normal, shear),
                  normal >= c.tensile_strength ||
                    std::abs(shear) - c.shear_strength -
                        c.static_friction * std::max(0.0, -normal) >=
                      0);
      }
    return worst;
  }

  struct Stress
  {
    double xx, yy, xy;
  };

  /// Stresses around a compressive state, from well inside to well beyond
  /// the strength.
  Stress
  random_stress(std::mt19937 &random)
  {
    std::uniform_real_distribution<double> mean(-120e6, 10e6),
      deviator(-60e6, 60e6);
    const double m = mean(random), d = deviator(random), s = deviator(random);
    return {m + d, m - d, s};
  }
} // namespace

TEST(IntactStrength, ScreenAcceptsOnlyStressesNoPlaneReaches)
{
  const CohesiveParameters c = strengths();
  std::mt19937             random(7);
  int                      accepted = 0, rejected = 0;
  for (int n = 0; n < 400; ++n)
    {
      const Stress s     = random_stress(random);
      const double worst = worst_plane(c, s.xx, s.yy, s.xy);
      if (within_intact_strength_on_every_plane(c, s.xx, s.yy, s.xy))
        {
          ++accepted;
          EXPECT_LT(worst, 0) << s.xx << " " << s.yy << " " << s.xy;
        }
      else
        ++rejected;
    }
  // (Both outcomes sampled: the test is not vacuous.)
  EXPECT_GT(accepted, 60);
  EXPECT_GT(rejected, 60);
}

TEST(IntactStrength, ScreenIsTheCriterionWhereTheCircleIsInCompression)
{
  // Where Mohr's circle touches the envelope at sigma_n < 0, the line it is
  // screened against is the envelope: it rejects only stresses that some
  // plane fails (to the planes' sampling, 1e-4 of the strength).
  const CohesiveParameters c = strengths();
  std::mt19937             random(11);
  int                      compared = 0;
  for (int n = 0; n < 400; ++n)
    {
      const Stress s = random_stress(random);
      const double m = 0.5 * (s.xx + s.yy),
                   r = std::hypot(0.5 * (s.xx - s.yy), s.xy);
      // The tangent point's sigma_n: m + R sin(phi), phi = atan(f).
      const double f = c.static_friction;
      if (m + r * f / std::sqrt(1 + f * f) > -1e6)
        continue;
      ++compared;
      const bool screened =
        within_intact_strength_on_every_plane(c, s.xx, s.yy, s.xy);
      const double worst = worst_plane(c, s.xx, s.yy, s.xy);
      if (!screened)
        {
          EXPECT_GT(worst, -1e-4 * c.shear_strength) << m << " " << r;
        }
    }
  EXPECT_GT(compared, 100);
}

TEST(IntactStrength, ScreenAcceptsTheMeanOfTwoAccepted)
{
  // Convex: an edge between two accepted cells cannot fail.
  const CohesiveParameters c = strengths();
  std::mt19937             random(3);
  int                      pairs = 0;
  for (int n = 0; n < 4000 && pairs < 200; ++n)
    {
      const Stress a = random_stress(random), b = random_stress(random);
      if (!within_intact_strength_on_every_plane(c, a.xx, a.yy, a.xy) ||
          !within_intact_strength_on_every_plane(c, b.xx, b.yy, b.xy))
        continue;
      ++pairs;
      EXPECT_TRUE(within_intact_strength_on_every_plane(
        c, 0.5 * (a.xx + b.xx), 0.5 * (a.yy + b.yy), 0.5 * (a.xy + b.xy)));
    }
  EXPECT_EQ(pairs, 200);
}

TEST(IntactStrength, DepthModelsInitialStressIsAccepted)
{
  // The case study's initial stress is at 0.4 of Mohr-Coulomb failure on
  // the optimal plane (d_MC = 0.4): accepted at 2 and 10 km, and a stress
  // at failure (d_MC = 1: the optimal plane on the envelope) is not.
  for (const double depth : {2000.0, 10000.0})
    {
      DepthParameters p;
      p.depth              = depth;
      const DepthState   s = depth_state(p);
      CohesiveParameters c = strengths();
      c.shear_strength     = s.shear_cohesion;
      EXPECT_TRUE(within_intact_strength_on_every_plane(
        c, s.sigma_xx, s.sigma_yy, s.sigma_xy))
        << depth;
      p.closeness_to_failure = 1;
      c.shear_strength       = depth_state(p).shear_cohesion;
      EXPECT_FALSE(within_intact_strength_on_every_plane(
        c, s.sigma_xx, s.sigma_yy, s.sigma_xy))
        << depth;
      EXPECT_NEAR(worst_plane(c, s.sigma_xx, s.sigma_yy, s.sigma_xy),
                  0,
                  1e-5 * c.shear_strength)
        << depth;
    }
}

TEST(IntactStrength, SinglePrecisionScreenAcceptsOnlyWhatTheDoubleOneDoes)
{
  // The float screen (the extrinsic insertion's per-cell pass) inside the
  // double one, also within 1e-9 to 1e-4 of the boundary, where rounding
  // decides.
  const CohesiveParameters               c = strengths();
  std::mt19937                           random(5);
  std::uniform_real_distribution<double> unit(-1, 1);
  int                                    accepted = 0, near_boundary = 0;
  for (int n = 0; n < 20000; ++n)
    {
      Stress s = random_stress(random);
      // Half the samples pulled onto the double screen's boundary along
      // the ray from zero stress (accepted) by bisection, then nudged.
      if (n % 2)
        {
          double lo = 0, hi = 1;
          for (int k = 0; k < 60; ++k)
            {
              const double t = 0.5 * (lo + hi);
              (within_intact_strength_on_every_plane(
                 c, t * s.xx, t * s.yy, t * s.xy) ?
                 lo :
                 hi)         = t;
            }
          // Nudged by 1e-9 to 1e-4 relative, log-uniform, either way.
          const double nudge = std::pow(10.0, -6.5 + 2.5 * unit(random));
          const double t     = lo * (1 + (unit(random) < 0 ? -nudge : nudge));
          s                  = {t * s.xx, t * s.yy, t * s.xy};
          ++near_boundary;
        }
      if (within_intact_strength_on_every_plane<float>(
            c, float(s.xx), float(s.yy), float(s.xy)))
        {
          ++accepted;
          EXPECT_TRUE(
            within_intact_strength_on_every_plane(c, s.xx, s.yy, s.xy))
            << s.xx << " " << s.yy << " " << s.xy;
        }
    }
  EXPECT_GT(accepted, 2000);
  EXPECT_EQ(near_boundary, 10000);
}
