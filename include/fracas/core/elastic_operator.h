#ifndef fracas_core_elastic_operator_h
#define fracas_core_elastic_operator_h

#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>

#include <cstdint>
#include <vector>

namespace fracas::core
{
  /**
   * The constant-strain triangles: internal forces f_i = -A sigma . grad N_i
   * (plane strain, small strain) and viscous damping: Munjiza's, a viscous
   * stress eta * sym(grad v) with eta = fraction * 2 h sqrt(E rho) per cell,
   * plus SEM2DPACK's Kelvin-Voigt, tau C : sym(grad v) with tau in units of
   * the cells' stable step. Both are one isotropic viscosity per cell,
   * sigma_v = eta_lambda tr(edot) I + 2 eta_mu edot.
   * Loops over the flat arrays of OfflineData; no deal.II in here.
   */
  class ElasticOperator
  {
  public:
    /// @p damping_fraction: eta / eta_crit per owned cell; @p
    /// kelvin_voigt_fraction: tau / dt_cells per owned cell (each empty or
    /// all 0: none; both: no damping, and no cost).
    ElasticOperator(const OfflineData         &data,
                    const Material            &material,
                    const std::vector<double> &damping_fraction,
                    const std::vector<double> &kelvin_voigt_fraction = {});

    /// Sets tau = fraction * dt_cells of the Kelvin-Voigt damping [s] (the
    /// time integrator, once it knows dt_cells).
    void
    set_kelvin_voigt_unit(double cell_time_step);

    /**
     * Gives every cell its own plane-strain stiffness (the compliance
     * correction of the penalty springs, see compliance_correction.h): 6
     * upper Voigt entries per cell, owned then ghost cells. Without it the
     * cells take the material's isotropic lambda, mu.
     */
    void
    set_cell_stiffness(std::vector<double> stiffness_per_cell);

    bool
    has_cell_stiffness() const
    {
      return !cell_stiffness.empty();
    }

    bool
    has_kelvin_voigt() const
    {
      return !kelvin_voigt.empty();
    }

    /**
     * The fused leapfrog pass over the cells [begin, end): for each cell,
     * v += dt M^-1 f; u += dt v; then f = the cell force at the new u and,
     * for the damping, the new v (the mid-step velocity). One read and one
     * write of u, v, f per cell and step. If @p dissipation is given (energy
     * accounting), adds to it per cell the energy the damping dissipated over
     * the step, dt A eta eps_dot : eps_dot.
     * With dt = 0 it only computes the forces. (The interface laws that
     * read the cells' stresses get them from compute_stress() after it: a
     * separate pass, measured faster than storing them in this loop, 1.23
     * against 1.62 s per 1000 steps of 1e5 cells.)
     */
    void
    advance_cells(std::uint32_t begin,
                  std::uint32_t end,
                  double        dt,
                  const double *inverse_mass,
                  double       *u,
                  double       *v,
                  double       *f,
                  double       *dissipation) const;

    /// The elastic stress of cells [begin, end) into @p stress, 3 per
    /// cell.
    void
    compute_stress(std::uint32_t begin,
                   std::uint32_t end,
                   const double *u,
                   double       *stress) const;

    /// Stress (xx, yy, xy) of cell c from its 6 displacements u_cell [Pa].
    void
    cell_stress(const double *u_cell, std::uint32_t c, double stress[3]) const;

    /// Strain energy of the owned cells, 1/2 eps : C : eps A [J/m].
    double
    strain_energy(const double *u) const;

    /// max over owned cells of the largest eigenvalue of M_e^-1 K_e [1/s^2].
    double
    max_element_eigenvalue() const;

    /// max over owned cells of the largest eigenvalue of M_e^-1 C_e (damping)
    /// [1/s].
    double
    max_damping_rate() const;

    /// Bytes advance_cells() streams per step over the owned cells: u, v, f
    /// read and written, gradients, area, inverse mass, viscosity (an
    /// estimate from the array sizes).
    std::size_t
    streamed_bytes() const
    {
      return std::size_t(data.cells.n_owned) *
             (2 * 3 * 6 * sizeof(double) + 8 * sizeof(double) +
              (has_damping() ? 2 * sizeof(double) : 0) +
              (has_cell_stiffness() ? 6 * sizeof(double) : 0));
    }

    bool
    has_damping() const
    {
      return !viscosity_mu.empty();
    }

  private:
    /// advance_cells()'s step and arrays.
    struct Pass
    {
      double        dt;
      const double *inverse_mass;
      double       *u, *v, *f, *dissipation;
    };

    /// advance_cells() on cell c, or on the batch of simd::width cells
    /// from c (T = simd::batch). Forced inline: as a call per batch the
    /// pass ran about 4 % slower.
    template <typename T, bool damped, bool account, bool own_stiffness>
    __attribute__((always_inline)) void
    advance_batch(std::uint32_t c, const Pass &pass) const;

    /// compute_stress() on cell c, or on the batch of simd::width cells
    /// from c.
    template <typename T, bool own_stiffness>
    void
    stress_batch(std::uint32_t c, const double *u, double *stress) const;

    template <bool damped, bool account, bool own_stiffness>
    void
    cell_loop(std::uint32_t begin, std::uint32_t end, const Pass &pass) const;

    /// eta_lambda, eta_mu per cell from Munjiza's eta and the Kelvin-Voigt
    /// tau.
    void
    combine_viscosities();

    const OfflineData  &data;
    double              density, lambda, mu;
    std::vector<double> munjiza;      ///< eta per owned cell [Pa s]
    std::vector<double> kelvin_voigt; ///< tau / dt_cells per owned cell [-]
    double              kelvin_voigt_unit = 0; ///< dt_cells [s]
    /// The viscosity per owned cell [Pa s]; empty without damping.
    std::vector<double> viscosity_lambda, viscosity_mu;
    /// 6 per cell (owned, ghost), see set_cell_stiffness(); empty: isotropic.
    std::vector<double> cell_stiffness;
  };
} // namespace fracas::core

#endif
