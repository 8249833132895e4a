// The intrinsic cohesive law's linear branch with its two points in the
// lanes of one register (include/fracas/core/pristine_pair.h), against the
// per-point loop written out as Cohesive::linear_interface runs it: the
// same decision and the same force bits, also at the edge of the branch
// and with the interface dashpot.
#include <fracas/core/pristine_pair.h>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstring>
#include <random>

using fracas::core::PristinePair;

namespace
{
  /// One interface: its normal, stiffness, length, end jumps, local nodes
  /// and the forces already on its two cells' nodes.
  struct Interface
  {
    double                nx, ny, k, length;
    double                ja[2], jb[2];
    std::uint8_t          nodes[4];
    std::array<double, 6> minus, plus;
    std::array<double, 4> last;          ///< the dashpot's last jumps
    std::array<double, 2> work;          ///< the dashpot's work per point
    std::array<double, 4> last_traction; ///< its last tractions
  };

  /// The interface dashpot, if the comparison uses it: Z_n, Z_t [Pa s/m]
  /// and 1 / dt [1/s].
  struct Dashpot
  {
    bool   on           = false;
    double impedance[2] = {2.4e7, 1.4e7};
    double inverse_dt   = 1e4;
  };

  /// The 2 km depth model's stress and strengths (C_II^p 29.5 MPa, f_s
  /// 0.6), 2-point Gauss.
  PristinePair
  pair()
  {
    PristinePair p;
    const double s0   = 0.5 - 0.5 / std::sqrt(3.0),
                 s1   = 0.5 + 0.5 / std::sqrt(3.0);
    p.s               = fracas::core::simd::xy{s0, s1};
    p.r               = fracas::core::simd::xy{1 - s0, 1 - s1};
    p.w               = fracas::core::simd::xy{0.5, 0.5};
    p.sigma0          = {{-52.2e6, -39.4e6, 17.9e6}};
    p.shear_strength  = 29.5e6;
    p.static_friction = 0.6;
    return p;
  }

  /// The per-point loop: returns whether every point sticks in compression
  /// and, if so, adds the forces to the interface's arrays.
  bool
  per_point(const PristinePair &c, Interface &in, const Dashpot &dashpot)
  {
    const double nx = in.nx, ny = in.ny, tx = ny, ty = -nx;
    const auto  &s0   = c.sigma0;
    const double txn0 = s0[0] * nx + s0[2] * ny, txn1 = s0[2] * nx + s0[1] * ny;
    const double sigma_n0 = txn0 * nx + txn1 * ny, tau0 = txn0 * ny - txn1 * nx;
    double       j[2][2], normal[2], shear[2];
    for (unsigned int q = 0; q < 2; ++q)
      {
        const double s = c.s[q];
        j[q][0]        = (1 - s) * in.ja[0] + s * in.jb[0];
        j[q][1]        = (1 - s) * in.ja[1] + s * in.jb[1];
        normal[q]      = sigma_n0 + in.k * (j[q][0] * nx + j[q][1] * ny);
        shear[q]       = tau0 + in.k * (j[q][0] * tx + j[q][1] * ty);
        if (!(normal[q] < 0) ||
            !(std::abs(shear[q]) <=
              c.shear_strength - c.static_friction * normal[q]))
          return false;
      }
    double *f[8] = {&in.minus[2 * in.nodes[0]],
                    &in.minus[2 * in.nodes[0] + 1],
                    &in.minus[2 * in.nodes[1]],
                    &in.minus[2 * in.nodes[1] + 1],
                    &in.plus[2 * in.nodes[2]],
                    &in.plus[2 * in.nodes[2] + 1],
                    &in.plus[2 * in.nodes[3]],
                    &in.plus[2 * in.nodes[3] + 1]};
    double  g[8];
    for (unsigned int k = 0; k < 8; ++k)
      g[k] = *f[k];
    for (unsigned int q = 0; q < 2; ++q)
      {
        if (dashpot.on)
          {
            // Cohesive::add_dashpot with 1 - D = 1.
            const double opening   = j[q][0] * nx + j[q][1] * ny,
                         slip      = j[q][0] * tx + j[q][1] * ty;
            const double d_opening = opening - in.last[2 * q],
                         d_slip    = slip - in.last[2 * q + 1];
            in.last[2 * q]         = opening;
            in.last[2 * q + 1]     = slip;
            const double tn =
              1.0 * dashpot.impedance[0] * d_opening * dashpot.inverse_dt;
            const double ts =
              1.0 * dashpot.impedance[1] * d_slip * dashpot.inverse_dt;
            normal[q] += tn;
            shear[q] += ts;
            // PointLedger::account_quiet_dashpot.
            double *D = &in.last_traction[2 * q];
            in.work[q] +=
              0.5 * ((D[0] + tn) * d_opening + (D[1] + ts) * d_slip);
            D[0] = tn;
            D[1] = ts;
          }
        const double dn = normal[q] - sigma_n0, dt = shear[q] - tau0;
        const double s = c.s[q], w = c.w[q] * in.length;
        const double fx = w * (dn * nx + dt * tx), fy = w * (dn * ny + dt * ty);
        g[0] += (1 - s) * fx;
        g[1] += (1 - s) * fy;
        g[2] += s * fx;
        g[3] += s * fy;
        g[4] -= (1 - s) * fx;
        g[5] -= (1 - s) * fy;
        g[6] -= s * fx;
        g[7] -= s * fy;
      }
    for (unsigned int k = 0; k < 8; ++k)
      *f[k] = g[k];
    return true;
  }

