#ifndef fracas_core_time_integrator_h
#define fracas_core_time_integrator_h

#include <fracas/core/boundary_conditions.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/offline_data.h>
#include <fracas/core/point_source.h>
#include <fracas/interfaces/interface_law.h>

#include <vector>

namespace fracas::core
{
  /// Energies that left the mechanical system, accumulated over the steps
  /// [J/m].
  struct EnergyAccount
  {
    double viscous     = 0; ///< dissipated by the Munjiza damping
    double absorbed    = 0; ///< absorbed by the boundary dashpots
    double source_work = 0; ///< work done by the point source (energy put in)
  };

  /**
   * Explicit central differences in leapfrog form with the lumped mass
   * rho A / 3 per node: the velocity is kept at mid-steps,
   *   v_{n+1/2} = v_{n-1/2} + dt M^-1 F_n,  u_{n+1} = u_n + dt v_{n+1/2},
   * fused with the cell forces into one pass over the cells (see
   * ElasticOperator::advance_cells). The owned cells that other ranks need
   * come first, so their ghost exchange runs while the other cells are
   * computed. Boundary dashpots are implicit (the average of the two
   * mid-step velocities); the damping sees v_{n+1/2}. The velocity at the
   * steps themselves, v_n = v_{n-1/2} + dt/2 M^-1 F_n, is computed when
   * asked for (output, energies, receivers).
   */
  class TimeIntegrator
  {
  public:
    TimeIntegrator(const OfflineData                             &data,
                   const ElasticOperator                         &op,
                   const std::vector<interfaces::InterfaceLaw *> &laws,
                   const BoundaryConditions                      &boundary,
                   const PointSource                             &source,
                   GhostExchange                                 &exchange,
                   double                                         density);

    /// Sum the dissipated, absorbed and source energies (else they cost
    /// nothing).
    void
    set_accounting(bool on)
    {
      accounting = on;
    }

    /// The displacement u_n (6 per cell; set the initial one before
    /// initialize()).
    std::vector<double> &
    displacement()
    {
      return u;
    }
    const std::vector<double> &
    displacement() const
    {
      return u;
    }

    /// Where to put the initial velocity before initialize().
    std::vector<double> &
    initial_velocity()
    {
      return v;
    }

    /// Computes F_0 and starts the leapfrog: v_{-1/2} from v_0.
    void
    initialize(double time, double dt);

    /// Advances from @p time to time + dt (dt fixed since initialize()).
    void
    step(double time, double dt);

    /// The velocity at the current step, v_n (owned cells; computed when
    /// asked).
    const std::vector<double> &
    velocity() const;

    /// v_n of one owned cell (6 values), without computing the whole field.
    void
    cell_velocity(std::uint32_t cell, double out[6]) const;

    /// The energies that left or entered up to the current step.
    EnergyAccount
    energy_account() const;

    /// Nodal mass per cell, rho A / 3 (owned and ghost cells) [kg/m].
    const std::vector<double> &
    nodal_mass() const
    {
      return mass;
    }

    /// Kinetic energy of the owned cells at the current step [J/m].
    double
    kinetic_energy() const;

    /// Work of the interface laws' non-elastic forces on the cells so far [J/m].
    double
    interface_work() const;

    /// Energy stored in the interfaces (each once over the ranks) and the
    /// boundary springs [J/m].
    double
    stored_interface_energy() const;

  private:
    void
    add_coupling_forces(double time);

    void
    apply_dashpots(double dt);

    /// v_n at the dashpot nodes (2 per node).
    void
    dashpot_velocities(std::vector<double> &out) const;

    /// sum over the dashpot nodes of (a + b)^T C v (v the mid-step velocity).
    double
    dashpot_work(const std::vector<double> &a,
                 const std::vector<double> &b) const;

    const OfflineData                      &data;
    const ElasticOperator                  &op;
    std::vector<interfaces::InterfaceLaw *> laws;
    const BoundaryConditions               &boundary;
    const PointSource                      &source;
    GhostExchange                          &exchange;
    std::vector<double>                     mass, inverse_mass;
    std::vector<double>                     u, v, f; ///< u_n, v_{n-1/2}, F_n
    double                                  half_step  = 0;
    bool                                    accounting = false;
    EnergyAccount                           account;
    std::vector<double>
      dashpot_v_now; ///< v_n at the dashpot nodes (accounting)
    mutable std::vector<double> v_now;
    mutable bool                v_now_valid = false;
  };
} // namespace fracas::core

#endif
