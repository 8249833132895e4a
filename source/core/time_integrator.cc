#include <fracas/core/time_integrator.h>

#include <algorithm>

namespace fracas::core
{
  TimeIntegrator::TimeIntegrator(
    const OfflineData                                   &data,
    const ElasticOperator                               &op,
    const std::vector<const interfaces::InterfaceLaw *> &laws,
    const BoundaryConditions                            &boundary,
    const PointSource                                   &source,
    GhostExchange                                       &exchange,
    const double                                         density)
    : data(data)
    , op(op)
    , laws(laws)
    , boundary(boundary)
    , source(source)
    , exchange(exchange)
    , mass(data.cells.n_total())
    , inverse_mass(data.cells.n_total())
    , u(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , v(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , a(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , dashpot_velocity(2 * boundary.dashpots().size())
  {
    for (std::uint32_t c = 0; c < data.cells.n_total(); ++c)
      {
        mass[c]         = density * data.cells.area[c] / 3.0;
        inverse_mass[c] = 1.0 / mass[c];
      }
  }

  void
  TimeIntegrator::compute_forces(const double time, const double dt)
  {
    // a holds the forces until update_velocity_and_acceleration().
    std::fill(a.begin() + dofs_per_cell * std::size_t(data.cells.n_owned),
              a.end(),
              0.0);
    exchange.start(u.data());
    const double dissipated =
      op.set_cell_forces(u.data(), v.data(), a.data(), dt, accounting);
    exchange.finish();
    for (const auto *law : laws)
      law->add_forces(u.data(), a.data());
    boundary.add_penalty_forces(u.data(), a.data());
    source.add_force(time, a.data());
    account.viscous += dissipated;
  }

  void
  TimeIntegrator::update_velocity_and_acceleration(const double dt)
  {
    const double half     = 0.5 * dt;
    const auto  &dashpots = boundary.dashpots();
    // Dashpot nodes: (m I + dt/2 C) v = m v_half + dt/2 F, solved per node.
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        const auto  &d   = dashpots[k];
        const double m   = mass[d.dof / dofs_per_cell];
        const double rx  = m * v[d.dof] + half * a[d.dof],
                     ry  = m * v[d.dof + 1] + half * a[d.dof + 1];
        const double axx = m + half * d.xx, ayy = m + half * d.yy,
                     axy            = half * d.xy;
        const double det            = axx * ayy - axy * axy;
        dashpot_velocity[2 * k]     = (ayy * rx - axy * ry) / det;
        dashpot_velocity[2 * k + 1] = (axx * ry - axy * rx) / det;
      }
    const std::uint32_t n = data.cells.n_owned;
    for (std::uint32_t c = 0; c < n; ++c)
      {
        const double inv = inverse_mass[c];
        double      *vc  = &v[dofs_per_cell * std::size_t(c)],
               *ac       = &a[dofs_per_cell * std::size_t(c)];
        for (unsigned int k = 0; k < dofs_per_cell; ++k)
          {
            ac[k] *= inv;
            vc[k] += half * ac[k];
          }
      }
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        const auto  &d   = dashpots[k];
        const double inv = inverse_mass[d.dof / dofs_per_cell];
        const double vx  = dashpot_velocity[2 * k],
                     vy  = dashpot_velocity[2 * k + 1];
        v[d.dof]         = vx;
        v[d.dof + 1]     = vy;
        a[d.dof] -= inv * (d.xx * vx + d.xy * vy);
        a[d.dof + 1] -= inv * (d.xy * vx + d.yy * vy);
      }
  }

  void
  TimeIntegrator::initialize(const double time)
  {
    compute_forces(time, 0.0);
    // At t = 0 the dashpot force is -C v(0), explicit.
    update_velocity_and_acceleration(0.0);
    last_absorbed_power = boundary.absorbed_power(v.data());
    last_source_power   = source.work_rate(time, v.data());
  }

  void
  TimeIntegrator::step(const double time, const double dt)
  {
    const std::size_t n    = dofs_per_cell * std::size_t(data.cells.n_owned);
    const double      half = 0.5 * dt;
    for (std::size_t k = 0; k < n; ++k)
      {
        v[k] += half * a[k];
        u[k] += dt * v[k];
      }
    compute_forces(time + dt, dt);
    update_velocity_and_acceleration(dt);
    if (accounting)
      {
        const double absorbed_power = boundary.absorbed_power(v.data());
        const double source_power   = source.work_rate(time + dt, v.data());
        account.absorbed += half * (last_absorbed_power + absorbed_power);
        account.source_work += half * (last_source_power + source_power);
        last_absorbed_power = absorbed_power;
        last_source_power   = source_power;
      }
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
        energy += 0.5 * sum * mass[c];
      }
    return energy;
  }

  double
  TimeIntegrator::stored_interface_energy() const
  {
    double energy = boundary.penalty_energy(u.data());
    for (const auto *law : laws)
      energy += law->stored_energy(u.data());
    return energy;
  }
} // namespace fracas::core
