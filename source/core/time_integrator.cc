#include <fracas/base/input_error.h>
#include <fracas/core/node_ties.h>
#include <fracas/core/time_integrator.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>

namespace fracas::core
{
  TimeIntegrator::TimeIntegrator(const OfflineData        &data,
                                 ElasticOperator          &op,
                                 Couplings                &couplings,
                                 const BoundaryConditions &boundary,
                                 const PointSource        &source,
                                 GhostExchange            &exchange,
                                 const double              density,
                                 const TimeParameters     &parameters)
    : data(data)
    , op(op)
    , couplings(couplings)
    , boundary(boundary)
    , source(source)
    , exchange(exchange)
    , time_parameters(parameters)
    , mass(data.cells.n_total())
    , inverse_mass(data.cells.n_total())
    , u(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , v(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
    , f(dofs_per_cell * std::size_t(data.cells.n_total()), 0.0)
  {
    for (std::uint32_t c = 0; c < data.cells.n_total(); ++c)
      {
        mass[c]         = density * data.cells.area[c] / 3.0;
        inverse_mass[c] = 1.0 / mass[c];
      }
    if (couplings.needs_cell_stress())
      stress.assign(3 * std::size_t(data.cells.n_total()), 0.0);
    group_tied_dashpots();
  }

  void
  TimeIntegrator::group_tied_dashpots()
  {
    ties                 = couplings.node_ties();
    const auto &dashpots = boundary.dashpots();
    dashpot_tied.assign(dashpots.size(), 0);
    if (!ties)
      return;
    // Each copy's C (xx, yy, xy): the owned copies' from the dashpot
    // entries, the ghosts' from their owners (a cluster on the boundary and
    // the partition is solved alike by every rank).
    const std::size_t   n_nodes = 3 * std::size_t(data.cells.n_total());
    std::vector<double> copy_damping(3 * n_nodes, 0.0);
    for (const auto &d : dashpots)
      {
        double *c = &copy_damping[3 * (d.dof / 2)];
        c[0] += d.xx;
        c[1] += d.yy;
        c[2] += d.xy;
      }
    if (data.cells.n_ghost > 0)
      GhostExchange(data.ghosts, exchange.get_communicator(), 9)
        .exchange(copy_damping.data());
    for (std::uint32_t c = 0; c < ties->n_clusters(); ++c)
      {
        TiedDashpot g{c, {0, 0, 0, 0}, {}};
        for (std::uint32_t k = ties->begin[c]; k < ties->begin[c + 1]; ++k)
          {
            const double *d = &copy_damping[3 * (ties->dof[k] / 2)];
            g.damping.xx += d[0];
            g.damping.yy += d[1];
            g.damping.xy += d[2];
          }
        if (g.damping.xx != 0 || g.damping.yy != 0 || g.damping.xy != 0)
          {
            couplings.hold_tied_cluster(c);
            tied_dashpots.push_back(std::move(g));
          }
        for (std::uint32_t k = ties->begin[c]; k < ties->begin[c + 1]; ++k)
          if (ties->dof[k] / dofs_per_cell >= data.cells.n_owned)
            tied_ghost_dofs.push_back(ties->dof[k]);
      }
    const auto                cluster = ties->cluster_of_nodes(n_nodes);
    std::vector<std::int64_t> group_of(ties->n_clusters(), -1);
    for (std::size_t g = 0; g < tied_dashpots.size(); ++g)
      group_of[tied_dashpots[g].cluster] = std::int64_t(g);
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      if (const std::int64_t c = cluster[dashpots[k].dof / 2];
          c >= 0 && group_of[c] >= 0)
        {
          tied_dashpots[group_of[c]].entries.push_back(k);
          dashpot_tied[k] = 1;
        }
  }

  void
  TimeIntegrator::advance_tied_ghost_velocities(const double dt)
  {
    // As the cell pass advances the owners' copies (v += dt / m f), so that
    // a cluster's velocity is summed alike on every rank.
    for (const std::size_t dof : tied_ghost_dofs)
      {
        const double step_over_mass = dt * inverse_mass[dof / dofs_per_cell];
        v[dof] += step_over_mass * f[dof];
        v[dof + 1] += step_over_mass * f[dof + 1];
      }
  }

  void
  TimeIntegrator::cluster_sums(const std::uint32_t c,
                               const double       *velocities,
                               double              velocity[2],
                               double              force[2]) const
  {
    // Over every copy, ghosts included (their velocities are kept as their
    // owners keep them), in the global order: the same on every rank.
    velocity[0] = velocity[1] = force[0] = force[1] = 0;
    for (std::uint32_t k = ties->begin[c]; k < ties->begin[c + 1]; ++k)
      for (unsigned int d = 0; d < 2; ++d)
        {
          velocity[d] += ties->mass[k] * velocities[ties->dof[k] + d];
          force[d] += f[ties->dof[k] + d];
        }
    velocity[0] /= ties->total_mass[c];
    velocity[1] /= ties->total_mass[c];
  }

  namespace
  {
    double
    max_over_ranks(const double value, const MPI_Comm comm)
    {
      double result = value;
      MPI_Allreduce(&value, &result, 1, MPI_DOUBLE, MPI_MAX, comm);
      return result;
    }

    std::string
    format(const double value)
    {
      std::ostringstream out;
      out.precision(6);
      out << value;
      return out.str();
    }
  } // namespace

  std::vector<std::pair<std::string, double>>
  TimeIntegrator::part_bounds(const MPI_Comm comm) const
  {
    const std::size_t n_owned = dofs_per_cell * std::size_t(data.cells.n_owned);
    std::vector<double> row_sums(dofs_per_cell *
                                   std::size_t(data.cells.n_total()),
                                 0.0);
    const auto          largest = [&]() {
      return max_over_ranks(n_owned == 0 ?
                              0.0 :
                              *std::max_element(row_sums.begin(),
                                                row_sums.begin() + n_owned),
                            comm);
    };
    std::vector<std::pair<std::string, double>> result;
    const std::vector<std::string> parts = couplings.stiffness_parts();
    for (std::size_t k = 0; k < parts.size(); ++k)
      {
        std::fill(row_sums.begin(), row_sums.end(), 0.0);
        couplings.add_part_stiffness_row_sums(k, mass, row_sums);
        result.emplace_back(parts[k], largest());
      }
    std::fill(row_sums.begin(), row_sums.end(), 0.0);
    boundary.add_stiffness_row_sums(mass, row_sums);
    result.emplace_back("boundary", largest());
    return result;
  }

  StableStep
  TimeIntegrator::setup_time_step(const MPI_Comm comm)
  {
    std::vector<double> row_sums(dofs_per_cell *
                                   std::size_t(data.cells.n_total()),
                                 0.0);
    couplings.add_stiffness_row_sums(mass, row_sums);
    boundary.add_stiffness_row_sums(mass, row_sums);
    const double coupling_bound =
      *std::max_element(row_sums.begin(),
                        row_sums.begin() +
                          dofs_per_cell * std::size_t(data.cells.n_owned));
    const double element_bound = op.max_element_eigenvalue();
    if (op.has_kelvin_voigt())
      op.set_kelvin_voigt_unit(2 /
                               std::sqrt(max_over_ranks(element_bound, comm)));
    // The two maxima over all ranks, summed (as on one rank: a step that
    // does not depend on the partition).
    const double omega = std::sqrt(max_over_ranks(element_bound, comm) +
                                   max_over_ranks(coupling_bound, comm));
    // Weyl: the largest eigenvalue of M^-1 (C_cells + C_dashpots) is at most
    // the sum of the two bounds.
    std::fill(row_sums.begin(), row_sums.end(), 0.0);
    couplings.add_damping_row_sums(mass, row_sums);
    const double dashpot_rate =
      max_over_ranks(*std::max_element(row_sums.begin(),
                                       row_sums.begin() +
                                         dofs_per_cell *
                                           std::size_t(data.cells.n_owned)),
                     comm);
    const double cell_rate      = max_over_ranks(op.max_damping_rate(), comm);
    const double xi             = (cell_rate + dashpot_rate) / (2 * omega);
    stable.cell_damping_rate    = cell_rate;
    stable.dashpot_damping_rate = dashpot_rate;
    stable.stable_dt            = 2.0 / omega * (std::sqrt(1 + xi * xi) - xi);
    stable.element_bound        = max_over_ranks(element_bound, comm);
    stable.coupling_bound       = max_over_ranks(coupling_bound, comm);
    stable.damping_ratio        = xi;
    stable.part_bounds          = part_bounds(comm);
    if (time_parameters.user_time_step > 0)
      {
        if (!(time_parameters.user_time_step <= stable.stable_dt))
          throw InputError(
            "Time/Time step = " + format(time_parameters.user_time_step) +
            " s is above the stable bound " + format(stable.stable_dt) +
            " s (of this mesh, material, coupling and damping); choose at most that.");
        dt = time_parameters.user_time_step;
      }
    else
      dt = time_parameters.cfl_number * stable.stable_dt;
    stable.dt = dt;
    return stable;
  }

  bool
  TimeIntegrator::finished() const
  {
    return current_time >= time_parameters.end_time - 1e-6 * dt ||
           (time_parameters.max_steps > 0 &&
            current_step >= time_parameters.max_steps);
  }

  void
  TimeIntegrator::add_coupling_forces(const double time)
  {
    std::fill(f.begin() + dofs_per_cell * std::size_t(data.cells.n_owned),
              f.end(),
              0.0);
    if (!stress.empty())
      op.compute_stress(data.cells.n_owned,
                        data.cells.n_total(),
                        u.data(),
                        stress.data());
    // The interfaces last: a split-node fault needs every other force on its
    // nodes.
    boundary.add_penalty_forces(u.data(), f.data());
    source.add_force(time, f.data());
    couplings.add_forces({u.data(),
                          stress.empty() ? nullptr : stress.data(),
                          time,
                          v.data(),
                          inverse_mass.data(),
                          2 * half_step},
                         f.data());
  }

  namespace
  {
    /// Solves (m I + h C) (vx, vy) = (rx, ry) for one dashpot node.
    inline void
    solve_dashpot_node(const BoundaryConditions::NodeMatrix &d,
                       const double                          m,
                       const double                          h,
                       const double                          rx,
                       const double                          ry,
                       double                               &vx,
                       double                               &vy)
    {
      const double axx = m + h * d.xx, ayy = m + h * d.yy, axy = h * d.xy;
      const double det = axx * ayy - axy * axy;
      vx               = (ayy * rx - axy * ry) / det;
      vy               = (axx * ry - axy * rx) / det;
    }
  } // namespace

  void
  TimeIntegrator::apply_dashpots(const double dt)
  {
    // (m + dt/2 C) v_new = (m - dt/2 C) v_old + dt F: replace F by the force
    // that the explicit update turns into this v_new.
    const double h        = 0.5 * dt;
    const auto  &dashpots = boundary.dashpots();
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        if (dashpot_tied[k])
          continue;
        const auto  &d  = dashpots[k];
        const double m  = mass[d.dof / dofs_per_cell];
        const double vx = v[d.dof], vy = v[d.dof + 1];
        const double rx = m * vx - h * (d.xx * vx + d.xy * vy) + dt * f[d.dof];
        const double ry =
          m * vy - h * (d.xy * vx + d.yy * vy) + dt * f[d.dof + 1];
        double nx, ny;
        solve_dashpot_node(d, m, h, rx, ry, nx, ny);
        f[d.dof]     = m * (nx - vx) / dt;
        f[d.dof + 1] = m * (ny - vy) / dt;
      }
    // A tied cluster: one solve with its mass and its copies' C summed, then
    // every copy gets the force that gives it the cluster's new velocity.
    for (const TiedDashpot &g : tied_dashpots)
      {
        const std::uint32_t c = g.cluster;
        const double        M = ties->total_mass[c];
        double              V[2], F[2];
        cluster_sums(c, v.data(), V, F);
        const auto  &C = g.damping;
        const double rx =
          M * V[0] - h * (C.xx * V[0] + C.xy * V[1]) + dt * F[0];
        const double ry =
          M * V[1] - h * (C.xy * V[0] + C.yy * V[1]) + dt * F[1];
        double nx, ny;
        solve_dashpot_node(C, M, h, rx, ry, nx, ny);
        for (std::uint32_t k = ties->begin[c]; k < ties->begin[c + 1]; ++k)
          {
            const std::size_t dof = ties->dof[k];
            f[dof]                = ties->mass[k] * (nx - v[dof]) / dt;
            f[dof + 1]            = ties->mass[k] * (ny - v[dof + 1]) / dt;
          }
      }
  }

  void
  TimeIntegrator::dashpot_velocities(std::vector<double> &out) const
  {
    // (m + dt/2 C) v_n = m v_{n-1/2} + dt/2 F_n at the dashpot nodes.
    const auto &dashpots = boundary.dashpots();
    out.resize(2 * dashpots.size());
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        const auto  &d  = dashpots[k];
        const double m  = mass[d.dof / dofs_per_cell];
        const double rx = m * v[d.dof] + half_step * f[d.dof],
                     ry = m * v[d.dof + 1] + half_step * f[d.dof + 1];
        solve_dashpot_node(d, m, half_step, rx, ry, out[2 * k], out[2 * k + 1]);
      }
    for (const TiedDashpot &g : tied_dashpots)
      {
        const double M = ties->total_mass[g.cluster];
        double       V[2], F[2], n[2];
        cluster_sums(g.cluster, v.data(), V, F);
        solve_dashpot_node(g.damping,
                           M,
                           half_step,
                           M * V[0] + half_step * F[0],
                           M * V[1] + half_step * F[1],
                           n[0],
                           n[1]);
        for (const std::size_t k : g.entries)
          {
            out[2 * k]     = n[0];
            out[2 * k + 1] = n[1];
          }
      }
  }

