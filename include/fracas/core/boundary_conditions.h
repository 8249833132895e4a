#ifndef fracas_core_boundary_conditions_h
#define fracas_core_boundary_conditions_h

#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>

#include <cstdint>
#include <map>
#include <vector>

namespace fracas::core
{
  /// What an outer boundary does.
  enum class BoundaryType : std::uint8_t
  {
    free,      ///< traction-free (total traction sigma0 . n held)
    absorbing, ///< Lysmer-Kuhlemeyer dashpots t = -rho c_p (v.n) n - rho c_s (v
               ///< - (v.n) n)
    fixed_normal,     ///< roller: u.n = 0 (penalty), tangentially free
    fixed_tangential, ///< u - (u.n) n = 0 (penalty), normally free
    fixed             ///< u = 0 (penalty)
  };

  /**
   * Dashpots and penalty constraints at the nodes of the outer boundary,
   * integrated with nodal (lumped) quadrature, L/2 per edge end, so each
   * acts on one node through a 2x2 matrix. The dashpots are applied
   * implicitly in the velocity update (no time-step restriction); the
   * penalty springs are explicit and enter the stable-step bound.
   */
  class BoundaryConditions
  {
  public:
    BoundaryConditions(const OfflineData                      &data,
                       const Material                         &material,
                       const std::map<unsigned, BoundaryType> &types,
                       double                                  penalty_factor);

    /// One boundary node: dof index of its x component, and a symmetric 2x2
    /// (xx, yy, xy).
    struct NodeMatrix
    {
      std::size_t dof;
      double      xx, yy, xy;
    };

    const std::vector<NodeMatrix> &
    dashpots() const
    {
      return dashpot_nodes;
    }

    /// Adds the penalty forces -K u of the constrained nodes.
    void
    add_penalty_forces(const double *u, double *force) const;

    /// Energy in the penalty springs [J/m].
    double
    penalty_energy(const double *u) const;

    /// Power absorbed by the dashpots at velocity v [W/m].
    double
    absorbed_power(const double *v) const;

    /// Adds the penalty stiffness to per-dof Gershgorin row sums (divided by
    /// the nodal mass).
    void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const;

  private:
    std::vector<NodeMatrix> dashpot_nodes;
    std::vector<NodeMatrix> penalty_nodes;
  };
} // namespace fracas::core

#endif
