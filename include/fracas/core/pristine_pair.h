#ifndef fracas_core_pristine_pair_h
#define fracas_core_pristine_pair_h

#include <fracas/core/initial_stress_field.h>
#include <fracas/core/simd.h>

#include <cstdint>

namespace fracas::core
{
  /**
   * The linear branch of the intrinsic cohesive law on an interface with
   * two points, the points in the two lanes of one register: the elastic
   * tractions T = T0 + k [u] from the stress-free state, whether both
   * points are in compression and stick (|tau| <= C_II^p - f_s sigma_n),
   * the interface dashpot's traction if there is one, and the forces of
   * T - T0 on the edge's nodes. Under a uniform initial stress sigma0 and
   * strengths. The operations are the per-point loop's
   * (interfaces::Cohesive::linear_interface) in its order, so the results
   * are bit for bit its results (x86-64-v2 has no fused multiply-add).
   */
  struct PristinePair
  {
    simd::xy                   s, r, w; ///< per point: s, 1 - s, w_q [-]
    InitialStressField::Tensor sigma0 = {{0, 0, 0}}; ///< xx, yy, xy [Pa]
    double                     shear_strength  = 0;  ///< C_II^p [Pa]
    double                     static_friction = 0;  ///< f_s [-]

    /// The elastic tractions at both points (lanes) in the edge frame,
    /// the jumps they come from, and the initial tractions.
    struct Tractions
    {
      simd::xy jx, jy;         ///< the jump in x, y [m]
      simd::xy opening, slip;  ///< the jump in the edge frame [m]
      simd::xy normal, shear;  ///< T0 + k [u] (+ the dashpot's) [Pa]
      double   sigma_n0, tau0; ///< T0 [Pa]
    };

    /**
     * The tractions of stiffness k [Pa/m] on the edge with unit normal
     * (nx, ny) (tangent (ny, -nx)) and the jumps ja, jb (x, y) at its ends
     * a and b [m]; returns whether both points are in compression and
     * stick (false for a NaN).
     */
    bool
    tractions(const double  nx,
              const double  ny,
              const double  k,
              const double *ja,
              const double *jb,
              Tractions    &t) const
    {
      const double tx = ny, ty = -nx;
      // sigma0 . n in the edge frame.
      const auto t0 = InitialStressField::traction(sigma0, nx, ny);
      t.sigma_n0    = t0[0] * nx + t0[1] * ny;
      t.tau0        = t0[0] * ny - t0[1] * nx;
      t.jx          = r * ja[0] + s * jb[0];
      t.jy          = r * ja[1] + s * jb[1];
      t.opening     = t.jx * nx + t.jy * ny;
      t.slip        = t.jx * tx + t.jy * ty;
      t.normal      = t.sigma_n0 + k * t.opening;
      t.shear       = t.tau0 + k * t.slip;
      // (|shear| <= limit as two comparisons: the same for every number,
      // and false for a NaN, as std::abs(shear) <= limit.)
      const simd::xy limit = shear_strength - static_friction * t.normal;
      const auto     sticks =
        (t.normal < 0) & (t.shear <= limit) & (-t.shear <= limit);
      return sticks[0] & sticks[1];
    }

    /// The dashpot's traction change and the jump's change since the last
    /// evaluation (lanes: the points), in the edge frame.
    struct DashpotStep
    {
      simd::xy normal, shear;     ///< Z d[u] / dt [Pa]
      simd::xy d_opening, d_slip; ///< d[u] [m]
    };

    /**
     * The interface dashpot on an intact interface: adds Z (jump - last
     * jump) / dt to the tractions (Z = @p impedance, normal and shear
     * [Pa s/m]; @p inverse_dt [1/s], 0 at the first evaluation), and
     * replaces the points' last jumps @p last (opening, slip per point
     * [m]) by the present ones, as the per-point dashpot does. Returns the
     * step, for the accounts (account_dashpot()).
     */
    static DashpotStep
    add_dashpot(const double impedance[2],
                const double inverse_dt,
                double      *last,
                Tractions   &t)
    {
      const simd::xy first  = simd::load_xy(last),
                     second = simd::load_xy(last + 2);
      simd::store_xy(simd::xy{t.opening[0], t.slip[0]}, last);
      simd::store_xy(simd::xy{t.opening[1], t.slip[1]}, last + 2);
      const simd::xy d_opening = t.opening - simd::xy{first[0], second[0]},
                     d_slip    = t.slip - simd::xy{first[1], second[1]};
      // (The per-point product's intact factor 1 - D = 1 leaves Z.)
      const DashpotStep step = {impedance[0] * d_opening * inverse_dt,
                                impedance[1] * d_slip * inverse_dt,
                                d_opening,
                                d_slip};
      t.normal += step.normal;
      t.shear += step.shear;
      return step;
    }

    /**
     * A quiet point's dashpot account over the step, as
     * energy::PointLedger::account_quiet_dashpot: the trapezoid of the last
     * and present dashpot tractions on the jump's change added to the
     * points' works @p work, and the present tractions kept in @p last
     * (normal, shear per point).
     */
    static void
    account_dashpot(const DashpotStep &step, double *work, double *last)
    {
      const simd::xy first         = simd::load_xy(last),
                     second        = simd::load_xy(last + 2);
      const simd::xy normal_before = {first[0], second[0]},
                     shear_before  = {first[1], second[1]};
      const simd::xy increment =
        0.5 * ((normal_before + step.normal) * step.d_opening +
               (shear_before + step.shear) * step.d_slip);
      simd::store_xy(simd::load_xy(work) + increment, work);
      simd::store_xy(simd::xy{step.normal[0], step.shear[0]}, last);
      simd::store_xy(simd::xy{step.normal[1], step.shear[1]}, last + 2);
    }

    /**
     * Adds the forces of T - T0, weights w_q L (L the edge's length [m]),
     * to the nodes (local: minus a, b, plus a, b; x, y contiguous) of the
     * minus and plus cells: minus pulled toward plus; in x, y, on node a
     * with 1 - s and node b with s, point 0 then point 1.
     */
    void
    add_forces(const double        length,
               const Tractions    &t,
               const double        nx,
               const double        ny,
               const std::uint8_t *nodes,
               double             *force_minus,
               double             *force_plus) const
    {
      const double   tx = ny, ty = -nx;
      const simd::xy weight = w * length;
      const simd::xy dn = t.normal - t.sigma_n0, dt = t.shear - t.tau0;
      const simd::xy fx = weight * (dn * nx + dt * tx),
                     fy = weight * (dn * ny + dt * ty);
      const simd::xy ax = r * fx, ay = r * fy, bx = s * fx, by = s * fy;
      // Per node: x, y of point 0, then of point 1.
      const simd::xy a0 = {ax[0], ay[0]}, a1 = {ax[1], ay[1]};
      const simd::xy b0 = {bx[0], by[0]}, b1 = {bx[1], by[1]};
      add(&force_minus[2 * nodes[0]], a0, a1);
      add(&force_minus[2 * nodes[1]], b0, b1);
      add(&force_plus[2 * nodes[2]], -a0, -a1);
      add(&force_plus[2 * nodes[3]], -b0, -b1);
    }

  private:
    /// f += first, then f += second (x, y).
    static void
    add(double *f, const simd::xy &first, const simd::xy &second)
    {
      simd::store_xy((simd::load_xy(f) + first) + second, f);
    }
  };
} // namespace fracas::core

#endif
