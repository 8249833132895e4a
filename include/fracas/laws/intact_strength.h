#ifndef fracas_laws_intact_strength_h
#define fracas_laws_intact_strength_h

#include <fracas/laws/cohesive_point.h>

#include <algorithm>
#include <cmath>

namespace fracas::laws
{
  /**
   * The extrinsic insertion's criterion (doc/model.md 4.9): true if the total
   * tractions on an intact edge, @p normal (sigma_n, tension > 0) and
   * @p shear (tau) [Pa], reach its strength, the law's peaks at D = 0:
   * sigma_n >= C_I^p, or |tau| >= C_II^p + f_s max(0, -sigma_n).
   */
  inline bool
  beyond_intact_strength(const CohesiveParameters &c,
                         const double              normal,
                         const double              shear)
  {
    return normal >= c.tensile_strength ||
           std::abs(shear) >=
             c.shear_strength + c.static_friction * std::max(0.0, -normal);
  }

  /**
   * A screen on a whole stress tensor (@p sxx, @p syy, @p sxy [Pa], tension
   * > 0): true only if no plane under it reaches the intact strength, so that
   * beyond_intact_strength() is false for every normal. Mohr's circle
   * (centre m, radius R) must lie left of the tensile strength,
   * m + R < C_I^p, and under the line |tau| = C_II^p - f_s sigma_n, which the
   * strength C_II^p + f_s max(0, -sigma_n) never falls below:
   * R sqrt(1 + f_s^2) < C_II^p - f_s m. Both hold with a margin of 1e-9 of
   * the stresses' scale, far above the rounding of the per-edge check.
   *
   * Sufficient, not necessary (it rejects a circle that touches the line
   * where sigma_n > 0, under C_II^p). The set it accepts is convex (R is a
   * norm, m and the margin are linear or convex), so the mean of two
   * accepted stresses is accepted too: an edge between two accepted cells,
   * whose check takes the mean of their stresses, cannot fail.
   *
   * Real = float evaluates it in single precision (twice the lanes of a
   * vector register) with a margin of 1e-5 instead: far above float's
   * rounding of these few operations (a few 6e-8 of the scale), so it
   * accepts only stresses that the double test with a margin of 0.9e-5
   * accepts, a convex set inside the strength.
   */
  template <typename Real = double>
  inline bool
  within_intact_strength_on_every_plane(const CohesiveParameters &c,
                                        const Real                sxx,
                                        const Real                syy,
                                        const Real                sxy)
  {
    const Real relative_margin = sizeof(Real) < sizeof(double) ? 1e-5 : 1e-9;
    const Real tensile         = Real(c.tensile_strength),
               shear           = Real(c.shear_strength);
    const Real m = Real(0.5) * (sxx + syy), d = Real(0.5) * (sxx - syy);
    const Real radius_squared = d * d + sxy * sxy;
    const Real f              = Real(c.static_friction);
    const Real margin =
      relative_margin * (std::abs(sxx) + std::abs(syy) + std::abs(sxy) +
                         std::abs(tensile) + std::abs(shear));
    // (Squared, without a root: both sides are positive where it counts;
    // & rather than &&, so that a loop over cells has no branch.)
    const Real tensile_gap = tensile - m - margin;
    const Real shear_gap   = shear - f * m - (1 + f) * margin;
    return (tensile_gap > 0) & (shear_gap > 0) &
           (radius_squared < tensile_gap * tensile_gap) &
           (radius_squared * (1 + f * f) < shear_gap * shear_gap);
  }
} // namespace fracas::laws

#endif
