#ifndef fracas_core_couplings_h
#define fracas_core_couplings_h

#include <cstddef>
#include <string>
#include <vector>

namespace fracas::core
{
  struct NodeTies;

  /// What the interface forces read: the displacement u_n (6 per cell,
  /// ghosts included), each cell's elastic stress at u_n (xx, yy, xy; only if
  /// asked for, else nullptr), the time t_n; for split-node faults also the
  /// mid-step velocity v_{n-1/2} (owned cells), the inverse nodal mass per
  /// cell and the time step.
  struct ForceInput
  {
    const double *u            = nullptr;
    const double *cell_stress  = nullptr;
    double        time         = 0;
    const double *v            = nullptr;
    const double *inverse_mass = nullptr;
    double        dt           = 0;
  };

  /**
   * What the time integrator needs of the interfaces (implemented by
   * interfaces::InterfaceSystem): their forces, whether they read the cells'
   * stresses, their stiffness for the stable step, and their energies.
   */
  class Couplings
  {
  public:
    virtual ~Couplings() = default;

    virtual void
    add_forces(const ForceInput &input, double *force) = 0;

    virtual bool
    needs_cell_stress() const = 0;

    virtual void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const = 0;

    /// The parts whose stiffness add_stiffness_row_sums() adds up (one per
    /// interface law), by name, for the step bound part by part.
    virtual std::vector<std::string>
    stiffness_parts() const = 0;

    /// add_stiffness_row_sums() of part @p k of stiffness_parts() alone.
    virtual void
    add_part_stiffness_row_sums(std::size_t                k,
                                const std::vector<double> &mass,
                                std::vector<double>       &row_sums) const = 0;

    /// The same for the interface dashpots' damping matrix.
    virtual void
    add_damping_row_sums(const std::vector<double> &mass,
                         std::vector<double>       &row_sums) const = 0;

    /// Stored in the interfaces (each once over the ranks) [J/m].
    virtual double
    stored_energy(const double *u) const = 0;

    /// Work of the non-elastic interface forces on the cells so far [J/m].
    virtual double
    work_on_bulk() const = 0;

    /// Bytes streamed per step by the interface laws (estimate).
    virtual std::size_t
    streamed_bytes() const = 0;
    /// The node copies tied to move as one (the integrator solves the
    /// absorbing boundary's dashpots per cluster), or nullptr.
    virtual const NodeTies *
    node_ties() const
    {
      return nullptr;
    }

    /// Keeps cluster c of node_ties() whole (a breakable law does not
    /// release its pairs): the integrator solves its dashpots as one.
    virtual void
    hold_tied_cluster(const std::uint32_t c)
    {
      (void)c;
    }
  };
} // namespace fracas::core

#endif
