// Unit tests of the cell pass (plain C++, in laws_test): the cells taken two
// at a time (core::simd::batch) give bit for bit what one cell at a time
// gives, with and without damping, its accounts and cells' own stiffness;
// and the forces of a uniform strain are the tractions on the opposite
// edges, formed here from the coordinates (not from the gradients).
#include <fracas/core/elastic_operator.h>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>

namespace
{
  using fracas::core::ElasticOperator;
  using fracas::core::OfflineData;

  constexpr unsigned int n_cells = 5; // two batches and one cell left

  /// n_cells owned triangles of different shapes, with their areas,
  /// shortest altitudes and shape-function gradients.
  OfflineData
  triangles()
  {
    OfflineData                            d;
    std::mt19937                           random(7);
    std::uniform_real_distribution<double> jitter(-0.3, 0.3);
    d.cells.n_owned = n_cells;
    for (unsigned int c = 0; c < n_cells; ++c)
      {
        const double x[3] = {0.0 + c,
                             1.0 + c + jitter(random),
                             c + jitter(random)};
        const double y[3] = {0.0, 0.1 * jitter(random), 1.0 + jitter(random)};
        const double area =
          0.5 * ((x[1] - x[0]) * (y[2] - y[0]) - (x[2] - x[0]) * (y[1] - y[0]));
        d.cells.area.push_back(area);
        d.cells.size.push_back(0.5);
        d.cells.global_index.push_back(c);
        for (unsigned int i = 0; i < 3; ++i)
          {
            d.cells.coordinates.push_back(x[i]);
            d.cells.coordinates.push_back(y[i]);
          }
        // grad N_i = (y_j - y_k, x_k - x_j) / 2A, (i, j, k) cyclic.
        for (unsigned int i = 0; i < 3; ++i)
          d.cells.gradient.push_back((y[(i + 1) % 3] - y[(i + 2) % 3]) /
                                     (2 * area));
        for (unsigned int i = 0; i < 3; ++i)
          d.cells.gradient.push_back((x[(i + 2) % 3] - x[(i + 1) % 3]) /
                                     (2 * area));
      }
    return d;
  }

  struct State
  {
    std::vector<double> u, v, f, dissipation;
  };

  State
  random_state()
  {
    std::mt19937                           random(11);
    std::uniform_real_distribution<double> value(-1e-3, 1e-3);
    State                                  s;
    for (unsigned int k = 0; k < 6 * n_cells; ++k)
      {
        s.u.push_back(value(random));
        s.v.push_back(value(random));
        s.f.push_back(1e9 * value(random));
      }
    s.dissipation.assign(n_cells, 0.25);
    return s;
  }

  bool
  same_bits(const std::vector<double> &a, const std::vector<double> &b)
  {
    return a.size() == b.size() &&
           std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
  }

  /// advance_cells() over all cells at once and cell by cell, then
  /// compute_stress() likewise: the same bits.
  void
  expect_batches_as_single_cells(const ElasticOperator &op, const bool account)
  {
    std::vector<double> inverse_mass;
    for (unsigned int c = 0; c < n_cells; ++c)
      inverse_mass.push_back(1.0 / (2700.0 * (0.3 + 0.1 * c)));
    State all = random_state(), one = all;
    op.advance_cells(0,
                     n_cells,
                     1e-4,
                     inverse_mass.data(),
                     all.u.data(),
                     all.v.data(),
                     all.f.data(),
                     account ? all.dissipation.data() : nullptr);
    for (unsigned int c = 0; c < n_cells; ++c)
      op.advance_cells(c,
                       c + 1,
                       1e-4,
                       inverse_mass.data(),
                       one.u.data(),
                       one.v.data(),
                       one.f.data(),
                       account ? one.dissipation.data() : nullptr);
    EXPECT_TRUE(same_bits(all.u, one.u));
    EXPECT_TRUE(same_bits(all.v, one.v));
    EXPECT_TRUE(same_bits(all.f, one.f));
    EXPECT_TRUE(same_bits(all.dissipation, one.dissipation));
    if (account)
      {
        EXPECT_NE(all.dissipation[0], 0.25); // the accounts did run
      }
    std::vector<double> stress_all(3 * n_cells), stress_one(3 * n_cells);
    op.compute_stress(0, n_cells, all.u.data(), stress_all.data());
    for (unsigned int c = 0; c < n_cells; ++c)
      op.compute_stress(c, c + 1, all.u.data(), stress_one.data());
    EXPECT_TRUE(same_bits(stress_all, stress_one));
    EXPECT_NE(stress_all[3 * (n_cells - 1)], 0.0);
  }
} // namespace

