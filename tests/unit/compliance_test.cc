// Unit tests of the compliance correction of the penalty springs (plain C++,
// in laws_test): under a uniform stress, a corrected cell and its half of
// its edges' springs strain exactly as the material, with the springs' jump
// formed here directly from the traction (not from the correction's matrix).
#include <fracas/base/input_error.h>
#include <fracas/core/compliance_correction.h>

#include <gtest/gtest.h>

#include <cmath>

namespace
{
  constexpr double lambda = 2e10, mu = 3e10;

  /// One owned cell of area A with edges of the given normals and lengths,
  /// each to a ghost cell (index 1).
  fracas::core::OfflineData
  one_cell(const std::vector<std::array<double, 2>> &normals,
           const std::vector<double>                &lengths,
           const double                              area)
  {
    fracas::core::OfflineData d;
    d.cells.n_owned     = 1;
    d.cells.n_ghost     = 1;
    d.cells.area        = {area, area};
    d.cells.coordinates = std::vector<double>(12, 0.0);
    for (std::size_t e = 0; e < normals.size(); ++e)
      {
        d.interfaces.cell_minus.push_back(e % 2 ? 1 : 0); // either side
        d.interfaces.cell_plus.push_back(e % 2 ? 0 : 1);
        d.interfaces.normal.push_back(normals[e][0]);
        d.interfaces.normal.push_back(normals[e][1]);
        d.interfaces.length.push_back(lengths[e]);
      }
    return d;
  }

  /// The material's strain (Voigt, engineering shear) under sigma.
  std::array<double, 3>
  material_strain(const double s[3])
  {
    // Plane strain: eps_xx = ((l + 2m) s_xx - l s_yy) / (4 m (l + m)).
    const double det = 4 * mu * (lambda + mu);
    return {{((lambda + 2 * mu) * s[0] - lambda * s[1]) / det,
             ((lambda + 2 * mu) * s[1] - lambda * s[0]) / det,
             s[2] / mu}};
  }

  /// The cell's strain C_c^-1 sigma, solved from C_c eps = sigma.
  std::array<double, 3>
  cell_strain(const double *C, const double s[3])
  {
    // Gauss elimination on the symmetric 3x3.
    double a[3][4] = {{C[0], C[1], C[2], s[0]},
                      {C[1], C[3], C[4], s[1]},
                      {C[2], C[4], C[5], s[2]}};
    for (int k = 0; k < 3; ++k)
      for (int i = k + 1; i < 3; ++i)
        {
          const double f = a[i][k] / a[k][k];
          for (int j = k; j < 4; ++j)
            a[i][j] -= f * a[k][j];
        }
    std::array<double, 3> x{};
    for (int i = 2; i >= 0; --i)
      {
        double r = a[i][3];
        for (int j = i + 1; j < 3; ++j)
          r -= a[i][j] * x[j];
        x[i] = r / a[i][i];
      }
    return x;
  }
} // namespace

TEST(ComplianceCorrection, NoSpringsLeavesTheMaterial)
{
  const auto                          d = one_cell({{{0.6, 0.8}}}, {2.0}, 1.5);
  const fracas::core::SpringStiffness k{{0.0}, {0.0}};
  const auto C = fracas::core::compliance_corrected_stiffness(
    d, lambda, mu, k, "Interfaces/Correct spring compliance");
  const double expected[6] = {
    lambda + 2 * mu, lambda, 0, lambda + 2 * mu, 0, mu};
  for (int i = 0; i < 6; ++i)
    EXPECT_NEAR(C[i], expected[i], 1e-6 * mu);
}

TEST(ComplianceCorrection, CellAndHalfItsSpringsStrainAsTheMaterial)
{
  // Three edges of a triangle-like cell, unequal springs, k_n != k_t.
  const double                             c = std::cos(2.1), s = std::sin(2.1);
  const std::vector<std::array<double, 2>> normals = {{{0.0, -1.0}},
                                                      {{0.8, 0.6}},
                                                      {{c, s}}};
  const std::vector<double>                lengths = {100.0, 80.0, 60.0};
  const double                             area    = 2400.0;
  const fracas::core::SpringStiffness      k{{4e9, 7e9, 5e9}, {3e9, 6e9, 9e9}};
  const auto                               d = one_cell(normals, lengths, area);
  const auto C = fracas::core::compliance_corrected_stiffness(
    d, lambda, mu, k, "Interfaces/Correct spring compliance");
  for (const auto &sigma : std::vector<std::array<double, 3>>{
         {{1e6, 0, 0}}, {{0, 1e6, 0}}, {{0, 0, 1e6}}, {{-3e6, 2e6, 1.5e6}}})
    {
      std::array<double, 3> strain = cell_strain(C.data(), sigma.data());
      for (std::size_t e = 0; e < normals.size(); ++e)
        {
          // The spring's jump from its traction, in its own frame.
          const double nx = normals[e][0], ny = normals[e][1];
          const double tx = sigma[0] * nx + sigma[2] * ny,
                       ty = sigma[2] * nx + sigma[1] * ny;
          const double tn = tx * nx + ty * ny, tt = -tx * ny + ty * nx;
          const double jn = tn / k.normal[e], jt = tt / k.tangential[e];
          const double jx = jn * nx - jt * ny, jy = jn * ny + jt * nx;
          // Half of the edge's sym(j (x) n) over the cell's area.
          const double w = 0.5 * lengths[e] / area;
          strain[0] += w * jx * nx;
          strain[1] += w * jy * ny;
          strain[2] += w * (jx * ny + jy * nx);
        }
      const std::array<double, 3> expected = material_strain(sigma.data());
      for (int i = 0; i < 3; ++i)
        EXPECT_NEAR(strain[i], expected[i], 1e-12 * 1e6 / mu) << i;
    }
}

TEST(ComplianceCorrection, TooSoftSpringsNameTheParameter)
{
  const auto d = one_cell({{{1.0, 0.0}}}, {100.0}, 50.0);
  // Compliance L / (2 A k) = 1 / (1e9) against 1 / mu: far too soft.
  const fracas::core::SpringStiffness k{{1e9}, {1e9}};
  try
    {
      fracas::core::compliance_corrected_stiffness(
        d, lambda, mu, k, "Interfaces/Correct spring compliance");
      FAIL() << "no error";
    }
  catch (const fracas::InputError &e)
    {
      EXPECT_NE(std::string(e.what()).find(
                  "Interfaces/Correct spring compliance"),
                std::string::npos);
    }
}
