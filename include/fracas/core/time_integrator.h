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
   * Explicit central differences in velocity-Verlet form, lumped mass
   * rho A / 3 per node:
   *   v_half = v + dt/2 a;  u += dt v_half;  F = f(u, v_half, t + dt);
   *   v = v_half + dt/2 M^-1 F;  a = M^-1 F,
   * with the boundary dashpots implicit in the velocity update. The ghost
   * displacements are exchanged while the cell forces are computed. With
   * accounting on, the viscous, absorbed and source energies are summed
   * (for the energy postprocessor; off, they cost nothing).
   */
  class TimeIntegrator
  {
  public:
    TimeIntegrator(const OfflineData                                   &data,
                   const ElasticOperator                               &op,
                   const std::vector<const interfaces::InterfaceLaw *> &laws,
                   const BoundaryConditions &boundary,
                   const PointSource        &source,
                   GhostExchange            &exchange,
                   double                    density);

    void
    set_accounting(bool on)
    {
      accounting = on;
    }

    /// Computes the acceleration of the state set in displacement() and
    /// velocity().
    void
    initialize(double time);

    /// Advances from @p time to time + dt.
    void
    step(double time, double dt);

    std::vector<double> &
    displacement()
    {
      return u;
    }
    std::vector<double> &
    velocity()
    {
      return v;
    }
    const std::vector<double> &
    displacement() const
    {
      return u;
    }
    const std::vector<double> &
    velocity() const
    {
      return v;
    }
    const EnergyAccount &
    energy_account() const
    {
      return account;
    }

    /// Nodal mass per cell, rho A / 3 (owned and ghost cells) [kg/m].
    const std::vector<double> &
    nodal_mass() const
    {
      return mass;
    }

    /// Kinetic energy of the owned cells [J/m].
    double
    kinetic_energy() const;

    /// Energy stored in the interfaces (each once over the ranks) and the
    /// boundary springs [J/m].
    double
    stored_interface_energy() const;

  private:
    void
    compute_forces(double time, double dt);

    void
    update_velocity_and_acceleration(double dt);

    const OfflineData                            &data;
    const ElasticOperator                        &op;
    std::vector<const interfaces::InterfaceLaw *> laws;
    const BoundaryConditions                     &boundary;
    const PointSource                            &source;
    GhostExchange                                &exchange;
    std::vector<double>                           mass, inverse_mass;
    std::vector<double>                           u, v, a;
    std::vector<double>                           dashpot_velocity;
    bool                                          accounting = false;
    EnergyAccount                                 account;
    double last_absorbed_power = 0, last_source_power = 0;
  };
} // namespace fracas::core

#endif