  /// The kernel: tractions(), add_dashpot() if on, add_forces().
  bool
  batched(const PristinePair &c, Interface &in, const Dashpot &dashpot)
  {
    PristinePair::Tractions t;
    if (!c.tractions(in.nx, in.ny, in.k, in.ja, in.jb, t))
      return false;
    if (dashpot.on)
      PristinePair::account_dashpot(
        PristinePair::add_dashpot(
          dashpot.impedance, dashpot.inverse_dt, in.last.data(), t),
        in.work.data(),
        in.last_traction.data());
    c.add_forces(
      in.length, t, in.nx, in.ny, in.nodes, in.minus.data(), in.plus.data());
    return true;
  }

  /// A random interface with jumps of about @p scale [m] (k = 5e10 Pa/m:
  /// 1e-4 m is 5 MPa).
  Interface
  random_interface(std::mt19937 &random, const double scale)
  {
    std::uniform_real_distribution<double> unit(-1, 1), angle(0, 2 * M_PI);
    Interface                              in;
    const double                           a = angle(random);
    in.nx                                    = std::cos(a);
    in.ny                                    = std::sin(a);
    in.k                                     = 5e10 * (1 + 0.5 * unit(random));
    in.length                                = 50 * (1 + 0.5 * unit(random));
    for (double *j : {in.ja, in.jb})
      for (unsigned int d = 0; d < 2; ++d)
        j[d] = scale * unit(random);
    // Two distinct local nodes per side, in any order.
    static const std::uint8_t orders[6][2] = {
      {0, 1}, {1, 0}, {0, 2}, {2, 0}, {1, 2}, {2, 1}};
    for (unsigned int side = 0; side < 2; ++side)
      {
        const auto &o =
          orders[std::uniform_int_distribution<int>(0, 5)(random)];
        in.nodes[2 * side]     = o[0];
        in.nodes[2 * side + 1] = o[1];
      }
    for (double &f : in.minus)
      f = 1e9 * unit(random);
    for (double &f : in.plus)
      f = 1e9 * unit(random);
    for (double &j : in.last)
      j = scale * unit(random);
    for (double &w : in.work)
      w = 1e3 * unit(random);
    for (double &t : in.last_traction)
      t = 1e6 * unit(random);
    return in;
  }