  double
  TimeIntegrator::dashpot_work(const std::vector<double> &a,
                               const std::vector<double> &b) const
  {
    // sum over the dashpot nodes of (a_n + b_n)^T C v_{n+1/2}
    const auto &dashpots = boundary.dashpots();
    double      work     = 0;
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        const auto  &d  = dashpots[k];
        const double sx = a[2 * k] + b[2 * k], sy = a[2 * k + 1] + b[2 * k + 1];
        work += sx * (d.xx * v[d.dof] + d.xy * v[d.dof + 1]) +
                sy * (d.xy * v[d.dof] + d.yy * v[d.dof + 1]);
      }
    return work;
  }

  void
  TimeIntegrator::initialize()
  {
    const double time = 0;
    current_time      = 0;
    current_step      = 0;
    half_step         = 0.5 * dt;
    // F_0 at u_0 (v holds v_0 for the damping), then v_{-1/2} = v_0 - dt/2 M^-1
    // F_0.
    exchange.exchange(u.data());
    op.advance_cells(0,
                     data.cells.n_owned,
                     0.0,
                     inverse_mass.data(),
                     u.data(),
                     v.data(),
                     f.data(),
                     nullptr);
    if (!stress.empty())
      op.compute_stress(0, data.cells.n_owned, u.data(), stress.data());
    add_coupling_forces(time);
    // Tied ghost copies keep their owners' velocities (see
    // advance_tied_ghost_velocities()).
    if (ties && data.cells.n_ghost > 0)
      exchange.exchange(v.data());
    const std::vector<double> v0(v);
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      for (unsigned int k = 0; k < dofs_per_cell; ++k)
        v[dofs_per_cell * c + k] -=
          half_step * inverse_mass[c] * f[dofs_per_cell * c + k];
    for (const std::size_t dof : tied_ghost_dofs)
      for (unsigned int d = 0; d < 2; ++d)
        v[dof + d] -=
          half_step * inverse_mass[dof / dofs_per_cell] * f[dof + d];
    // Dashpot nodes: (m + dt/2 C) v_0 = m v_{-1/2} + dt/2 F_0.
    const auto &dashpots = boundary.dashpots();
    for (std::size_t k = 0; k < dashpots.size(); ++k)
      {
        if (dashpot_tied[k])
          continue;
        const auto  &d = dashpots[k];
        const double m = mass[d.dof / dofs_per_cell];
        v[d.dof] =
          v0[d.dof] +
          half_step / m * (d.xx * v0[d.dof] + d.xy * v0[d.dof + 1] - f[d.dof]);
        v[d.dof + 1] = v0[d.dof + 1] + half_step / m *
                                         (d.xy * v0[d.dof] +
                                          d.yy * v0[d.dof + 1] - f[d.dof + 1]);
      }
    // A tied cluster's copies: the same with the cluster's mass and C.
    for (const TiedDashpot &g : tied_dashpots)
      {
        const std::uint32_t c = g.cluster;
        const double        M = ties->total_mass[c];
        double              V[2], F[2];
        cluster_sums(c, v0.data(), V, F);
        const auto  &C = g.damping;
        const double vx =
          V[0] + half_step / M * (C.xx * V[0] + C.xy * V[1] - F[0]);
        const double vy =
          V[1] + half_step / M * (C.xy * V[0] + C.yy * V[1] - F[1]);
        for (std::uint32_t k = ties->begin[c]; k < ties->begin[c + 1]; ++k)
          {
            v[ties->dof[k]]     = vx;
            v[ties->dof[k] + 1] = vy;
          }
      }
    v_now_valid = false;
    if (accounting)
      dashpot_velocities(dashpot_v_now);
  }

  void
  TimeIntegrator::serialize_state(base::StateArchive &archive)
  {
    base::StateArchive::Scope scope(archive, "integrator");
    archive.io("time", current_time);
    archive.io("step", current_step);
    archive.io_fixed("u", u);
    archive.io_fixed("v", v);
    archive.io_fixed("f", f);
    archive.io_fixed("stress", stress);
    archive.io("account", account);
    archive.io_fixed("cell_viscous", cell_viscous);
    archive.io("dashpot_v_now", dashpot_v_now); // v_n at the dashpots
    v_now_valid = false;
  }

  EnergyAccount
  TimeIntegrator::energy_account() const
  {
    // The damping's share is summed from the per-cell record when asked.
    EnergyAccount result = account;
    result.viscous       = 0;
    for (const double d : cell_viscous)
      result.viscous += d;
    return result;
  }

  void
  TimeIntegrator::step()
  {
    const double time        = current_time;
    double      *cell_stress = stress.empty() ? nullptr : stress.data();
    double      *dissipation = accounting ? cell_viscous.data() : nullptr;
    // The work of the non-conservative forces G over [t_n, t_n+1] follows
    // the leapfrog energy identity, dt/2 (G_n + G_n+1) . v_n+1/2.
    apply_dashpots(dt);
    advance_tied_ghost_velocities(dt);
    const auto advance = [&](const std::uint32_t begin,
                             const std::uint32_t end) {
      op.advance_cells(begin,
                       end,
                       dt,
                       inverse_mass.data(),
                       u.data(),
                       v.data(),
                       f.data(),
                       dissipation);
      // (The stresses in a pass of their own: faster than in the cell loop.)
      if (cell_stress)
        op.compute_stress(begin, end, u.data(), cell_stress);
    };
    // The cells other ranks need first, then the rest while their u travels.
    const auto clock = std::chrono::steady_clock::now;
    const auto t0    = clock();
    advance(0, data.cells.n_send);
    exchange.start(u.data());
    advance(data.cells.n_send, data.cells.n_owned);
    const auto t1 = clock();
    exchange.finish();
    const auto t2 = clock();
    add_coupling_forces(time + dt);
    const auto t3 = clock();
    using seconds = std::chrono::duration<double>;
    phases.cells += seconds(t1 - t0).count();
    phases.ghost_wait += seconds(t2 - t1).count();
    phases.couplings += seconds(t3 - t2).count();
    v_now_valid = false;
    if (accounting)
      {
        account.source_work += 0.5 * dt *
                               (source.work_rate(time, v.data()) +
                                source.work_rate(time + dt, v.data()));
        dashpot_velocities(dashpot_v_next);
        account.absorbed +=
          0.5 * dt * dashpot_work(dashpot_v_now, dashpot_v_next);
        dashpot_v_now.swap(dashpot_v_next);
      }
    current_time += dt;
    ++current_step;
  }

  void
  TimeIntegrator::cell_velocity(const std::uint32_t c, double out[6]) const
  {
    for (unsigned int k = 0; k < dofs_per_cell; ++k)
      out[k] =
        v[dofs_per_cell * std::size_t(c) + k] +
        half_step * inverse_mass[c] * f[dofs_per_cell * std::size_t(c) + k];
  }

  void
  TimeIntegrator::cell_acceleration(const std::uint32_t c, double out[6]) const
  {
    for (unsigned int k = 0; k < dofs_per_cell; ++k)
      out[k] = inverse_mass[c] * f[dofs_per_cell * std::size_t(c) + k];
  }

  const std::vector<double> &
  TimeIntegrator::velocity() const
  {
    if (v_now_valid)
      return v_now;
    v_now.resize(v.size());
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      cell_velocity(c, &v_now[dofs_per_cell * std::size_t(c)]);
    std::vector<double> dashpot_v;
    dashpot_velocities(dashpot_v);
    for (std::size_t k = 0; k < boundary.dashpots().size(); ++k)
      {
        v_now[boundary.dashpots()[k].dof]     = dashpot_v[2 * k];
        v_now[boundary.dashpots()[k].dof + 1] = dashpot_v[2 * k + 1];
      }
    v_now_valid = true;
    return v_now;
  }

  double
  TimeIntegrator::kinetic_energy() const
  {
    const auto &vn     = velocity();
    double      energy = 0;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        double sum = 0;
        for (unsigned int k = 0; k < dofs_per_cell; ++k)
          sum += vn[dofs_per_cell * std::size_t(c) + k] *
                 vn[dofs_per_cell * std::size_t(c) + k];
        energy += 0.5 * sum * mass[c];
      }
    return energy;
  }

  double
  TimeIntegrator::stored_interface_energy() const
  {
    return boundary.penalty_energy(u.data()) +
           couplings.stored_energy(u.data());
  }

  double
  TimeIntegrator::interface_work() const
  {
    return couplings.work_on_bulk();
  }
} // namespace fracas::core
