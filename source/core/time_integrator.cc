#include <fracas/core/time_integrator.h>

#include <algorithm>

namespace fracas::core
{
  TimeIntegrator::TimeIntegrator(const OfflineData     &data,
                                 const ElasticOperator &op,
                                 GhostExchange         &exchange,
                                 const double           density)
    : data(data)
    , op(op)
    , exchange(exchange)
    , inverse_mass(data.cells.n_owned)
    , u(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , v(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , a(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
  {
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      inverse_mass[c] = 3.0 / (density * data.cells.area[c]);
  }

  void
  TimeIntegrator::compute_acceleration()
  {
    std::fill(a.begin(), a.end(), 0.0);
    exchange.start(u.data());
    op.add_cell_forces(u.data(), a.data());
    exchange.finish();
    op.add_interface_forces(u.data(), a.data(), 0, data.interfaces.n());
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        a[dofs_per_cell * std::size_t(c) + k] *= inverse_mass[c];
  }

  void
  TimeIntegrator::initialize()
  {
    compute_acceleration();
  }

  void
  TimeIntegrator::step(const double dt)
  {
    const std::size_t n    = dofs_per_cell * std::size_t(data.cells.n_owned);
    const double      half = 0.5 * dt;
    for (std::size_t k = 0; k < n; ++k)
      {
        v[k] += half * a[k];
        u[k] += dt * v[k];
      }
    compute_acceleration();
    for (std::size_t k = 0; k < n; ++k)
      v[k] += half * a[k];
  }

  double
  TimeIntegrator::kinetic_energy() const
  {
    double energy = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        double sum = 0;
        for (unsigned int k = 0; k < dofs_per_cell; ++k)
          sum += v[dofs_per_cell * std::size_t(c) + k] *
                 v[dofs_per_cell * std::size_t(c) + k];
        energy += 0.5 * sum / inverse_mass[c];
      }
    return energy;
  }
} // namespace fracas::core
