#ifndef fracas_core_time_integrator_h
#define fracas_core_time_integrator_h

#include <fracas/core/elastic_operator.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/offline_data.h>

#include <vector>

namespace fracas::core
{
  /**
   * Explicit central differences in velocity-Verlet form with the lumped
   * (diagonal) mass, rho A / 3 per node:
   *   v += dt/2 a;  u += dt v;  a = M^-1 f(u);  v += dt/2 a.
   * The ghost displacements are exchanged while the cell forces are computed.
   */
  class TimeIntegrator
  {
  public:
    TimeIntegrator(const OfflineData     &data,
                   const ElasticOperator &op,
                   GhostExchange         &exchange,
                   double                 density);

    /// Computes the acceleration of the current state (after setting u and v).
    void
    initialize();

    void
    step(double dt);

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

    /// Kinetic energy of the owned cells [J/m].
    double
    kinetic_energy() const;

  private:
    void
    compute_acceleration();

    const OfflineData     &data;
    const ElasticOperator &op;
    GhostExchange         &exchange;
    std::vector<double>
      inverse_mass; ///< per cell (every node of a cell has the same mass)
    std::vector<double> u, v, a;
  };
} // namespace fracas::core

#endif