  /// Compares the two on @p in (each on its own copy); counts the
  /// decisions.
  void
  compare(const PristinePair &c,
          const Interface    &in,
          int                &sticks,
          int                &not_sticks,
          const Dashpot      &dashpot = Dashpot())
  {
    Interface  a = in, b = in;
    const bool expected = per_point(c, a, dashpot),
               got      = batched(c, b, dashpot);
    ASSERT_EQ(got, expected);
    (expected ? sticks : not_sticks) += 1;
    EXPECT_EQ(std::memcmp(a.minus.data(), b.minus.data(), sizeof(a.minus)), 0);
    EXPECT_EQ(std::memcmp(a.plus.data(), b.plus.data(), sizeof(a.plus)), 0);
    EXPECT_EQ(std::memcmp(a.last.data(), b.last.data(), sizeof(a.last)), 0);
    EXPECT_EQ(std::memcmp(a.work.data(), b.work.data(), sizeof(a.work)), 0);
    EXPECT_EQ(std::memcmp(a.last_traction.data(),
                          b.last_traction.data(),
                          sizeof(a.last_traction)),
              0);
  }

  /// 20000 random interfaces, half with jumps of 0.1 mm, half of 5 mm;
  /// both decisions must occur more than 5000 times.
  void
  compare_random(const unsigned int seed, const Dashpot &dashpot)
  {
    const PristinePair c = pair();
    std::mt19937       random(seed);
    int                sticks = 0, not_sticks = 0;
    for (int n = 0; n < 20000; ++n)
      compare(c,
              random_interface(random, n % 2 ? 1e-4 : 5e-3),
              sticks,
              not_sticks,
              dashpot);
    EXPECT_GT(sticks, 5000);
    EXPECT_GT(not_sticks, 5000);
  }
} // namespace

TEST(PristinePair, SameDecisionAndForceBitsAsThePerPointLoop)
{
  compare_random(7, Dashpot());
}

TEST(PristinePair, SameDecisionAtTheEdgeOfTheBranch)
{
  // Jumps scaled by lambda, bisected to the branch's edge (where the
  // per-point loop's decision changes), then the scales a few ulps on
  // either side of it.
  const PristinePair c = pair();
  std::mt19937       random(11);
  int                sticks = 0, not_sticks = 0, edges = 0;
  for (int n = 0; n < 2000; ++n)
    {
      const Interface base = random_interface(random, 5e-3);
      const auto      at   = [&](const double lambda) {
        Interface in = base;
        for (double *j : {in.ja, in.jb})
          for (unsigned int d = 0; d < 2; ++d)
            j[d] *= lambda;
        return in;
      };
      Interface zero = at(0);
      if (!per_point(c, zero, Dashpot()))
        continue;
      double low = 0, high = 1;
      {
        Interface one = at(1);
        if (per_point(c, one, Dashpot()))
          continue;
      }
      for (int k = 0; k < 80; ++k)
        {
          const double mid                           = 0.5 * (low + high);
          Interface    in                            = at(mid);
          (per_point(c, in, Dashpot()) ? low : high) = mid;
        }
      ++edges;
      double lambda = low;
      for (int k = 0; k < 4; ++k)
        lambda = std::nextafter(lambda, 0.0);
      for (int k = 0; k < 9; ++k, lambda = std::nextafter(lambda, 2.0))
        compare(c, at(lambda), sticks, not_sticks);
    }
  EXPECT_GT(edges, 500);
  EXPECT_GT(sticks, 500);
  EXPECT_GT(not_sticks, 500);
}

TEST(PristinePair, SameBitsWithTheDashpot)
{
  // The dashpot's traction (from the change of the jump since its last
  // one) in the forces, the last jumps it leaves, and its quiet account
  // (work and last tractions).
  Dashpot dashpot;
  dashpot.on = true;
  compare_random(13, dashpot);
}
