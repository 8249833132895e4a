#ifndef fracas_core_elastic_operator_h
#define fracas_core_elastic_operator_h

#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>

#include <vector>

namespace fracas::core
{
  /// Gauss points on an edge: positions s in [0, 1] from end a, and weights
  /// (sum 1).
  struct EdgeQuadrature
  {
    unsigned int n    = 2;
    double       s[2] = {0.5 - 0.5 / 1.7320508075688772,
                         0.5 + 0.5 / 1.7320508075688772};
    double       w[2] = {0.5, 0.5};

    explicit EdgeQuadrature(unsigned int points_per_edge = 2);
  };

  /**
   * Internal forces of the constant-strain triangles, f = -A sigma . grad N,
   * plane strain, and the penalty coupling of the intact interfaces,
   * traction = k [u] with k = penalty factor * E / h. All loops run over the
   * flat arrays of OfflineData; no deal.II in here.
   */
  class ElasticOperator
  {
  public:
    ElasticOperator(const OfflineData &data,
                    const Material    &material,
                    double             penalty_factor,
                    unsigned int       points_per_edge);

    /// force = internal force of the cells and interfaces at displacement u (6
    /// per cell).
    void
    apply(const std::vector<double> &u, std::vector<double> &force) const;

    /// Cell forces only, added to force.
    void
    add_cell_forces(const double *u, double *force) const;

    /// Interface forces of interfaces [begin, end), added to force.
    void
    add_interface_forces(const double *u,
                         double       *force,
                         std::uint32_t begin,
                         std::uint32_t end) const;

    /// Strain energy of the owned cells, 1/2 eps : C : eps A [J/m].
    double
    cell_strain_energy(const std::vector<double> &u) const;

    /// Energy stored in the penalty springs of interfaces owned here (minus
    /// side owned) [J/m].
    double
    interface_energy(const std::vector<double> &u) const;

    /// Upper bound of omega^2 of the lumped system (element-by-element +
    /// Gershgorin) [1/s^2].
    double
    max_eigenvalue_bound() const;

    /// Stress (xx, yy, xy) of cell c [Pa].
    void
    cell_stress(const double *u_cell, std::uint32_t c, double stress[3]) const;

  private:
    const OfflineData &data;
    double             density, lambda, mu, youngs;
    double             penalty_factor;
    EdgeQuadrature     quadrature;
  };
} // namespace fracas::core

#endif
