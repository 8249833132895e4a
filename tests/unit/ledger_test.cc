// Unit tests of the energy module's point ledger (plain C++, in laws_test):
// the leapfrog works it forms against exact energies, and the typed
// increments a law returns landing in their terms only.
#include <fracas/energy/ledger.h>

#include <gtest/gtest.h>

#include <cmath>

using fracas::energy::PointLedger;
using fracas::energy::Term;
using fracas::energy::TermSet;
using fracas::energy::WorkIncrement;

namespace
{
  /// Two Gauss-like points on one edge of normal (0.6, 0.8): the first
  /// reported here, the second by another rank.
  fracas::core::PointGeometry
  two_points()
  {
    fracas::core::PointGeometry g;
    g.n_per_interface = 2;
    g.x               = {0, 1};
    g.y               = {0, 0};
    g.weight          = {0.5, 0.5};
    g.nx              = {0.6, 0.6};
    g.ny              = {0.8, 0.8};
    g.reported        = {1, 0};
    return g;
  }

  TermSet
  terms(std::initializer_list<Term> list)
  {
    TermSet set;
    for (const Term t : list)
      set.set(unsigned(t));
    return set;
  }
} // namespace

// A linear spring T = sigma_n0 + k j_n in the normal direction on any path:
// the trapezoidal leapfrog sum is exact, W = sigma_n0 j + k j^2 / 2, and the
// change's work on the cells is -w k j^2 / 2 (reported point only).
TEST(PointLedger, SpringWorkIsExact)
{
  const auto             geometry = two_points();
  fracas::energy::Volume volume; // whole domain
  PointLedger            ledger;
  ledger.initialize(geometry, terms({}), volume);
  const double k = 3e9, sigma_n0 = -2e6, nx = 0.6, ny = 0.8;
  double       j = 0, previous = 0; // the last evaluation's traction
  for (unsigned int n = 0; n <= 200; ++n)
    {
      j = 1e-3 * std::sin(0.05 * n) + 2e-4 * std::cos(0.13 * n);
      const double traction = sigma_n0 + k * j;
      for (std::size_t p = 0; p < 2; ++p)
        ledger.account(p,
                       WorkIncrement(),
                       {geometry.weight[p],
                        nx,
                        ny,
                        j * nx,
                        j * ny,
                        traction,
                        0,
                        0,
                        0,
                        sigma_n0,
                        0,
                        previous,
                        0});
      ledger.finish_evaluation();
      previous = traction;
    }
  const double j0      = 2e-4; // the first evaluation's jump
  const double exact_w = sigma_n0 * (j - j0) + 0.5 * k * (j * j - j0 * j0);
  EXPECT_NEAR(ledger.values(Term::work)[0], exact_w, 1e-9 * std::abs(exact_w));
  EXPECT_NEAR(ledger.values(Term::work)[1], exact_w, 1e-9 * std::abs(exact_w));
  const double exact_cells = -0.5 * 0.5 * k * (j * j - j0 * j0);
  EXPECT_NEAR(ledger.work_on_bulk(), exact_cells, 1e-9 * std::abs(exact_cells));
  // Only the reported point counts in the integral.
  EXPECT_DOUBLE_EQ(ledger.reported_integral(Term::work),
                   0.5 * ledger.values(Term::work)[0]);
}

// A dashpot at constant opening rate v: D = z v, its work z v (j_N - j_0);
// the increments land in the terms kept, and nothing else is kept.
TEST(PointLedger, DashpotWorkAndTypedIncrements)
{
  const auto             geometry = two_points();
  fracas::energy::Volume volume;
  PointLedger            ledger;
  ledger.initialize(geometry,
                    terms({Term::dashpot, Term::mode_one, Term::heat}),
                    volume);
  EXPECT_TRUE(ledger.values(Term::friction).empty());
  EXPECT_TRUE(ledger.values(Term::mode_two).empty());
  const double  z = 1e7, v = 0.01, dt = 1e-3, nx = 0.6, ny = 0.8;
  WorkIncrement increment;
  increment.mode_one       = 2.5;
  increment.heat           = 0.25;
  increment.friction       = 100; // not kept: dropped
  const unsigned int steps = 50;
  for (unsigned int n = 0; n < steps; ++n)
    {
      const double j = v * dt * n;
      ledger.account(0,
                     increment,
                     {0.5,
                      nx,
                      ny,
                      j * nx,
                      j * ny,
                      z * v,
                      0,
                      z * v,
                      0,
                      0,
                      0,
                      n > 0 ? z * v : 0,
                      0});
      ledger.finish_evaluation();
    }
  const double exact = z * v * v * dt * (steps - 1);
  EXPECT_NEAR(ledger.values(Term::dashpot)[0], exact, 1e-12 * exact);
  EXPECT_NEAR(ledger.values(Term::work)[0], exact, 1e-12 * exact);
  EXPECT_DOUBLE_EQ(ledger.values(Term::mode_one)[0], 2.5 * steps);
  EXPECT_DOUBLE_EQ(ledger.values(Term::heat)[0], 0.25 * steps);
  EXPECT_EQ(ledger.values(Term::mode_one)[1], 0.0);
}
