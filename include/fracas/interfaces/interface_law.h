#ifndef fracas_interfaces_interface_law_h
#define fracas_interfaces_interface_law_h

#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace fracas::interfaces
{
  /// A contiguous range of interfaces (one kind) that one law handles.
  struct Batch
  {
    std::uint32_t begin = 0;
    std::uint32_t end   = 0;
  };

  /// What every law knows after initialize().
  struct Setup
  {
    const core::OfflineData *data = nullptr;
    core::Material           material;
    unsigned int             points_per_edge = 2;
    /// sigma0 (xx, yy, xy) [Pa]
    std::array<double, 3> initial_stress = {{0, 0, 0}};
    Batch                 batch;
  };

  /**
   * An interface law: the traction between the two cells of every interface
   * of its batch, as forces on the cells' nodes. One virtual call per batch
   * and step (add_forces); the per-interface work is a kernel on the two
   * cells' 6-value blocks, so the stable-time-step bound can probe its
   * stiffness (stiffness_row_sums).
   *
   * Sign conventions: jump = u_plus - u_minus, n from minus to plus; the
   * solution is the change from the initial state, so a law that needs the
   * total traction adds sigma0 . n itself and applies only the change.
   */
  class InterfaceLaw
  {
  public:
    virtual ~InterfaceLaw() = default;

    /// Reads the parameters; prm is inside the law's subsection.
    virtual void
    parse_parameters(dealii::ParameterHandler &prm)
    {
      (void)prm;
    }

    virtual void
    initialize(const Setup &setup_)
    {
      setup = setup_;
    }

    /// Adds the interface forces of the batch at displacement u (6 per cell,
    /// ghosts included).
    virtual void
    add_forces(const double *u, double *force, double time) = 0;

    /**
     * The energy stored in the interfaces of the batch whose minus cell is
     * owned here (so that the sum over ranks counts each once) [J/m].
     */
    virtual double
    stored_energy(const double *u) const = 0;

    /**
     * For a Gershgorin bound of omega_max^2: adds, for every dof (6 per
     * cell), sum_j |K_ij| / sqrt(m_i m_j) of the law's (initial) stiffness;
     * @p mass is the nodal mass per cell.
     */
    virtual void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const = 0;

    /**
     * Work done on the cells by forces that do not derive from a stored
     * energy (friction), summed over the steps with the leapfrog energy
     * identity, each point once over the ranks [J/m]. 0 for elastic laws.
     */
    virtual double
    work_on_bulk() const
    {
      return 0;
    }

    /**
     * Bytes that add_forces() reads or writes per step in the law's own
     * arrays (an estimate from their sizes; the cells' u and f that it
     * touches are counted with the cells, assumed in cache by the Morton
     * order).
     */
    virtual std::size_t
    streamed_bytes() const
    {
      return 0;
    }

    /**
     * The change of traction (x, y) that the plus side exerts on the minus
     * side at integration point q of interface i [Pa].
     */
    virtual void
    traction_change(std::uint32_t i,
                    unsigned int  q,
                    const double *u,
                    double        t[2]) const = 0;

    /// The total traction sigma0 . n + change at point q of interface i [Pa].
    void
    total_traction(const std::uint32_t i,
                   const unsigned int  q,
                   const double       *u,
                   double              t[2]) const
    {
      traction_change(i, q, u, t);
      const double nx = setup.data->interfaces.normal[2 * std::size_t(i)];
      const double ny = setup.data->interfaces.normal[2 * std::size_t(i) + 1];
      const auto  &s  = setup.initial_stress;
      t[0] += s[0] * nx + s[2] * ny;
      t[1] += s[2] * nx + s[1] * ny;
    }

  protected:
    Setup setup;
  };

  /**
   * Per-point history of the laws that have one (friction, cohesion): the
   * jump in the edge's frame, the largest opening and slip reached, damage,
   * and the energy dissipated there, as structure of arrays over the points
   * of a batch (points_per_edge per interface). The linear couplings of
   * intact interfaces keep none: an interface that cannot break has no
   * history to carry.
   */
  struct PointState
  {
    std::vector<double> opening, slip; ///< normal and tangential jump [m]
    std::vector<double> max_opening, max_slip; ///< history [m]
    std::vector<double> damage;                ///< D in [0, 1]
    std::vector<double> dissipated; ///< energy dissipated at the point [J/m]

    void
    resize(const std::size_t n_points)
    {
      for (auto *v :
           {&opening, &slip, &max_opening, &max_slip, &damage, &dissipated})
        v->assign(n_points, 0.0);
    }
  };

  /**
   * Adds sum_j |K_ij| / sqrt(m_i m_j) over the interfaces of @p batch, with
   * K the 12 x 12 matrix of a linear per-interface kernel
   * kernel(i, u_minus, u_plus, f_minus, f_plus) found by probing it with unit
   * displacements.
   */
  template <typename Kernel>
  void
  add_probed_row_sums(const core::OfflineData   &data,
                      const Batch               &batch,
                      const std::vector<double> &mass,
                      std::vector<double>       &row_sums,
                      const Kernel              &kernel)
  {
    for (std::uint32_t i = batch.begin; i < batch.end; ++i)
      {
        const std::uint32_t cells[2] = {data.interfaces.cell_minus[i],
                                        data.interfaces.cell_plus[i]};
        for (unsigned int column = 0; column < 12; ++column)
          {
            double u[12] = {}, f[12] = {};
            u[column] = 1.0;
            kernel(i, u, u + 6, f, f + 6);
            const double m_column = mass[cells[column / 6]];
            for (unsigned int row = 0; row < 12; ++row)
              row_sums[6 * std::size_t(cells[row / 6]) + row % 6] +=
                std::abs(f[row]) / std::sqrt(mass[cells[row / 6]] * m_column);
          }
      }
  }

  /// Runs kernel(i, u_minus, u_plus, f_minus, f_plus) over the batch on the
  /// global arrays.
  template <typename Kernel>
  void
  for_each_interface(const core::OfflineData &data,
                     const Batch             &batch,
                     const double            *u,
                     double                  *force,
                     const Kernel            &kernel)
  {
    const std::uint32_t *minus = data.interfaces.cell_minus.data();
    const std::uint32_t *plus  = data.interfaces.cell_plus.data();
    for (std::uint32_t i = batch.begin; i < batch.end; ++i)
      {
        const std::size_t m = 6 * std::size_t(minus[i]),
                          p = 6 * std::size_t(plus[i]);
        kernel(i, u + m, u + p, force + m, force + p);
      }
  }
} // namespace fracas::interfaces

#endif
