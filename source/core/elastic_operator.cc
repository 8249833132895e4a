#include <fracas/core/elastic_operator.h>

#include <algorithm>
#include <cmath>

namespace fracas::core
{
  EdgeQuadrature::EdgeQuadrature(const unsigned int points_per_edge)
  {
    n = points_per_edge;
    if (n == 1)
      {
        s[0] = 0.5;
        w[0] = 1.0;
      }
  }

  ElasticOperator::ElasticOperator(const OfflineData &data,
                                   const Material    &material,
                                   const double       penalty_factor,
                                   const unsigned int points_per_edge)
    : data(data)
    , density(material.density)
    , lambda(material.lambda())
    , mu(material.mu())
    , youngs(material.youngs_modulus())
    , penalty_factor(penalty_factor)
    , quadrature(points_per_edge)
  {}

  void
  ElasticOperator::cell_stress(const double       *u,
                               const std::uint32_t c,
                               double              stress[3]) const
  {
    const double *gx  = &data.cells.gradient[6 * std::size_t(c)];
    const double *gy  = gx + 3;
    const double  exx = gx[0] * u[0] + gx[1] * u[2] + gx[2] * u[4];
    const double  eyy = gy[0] * u[1] + gy[1] * u[3] + gy[2] * u[5];
    const double  gxy = gy[0] * u[0] + gy[1] * u[2] + gy[2] * u[4] +
                       gx[0] * u[1] + gx[1] * u[3] + gx[2] * u[5];
    const double trace = exx + eyy;
    stress[0]          = lambda * trace + 2 * mu * exx;
    stress[1]          = lambda * trace + 2 * mu * eyy;
    stress[2]          = mu * gxy;
  }

  void
  ElasticOperator::add_cell_forces(const double *u, double *force) const
  {
    const std::uint32_t n    = data.cells.n_owned;
    const double       *area = data.cells.area.data();
    const double       *grad = data.cells.gradient.data();
    for (std::uint32_t c = 0; c < n; ++c)
      {
        double sigma[3];
        cell_stress(u + 6 * std::size_t(c), c, sigma);
        const double *gx = grad + 6 * std::size_t(c);
        const double *gy = gx + 3;
        double       *f  = force + 6 * std::size_t(c);
        const double  a  = area[c];
        for (unsigned int i = 0; i < 3; ++i)
          {
            f[2 * i] -= a * (sigma[0] * gx[i] + sigma[2] * gy[i]);
            f[2 * i + 1] -= a * (sigma[2] * gx[i] + sigma[1] * gy[i]);
          }
      }
  }

  void
  ElasticOperator::add_interface_forces(const double       *u,
                                        double             *force,
                                        const std::uint32_t begin,
                                        const std::uint32_t end) const
  {
    const Interfaces &in = data.interfaces;
    for (std::uint32_t i = begin; i < end; ++i)
      {
        const std::size_t m       = 6 * std::size_t(in.cell_minus[i]),
                          p       = 6 * std::size_t(in.cell_plus[i]);
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const std::size_t   ma = m + 2 * nodes[0], mb = m + 2 * nodes[1];
        const std::size_t   pa = p + 2 * nodes[2], pb = p + 2 * nodes[3];
        const double        jump_a[2] = {u[pa] - u[ma], u[pa + 1] - u[ma + 1]};
        const double        jump_b[2] = {u[pb] - u[mb], u[pb + 1] - u[mb + 1]};
        const double        k_length =
          penalty_factor * youngs / in.size[i] * in.length[i];
        double fa[2] = {0, 0}, fb[2] = {0, 0};
        for (unsigned int q = 0; q < quadrature.n; ++q)
          {
            const double s = quadrature.s[q], w = quadrature.w[q] * k_length;
            for (unsigned int d = 0; d < 2; ++d)
              {
                const double t = w * ((1 - s) * jump_a[d] + s * jump_b[d]);
                fa[d] += (1 - s) * t;
                fb[d] += s * t;
              }
          }
        for (unsigned int d = 0; d < 2; ++d)
          {
            force[ma + d] += fa[d];
            force[mb + d] += fb[d];
            force[pa + d] -= fa[d];
            force[pb + d] -= fb[d];
          }
      }
  }

  void
  ElasticOperator::apply(const std::vector<double> &u,
                         std::vector<double>       &force) const
  {
    std::fill(force.begin(), force.end(), 0.0);
    add_cell_forces(u.data(), force.data());
    add_interface_forces(u.data(), force.data(), 0, data.interfaces.n());
  }

