#include <fracas/core/constant_strain.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/simd.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

namespace fracas::core
{
  namespace
  {
    bool
    any_positive(const std::vector<double> &values)
    {
      return std::any_of(values.begin(), values.end(), [](double x) {
        return x > 0;
      });
    }
  } // namespace

  ElasticOperator::ElasticOperator(
    const OfflineData         &data,
    const Material            &material,
    const std::vector<double> &damping_fraction,
    const std::vector<double> &kelvin_voigt_fraction)
    : data(data)
    , density(material.density)
    , lambda(material.lambda())
    , mu(material.mu())
  {
    if (any_positive(damping_fraction))
      {
        // Munjiza: eta_crit = 2 h sqrt(E rho), h the cell size.
        const double root =
          std::sqrt(material.youngs_modulus() * material.density);
        munjiza.resize(data.cells.n_owned);
        for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
          munjiza[c] = damping_fraction[c] * 2 * data.cells.size[c] * root;
      }
    if (any_positive(kelvin_voigt_fraction))
      kelvin_voigt = kelvin_voigt_fraction;
    combine_viscosities();
  }

  void
  ElasticOperator::set_kelvin_voigt_unit(const double cell_time_step)
  {
    kelvin_voigt_unit = cell_time_step;
    combine_viscosities();
  }

  void
  ElasticOperator::set_cell_stiffness(std::vector<double> stiffness_per_cell)
  {
    cell_stiffness = std::move(stiffness_per_cell);
  }