TEST(CellPass, BatchesGiveTheSingleCellsBitForBit)
{
  const OfflineData d = triangles();
  expect_batches_as_single_cells(ElasticOperator(d, {}, {}), false);
}

TEST(CellPass, BatchesGiveTheSingleCellsBitForBitWithDamping)
{
  const OfflineData         d = triangles();
  const std::vector<double> fraction{0.1, 0.2, 0.3, 0.4, 0.5};
  ElasticOperator           op(d, {}, fraction, fraction);
  op.set_kelvin_voigt_unit(1e-4);
  expect_batches_as_single_cells(op, false);
  expect_batches_as_single_cells(op, true);
}

TEST(CellPass, BatchesGiveTheSingleCellsBitForBitWithOwnStiffness)
{
  const OfflineData   d = triangles();
  ElasticOperator     op(d, {}, {});
  std::vector<double> stiffness;
  for (unsigned int c = 0; c < n_cells; ++c)
    for (const double C : {9e10, 3e10, 1e9, 8e10, 2e9, 2.5e10})
      stiffness.push_back(C * (1 + 0.01 * c));
  op.set_cell_stiffness(stiffness);
  expect_batches_as_single_cells(op, false);
}

TEST(CellPass, UniformStrainGivesTheOppositeEdgesTractions)
{
  // u = G x with a uniform displacement gradient G (plus a translation):
  // node i's force is half the traction sigma n L on the edge opposite it
  // (outward normal n, length L), here from the coordinates alone.
  const OfflineData            d = triangles();
  const fracas::core::Material material;
  const ElasticOperator        op(d, material, {});
  const double                 G[2][2] = {{1e-4, -3e-5}, {7e-5, -2e-4}};
  std::vector<double> u(6 * n_cells), v(6 * n_cells, 0.0), f(6 * n_cells, 0.0),
    inverse_mass(n_cells, 1.0);
  for (unsigned int k = 0; k < 3 * n_cells; ++k)
    {
      const double x = d.cells.coordinates[2 * k],
                   y = d.cells.coordinates[2 * k + 1];
      u[2 * k]       = 0.3 + G[0][0] * x + G[0][1] * y;
      u[2 * k + 1]   = -0.2 + G[1][0] * x + G[1][1] * y;
    }
  op.advance_cells(0,
                   n_cells,
                   0.0,
                   inverse_mass.data(),
                   u.data(),
                   v.data(),
                   f.data(),
                   nullptr);
  const double lambda = material.lambda(), mu = material.mu();
  const double exx = G[0][0], eyy = G[1][1], exy = 0.5 * (G[0][1] + G[1][0]);
  const double sxx = lambda * (exx + eyy) + 2 * mu * exx,
               syy = lambda * (exx + eyy) + 2 * mu * eyy, sxy = 2 * mu * exy;
  unsigned int compared = 0;
  for (unsigned int c = 0; c < n_cells; ++c)
    for (unsigned int i = 0; i < 3; ++i)
      {
        const double      *p = &d.cells.coordinates[6 * c];
        const unsigned int j = (i + 1) % 3, k = (i + 2) % 3;
        // The edge j -> k of a counter-clockwise triangle: n L is its
        // vector turned clockwise.
        const double nx    = p[2 * k + 1] - p[2 * j + 1],
                     ny    = -(p[2 * k] - p[2 * j]);
        const double fx    = 0.5 * (sxx * nx + sxy * ny),
                     fy    = 0.5 * (sxy * nx + syy * ny);
        const double scale = std::abs(sxx) + std::abs(syy) + std::abs(sxy);
        EXPECT_NEAR(f[6 * c + 2 * i], fx, 1e-12 * scale);
        EXPECT_NEAR(f[6 * c + 2 * i + 1], fy, 1e-12 * scale);
        compared += 2;
      }
  EXPECT_EQ(compared, 6 * n_cells);
}
