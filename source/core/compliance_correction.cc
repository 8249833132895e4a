#include <fracas/base/input_error.h>
#include <fracas/core/compliance_correction.h>

#include <cmath>
#include <string>

namespace fracas::core
{
  namespace
  {
    using Matrix = double[3][3];

    /// The plane-strain compliance C^-1 (Voigt, engineering shear).
    void
    material_compliance(const double lambda, const double mu, Matrix S)
    {
      // C = [[l + 2m, l, 0], [l, l + 2m, 0], [0, 0, m]].
      const double a = lambda + 2 * mu, b = lambda, det = a * a - b * b;
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          S[i][j] = 0;
      S[0][0] = S[1][1] = a / det;
      S[0][1] = S[1][0] = -b / det;
      S[2][2]           = 1 / mu;
    }

    /**
     * Adds w P to S: P sigma = sym([u] (x) n) (Voigt, engineering shear),
     * [u] = (n n / k_n + t t / k_t) sigma n. With T sigma = sigma n,
     * T = [[nx, 0, ny], [0, ny, nx]], the strain is T^T [u]: P = T^T K^-1 T.
     */
    void
    add_spring(const double nx,
               const double ny,
               const double kn,
               const double kt,
               const double w,
               Matrix       S)
    {
      // K^-1 in x, y: n n / kn + t t / kt, t = (-ny, nx).
      const double a00     = nx * nx / kn + ny * ny / kt;
      const double a01     = nx * ny / kn - nx * ny / kt;
      const double a11     = ny * ny / kn + nx * nx / kt;
      const double T[2][3] = {{nx, 0, ny}, {0, ny, nx}};
      const double A[2][2] = {{a00, a01}, {a01, a11}};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int p = 0; p < 2; ++p)
            for (int q = 0; q < 2; ++q)
              S[i][j] += w * T[p][i] * A[p][q] * T[q][j];
    }

    /// Sylvester's criterion.
    bool
    positive_definite(const Matrix M)
    {
      const double m1 = M[0][0];
      const double m2 = M[0][0] * M[1][1] - M[0][1] * M[1][0];
      const double m3 = M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) -
                        M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
                        M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0]);
      return m1 > 0 && m2 > 0 && m3 > 0;
    }

    /// The 6 upper entries of the inverse of a symmetric 3x3 matrix.
    void
    symmetric_inverse(const Matrix M, double *C)
    {
      const double c00 = M[1][1] * M[2][2] - M[1][2] * M[1][2];
      const double c01 = M[0][2] * M[1][2] - M[0][1] * M[2][2];
      const double c02 = M[0][1] * M[1][2] - M[0][2] * M[1][1];
      const double c11 = M[0][0] * M[2][2] - M[0][2] * M[0][2];
      const double c12 = M[0][1] * M[0][2] - M[0][0] * M[1][2];
      const double c22 = M[0][0] * M[1][1] - M[0][1] * M[0][1];
      const double det = M[0][0] * c00 + M[0][1] * c01 + M[0][2] * c02;
      C[0]             = c00 / det;
      C[1]             = c01 / det;
      C[2]             = c02 / det;
      C[3]             = c11 / det;
      C[4]             = c12 / det;
      C[5]             = c22 / det;
    }
  } // namespace

  std::vector<double>
  compliance_corrected_stiffness(const OfflineData     &data,
                                 const double           lambda,
                                 const double           mu,
                                 const SpringStiffness &springs,
                                 const std::string     &parameter,
                                 const double           smallest_fraction)
  {
    const unsigned int  n = data.cells.n_owned;
    std::vector<Matrix> S(n);
    for (unsigned int c = 0; c < n; ++c)
      material_compliance(lambda, mu, S[c]);
    const Interfaces &in = data.interfaces;
    for (std::uint32_t i = 0; i < in.n(); ++i)
      {
        const double kn = springs.normal[i], kt = springs.tangential[i];
        if (!(kn > 0 && kt > 0))
          continue;
        const double nx = in.normal[2 * std::size_t(i)],
                     ny = in.normal[2 * std::size_t(i) + 1];
        for (const std::uint32_t c : {in.cell_minus[i], in.cell_plus[i]})
          if (c < n)
            add_spring(
              nx, ny, kn, kt, -0.5 * in.length[i] / data.cells.area[c], S[c]);
      }
    Matrix S0;
    material_compliance(lambda, mu, S0);
    std::vector<double> C(6 * std::size_t(n));
    for (unsigned int c = 0; c < n; ++c)
      {
        Matrix margin;
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            margin[i][j] = S[c][i][j] - smallest_fraction * S0[i][j];
        if (!positive_definite(margin))
          throw InputError(
            parameter + ": the springs on the edges of a cell at (" +
            std::to_string(data.cells.coordinates[6 * std::size_t(c)]) + ", " +
            std::to_string(data.cells.coordinates[6 * std::size_t(c) + 1]) +
            ") m are too soft to be corrected (their compliance exceeds " +
            std::to_string(1 - smallest_fraction) +
            " of the cell's): raise the springs' stiffness (Penalty factor, "
            "Elastic loading factor) or switch the correction off.");
        symmetric_inverse(S[c], &C[6 * std::size_t(c)]);
      }
    return C;
  }
} // namespace fracas::core