  void
  ElasticOperator::combine_viscosities()
  {
    viscosity_lambda.clear();
    viscosity_mu.clear();
    if (munjiza.empty() && kelvin_voigt.empty())
      return;
    viscosity_lambda.assign(data.cells.n_owned, 0.0);
    viscosity_mu.assign(data.cells.n_owned, 0.0);
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        // Munjiza's eta sym(grad v) is eta_mu = eta / 2; tau C is tau lambda,
        // tau mu.
        const double tau =
          kelvin_voigt.empty() ? 0.0 : kelvin_voigt[c] * kelvin_voigt_unit;
        viscosity_lambda[c] = tau * lambda;
        viscosity_mu[c] = (munjiza.empty() ? 0.0 : 0.5 * munjiza[c]) + tau * mu;
      }
  }


  void
  ElasticOperator::cell_stress(const double       *u,
                               const std::uint32_t c,
                               double              stress[3]) const
  {
    const double *gx = &data.cells.gradient[6 * std::size_t(c)];
    double        e[3];
    triangle_strain(gx, gx + 3, u, e);
    if (has_cell_stiffness())
      voigt_stress(&cell_stiffness[6 * std::size_t(c)], e, stress);
    else
      plane_strain_stress(lambda, mu, e, stress);
  }

  template <typename T, bool damped, bool account, bool own_stiffness>
  inline void
  ElasticOperator::advance_batch(const std::uint32_t c, const Pass &pass) const
  {
    const double  dt = pass.dt;
    double *const u = pass.u, *const v = pass.v, *const f = pass.f;
    using simd::load;
    using simd::load_cells;
    using simd::store;
    using simd::store_cells;
    const std::size_t first = 6 * std::size_t(c);
    T                 gx[3], gy[3], uc[6], vc[6], fc[6];
    {
      T g[6];
      load_cells<T, 6>(data.cells.gradient.data() + first, g);
      for (unsigned int i = 0; i < 3; ++i)
        {
          gx[i] = g[i];
          gy[i] = g[3 + i];
        }
    }
    load_cells<T, 6>(u + first, uc);
    load_cells<T, 6>(v + first, vc);
    load_cells<T, 6>(f + first, fc);
    // Leapfrog energy identity: the work of the viscous forces over
    // [t_n, t_n+1] is dt/2 (G_n + G_n+1) . v_n+1/2, G_n from v_n-1/2 (in f)
    // and G_n+1 from v_n+1/2.
    T rate_old[3] = {0, 0, 0};
    if constexpr (damped && account)
      triangle_strain(gx, gy, vc, rate_old);
    const T step_over_mass = dt * load<T>(pass.inverse_mass + c, 1);
    for (unsigned int k = 0; k < 6; ++k)
      {
        vc[k] += step_over_mass * fc[k];
        uc[k] += dt * vc[k];
      }
    T e[3];
    triangle_strain(gx, gy, uc, e);
    T s[3];
    if constexpr (own_stiffness)
      {
        T C[6];
        load_cells<T, 6>(&cell_stiffness[first], C);
        voigt_stress(C, e, s);
      }
    else
      plane_strain_stress(lambda, mu, e, s);
    const T a = load<T>(data.cells.area.data() + c, 1);
    if constexpr (damped)
      {
        // Viscous stress eta * sym(grad v): eta (edot_xx, edot_yy,
        // gammadot_xy / 2).
        T rate[3];
        triangle_strain(gx, gy, vc, rate);
        const T volumetric =
          load<T>(&viscosity_lambda[c], 1) * (rate[0] + rate[1]);
        const T eta   = load<T>(&viscosity_mu[c], 1);
        const T sv[3] = {volumetric + 2 * eta * rate[0],
                         volumetric + 2 * eta * rate[1],
                         eta * rate[2]};
        for (unsigned int k = 0; k < 3; ++k)
          s[k] += sv[k];
        if constexpr (account)
          store(load<T>(pass.dissipation + c, 1) +
                  0.5 * dt * a *
                    ((rate_old[0] + rate[0]) * sv[0] +
                     (rate_old[1] + rate[1]) * sv[1] +
                     (rate_old[2] + rate[2]) * sv[2]),
                pass.dissipation + c,
                1);
      }
    for (unsigned int i = 0; i < 3; ++i)
      {
        fc[2 * i]     = -a * (s[0] * gx[i] + s[2] * gy[i]);
        fc[2 * i + 1] = -a * (s[2] * gx[i] + s[1] * gy[i]);
      }
    store_cells<T, 6>(uc, u + first);
    store_cells<T, 6>(vc, v + first);
    store_cells<T, 6>(fc, f + first);
  }

  template <bool damped, bool account, bool own_stiffness>
  void
  ElasticOperator::cell_loop(const std::uint32_t begin,
                             const std::uint32_t end,
                             const Pass         &pass) const
  {
    // simd::width cells at a time, then the rest one by one: the same
    // arithmetic per cell either way.
    std::uint32_t c = begin;
    for (; c + simd::width <= end; c += simd::width)
      advance_batch<simd::batch, damped, account, own_stiffness>(c, pass);
    for (; c < end; ++c)
      advance_batch<double, damped, account, own_stiffness>(c, pass);
  }

  void
  ElasticOperator::advance_cells(const std::uint32_t begin,
                                 const std::uint32_t end,
                                 const double        dt,
                                 const double       *inverse_mass,
                                 double             *u,
                                 double             *v,
                                 double             *f,
                                 double             *dissipation) const
  {
    const auto run = [&](auto damped, auto accounted) -> void {
      constexpr bool d = decltype(damped)::value,
                     a = decltype(accounted)::value;
      const Pass pass{dt, inverse_mass, u, v, f, dissipation};
      if (has_cell_stiffness())
        return cell_loop<d, a, true>(begin, end, pass);
      return cell_loop<d, a, false>(begin, end, pass);
    };
    using yes = std::true_type;
    using no  = std::false_type;
    if (!has_damping())
      return run(no(), no());
    return dissipation ? run(yes(), yes()) : run(yes(), no());
  }

  template <typename T, bool own_stiffness>
  void
  ElasticOperator::stress_batch(const std::uint32_t c,
                                const double       *u,
                                double             *stress) const
  {
    const std::size_t first = 6 * std::size_t(c);
    T                 g[6], uc[6], e[3], s[3];
    simd::load_cells<T, 6>(data.cells.gradient.data() + first, g);
    simd::load_cells<T, 6>(u + first, uc);
    triangle_strain(g, g + 3, uc, e);
    if constexpr (own_stiffness)
      {
        T C[6];
        simd::load_cells<T, 6>(&cell_stiffness[first], C);
        voigt_stress(C, e, s);
      }
    else
      plane_strain_stress(lambda, mu, e, s);
    simd::store_cells<T, 3>(s, stress + 3 * std::size_t(c));
  }

  void
  ElasticOperator::compute_stress(const std::uint32_t begin,
                                  const std::uint32_t end,
                                  const double       *u,
                                  double             *stress) const
  {
    // The stress law chosen once per pass, simd::width cells at a time.
    const auto run = [&](auto own_stiffness) {
      constexpr bool own = decltype(own_stiffness)::value;
      std::uint32_t  c   = begin;
      for (; c + simd::width <= end; c += simd::width)
        stress_batch<simd::batch, own>(c, u, stress);
      for (; c < end; ++c)
        stress_batch<double, own>(c, u, stress);
    };
    if (has_cell_stiffness())
      run(std::true_type());
    else
      run(std::false_type());
  }

  double
  ElasticOperator::strain_energy(const double *u) const
  {
    double energy = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        const double *gx = &data.cells.gradient[6 * std::size_t(c)];
        double        e[3], s[3];
        triangle_strain(gx, gx + 3, u + 6 * std::size_t(c), e);
        cell_stress(u + 6 * std::size_t(c), c, s);
        energy +=
          0.5 * data.cells.area[c] * (s[0] * e[0] + s[1] * e[1] + s[2] * e[2]);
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

    /**
     * Largest eigenvalue of A B^T D B / m (m = rho A / 3) for a cell: the
     * non-zero eigenvalues are those of 3/rho L^T (B B^T) L, D = L L^T.
     */
    double
    element_eigenvalue(const double *gx,
                       const double *gy,
                       const double  L[3][3],
                       const double  density)
    {
      double B[3][6] = {};
      for (int i = 0; i < 3; ++i)
        {
          B[0][2 * i]     = gx[i];
          B[1][2 * i + 1] = gy[i];
          B[2][2 * i]     = gy[i];
          B[2][2 * i + 1] = gx[i];
        }
      double BBt[3][3] = {}, S[3][3] = {};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 6; ++k)
            BBt[i][j] += B[i][k] * B[j][k];
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          for (int k = 0; k < 3; ++k)
            for (int l = 0; l < 3; ++l)
              S[i][j] += L[k][i] * BBt[k][l] * L[l][j];
      return 3 * largest_eigenvalue(S) / density;
    }

    /// Lower Cholesky factor L (D = L L^T) of a symmetric positive definite
    /// 3x3 D given by its 6 upper entries D00 D01 D02 D11 D12 D22.
    void
    cholesky(const double *D, double L[3][3])
    {
      const double l00 = std::sqrt(D[0]);
      const double l10 = D[1] / l00, l20 = D[2] / l00;
      const double l11     = std::sqrt(D[3] - l10 * l10);
      const double l21     = (D[4] - l20 * l10) / l11;
      const double l22     = std::sqrt(D[5] - l20 * l20 - l21 * l21);
      const double M[3][3] = {{l00, 0, 0}, {l10, l11, 0}, {l20, l21, l22}};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          L[i][j] = M[i][j];
    }
  } // namespace

  double
  ElasticOperator::max_element_eigenvalue() const
  {
    const double isotropic[6] = {
      lambda + 2 * mu, lambda, 0, lambda + 2 * mu, 0, mu};
    double bound = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        const double *D = has_cell_stiffness() ?
                            &cell_stiffness[6 * std::size_t(c)] :
                            isotropic;
        double        L[3][3];
        cholesky(D, L);
        const double *gx = &data.cells.gradient[6 * std::size_t(c)];
        bound = std::max(bound, element_eigenvalue(gx, gx + 3, L, density));
      }
    return bound;
  }

  double
  ElasticOperator::max_damping_rate() const
  {
    double rate = 0;
    for (std::uint32_t c = 0; c < viscosity_mu.size(); ++c)
      {
        // Cholesky factor of the viscous D (Voigt, engineering shear):
        // [[l + 2m, l, 0], [l, l + 2m, 0], [0, 0, m]].
        const double l = viscosity_lambda[c], m = viscosity_mu[c];
        if (l + 2 * m <= 0)
          continue;
        const double  l00 = std::sqrt(l + 2 * m), l10 = l / l00;
        const double  L[3][3] = {{l00, 0, 0},
                                 {l10, std::sqrt(l + 2 * m - l10 * l10), 0},
                                 {0, 0, std::sqrt(m)}};
        const double *gx      = &data.cells.gradient[6 * std::size_t(c)];
        rate = std::max(rate, element_eigenvalue(gx, gx + 3, L, density));
      }
    return rate;
  }
} // namespace fracas::core