  double
  ElasticOperator::cell_strain_energy(const std::vector<double> &u) const
  {
    double energy = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        const double *uc = &u[6 * std::size_t(c)];
        double        sigma[3];
        cell_stress(uc, c, sigma);
        const double *gx  = &data.cells.gradient[6 * std::size_t(c)];
        const double *gy  = gx + 3;
        const double  exx = gx[0] * uc[0] + gx[1] * uc[2] + gx[2] * uc[4];
        const double  eyy = gy[0] * uc[1] + gy[1] * uc[3] + gy[2] * uc[5];
        const double  gxy = gy[0] * uc[0] + gy[1] * uc[2] + gy[2] * uc[4] +
                           gx[0] * uc[1] + gx[1] * uc[3] + gx[2] * uc[5];
        energy += 0.5 * data.cells.area[c] *
                  (sigma[0] * exx + sigma[1] * eyy + sigma[2] * gxy);
      }
    return energy;
  }

  double
  ElasticOperator::interface_energy(const std::vector<double> &u) const
  {
    const Interfaces &in     = data.interfaces;
    double            energy = 0;
    for (std::uint32_t i = 0; i < in.n(); ++i)
      {
        if (!(in.owned[i] & 1))
          continue;
        const std::size_t m       = 6 * std::size_t(in.cell_minus[i]),
                          p       = 6 * std::size_t(in.cell_plus[i]);
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        const double        k_length =
          penalty_factor * youngs / in.size[i] * in.length[i];
        for (unsigned int q = 0; q < quadrature.n; ++q)
          for (unsigned int d = 0; d < 2; ++d)
            {
              const double s = quadrature.s[q];
              const double ja =
                u[p + 2 * nodes[2] + d] - u[m + 2 * nodes[0] + d];
              const double jb =
                u[p + 2 * nodes[3] + d] - u[m + 2 * nodes[1] + d];
              const double j = (1 - s) * ja + s * jb;
              energy += 0.5 * quadrature.w[q] * k_length * j * j;
            }
      }
    return energy;
  }

  namespace
  {
    /// Largest eigenvalue of a symmetric 3x3 matrix (trigonometric formula).
    double
    largest_eigenvalue(const double a[3][3])
    {
      const double p1 =
        a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
      const double q  = (a[0][0] + a[1][1] + a[2][2]) / 3;
      const double p2 = (a[0][0] - q) * (a[0][0] - q) +
                        (a[1][1] - q) * (a[1][1] - q) +
                        (a[2][2] - q) * (a[2][2] - q) + 2 * p1;
      const double p = std::sqrt(p2 / 6);
      if (p == 0)
        return q;
      double b[3][3];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          b[i][j] = (a[i][j] - (i == j ? q : 0)) / p;
      const double det = b[0][0] * (b[1][1] * b[2][2] - b[1][2] * b[2][1]) -
                         b[0][1] * (b[1][0] * b[2][2] - b[1][2] * b[2][0]) +
                         b[0][2] * (b[1][0] * b[2][1] - b[1][1] * b[2][0]);
      const double r = std::clamp(det / 2, -1.0, 1.0);
      return q + 2 * p * std::cos(std::acos(r) / 3);
    }
  } // namespace

  double
  ElasticOperator::max_eigenvalue_bound() const
  {
    // Elements: the non-zero eigenvalues of K_e = A B^T D B are those of
    // A L^T (B B^T) L with D = L L^T (Cholesky); mass per node rho A / 3.
    const double l00 = std::sqrt(lambda + 2 * mu), l10 = lambda / l00,
                 l11           = std::sqrt(lambda + 2 * mu - l10 * l10),
                 l22           = std::sqrt(mu);
    const double L[3][3]       = {{l00, 0, 0}, {l10, l11, 0}, {0, 0, l22}};
    double       element_bound = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        const double *gx = &data.cells.gradient[6 * std::size_t(c)];
        const double *gy = gx + 3;
        // Rows of B (Voigt: xx, yy, engineering xy) over the 6 dofs.
        double B[3][6] = {};
        for (int i = 0; i < 3; ++i)
          {
            B[0][2 * i]     = gx[i];
            B[1][2 * i + 1] = gy[i];
            B[2][2 * i]     = gy[i];
            B[2][2 * i + 1] = gx[i];
          }
        double BBt[3][3] = {}, S[3][3] = {}, tmp[3][3] = {};
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 6; ++k)
              BBt[i][j] += B[i][k] * B[j][k];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
              tmp[i][j] += BBt[i][k] * L[k][j];
        for (int i = 0; i < 3; ++i)
          for (int j = 0; j < 3; ++j)
            for (int k = 0; k < 3; ++k)
              S[i][j] += L[k][i] * tmp[k][j];
        // lambda_max(K_e) / m with K_e = A (...), m = rho A / 3: the areas
        // cancel.
        element_bound =
          std::max(element_bound, 3 * largest_eigenvalue(S) / density);
      }

    // Interfaces: Gershgorin row sum k L per edge (both quadratures), summed
    // over the edges at a node, divided by the node's mass.
    std::vector<double> row_sum(3 * std::size_t(data.cells.n_total()), 0.0);
    const Interfaces   &in = data.interfaces;
    for (std::uint32_t i = 0; i < in.n(); ++i)
      {
        const double k_length =
          penalty_factor * youngs / in.size[i] * in.length[i];
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        row_sum[3 * std::size_t(in.cell_minus[i]) + nodes[0]] += k_length;
        row_sum[3 * std::size_t(in.cell_minus[i]) + nodes[1]] += k_length;
        row_sum[3 * std::size_t(in.cell_plus[i]) + nodes[2]] += k_length;
        row_sum[3 * std::size_t(in.cell_plus[i]) + nodes[3]] += k_length;
      }
    double interface_bound = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      for (unsigned int node = 0; node < 3; ++node)
        interface_bound = std::max(interface_bound,
                                   row_sum[3 * std::size_t(c) + node] * 3 /
                                     (density * data.cells.area[c]));
    return element_bound + interface_bound;
  }
} // namespace fracas::core
