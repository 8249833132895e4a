#ifndef fracas_interfaces_interface_law_h
#define fracas_interfaces_interface_law_h

#include <fracas/base/plugin_registry.h>
#include <fracas/base/state_archive.h>
#include <fracas/core/couplings.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/core/initial_stress_field.h>
#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>
#include <fracas/energy/surface_work.h>
#include <fracas/interfaces/fields.h>

#include <mpi.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace dealii
{
  class ParameterHandler;
}

namespace fracas::energy
{
  class Ledger;
}

namespace fracas::interfaces
{
  /// A contiguous range of interfaces (one class) that one law handles.
  struct Batch
  {
    std::uint32_t begin = 0;
    std::uint32_t end   = 0;

    std::uint32_t
    size() const
    {
      return end - begin;
    }
  };

  /// What every law knows after initialize().
  struct Setup
  {
    const core::OfflineData *data = nullptr;
    core::Material           material;
    core::InterfaceClass     interface_class = core::InterfaceClass::glue;
    /// Points per edge and their placement (the glue law uses Gauss points).
    core::EdgeQuadrature quadrature;
    /// sigma0 [Pa], read at the law's points (outlives the law)
    const core::InitialStressField *initial_stress = nullptr;
    Batch                           batch;
    /// Interface damping: beta of the dashpot Z = beta diag(rho c_p, rho c_s)
    /// / 2 on the relative velocity (doc/numerical-damping.md, "Interface
    /// damping") [-].
    double dashpot_fraction = 0;
    /// The energy accounts the law writes (nullptr: accounting off, nothing
    /// is summed).
    energy::Ledger *ledger = nullptr;
    /// The ranks' communicator (the tie exchanges forces).
    MPI_Comm communicator = MPI_COMM_SELF;
    /// For a tie glue: whether it also ties the breakable interfaces until
    /// their law releases them (a breakable law that ties until failure).
    bool ties_breakable = false;
    /// For such a breakable law: the glue's ties, whose pairs it releases.
    core::NodeTies *ties = nullptr;
  };

  /// k = factor * E / h of every interface of the batch [Pa/m] (the penalty
  /// springs and the point laws' elastic loading).
  inline std::vector<double>
  spring_stiffness(const Setup &s, const double factor)
  {
    const double        youngs = s.material.youngs_modulus();
    std::vector<double> k(s.batch.size());
    for (std::uint32_t i = s.batch.begin; i < s.batch.end; ++i)
      k[i - s.batch.begin] = factor * youngs / s.data->interfaces.size[i];
    return k;
  }

  /// The interface dashpot's impedances (normal, shear) [Pa s/m]: the
  /// fraction of half the upwind impedances rho c_p, rho c_s.
  inline std::array<double, 2>
  dashpot_impedance(const Setup &s)
  {
    const double half = 0.5 * s.dashpot_fraction * s.material.density;
    return {{half * s.material.c_p, half * s.material.c_s}};
  }

  using core::ForceInput;

  /**
   * An interface law: the traction between the two cells of every interface
   * of its batch, as forces on the cells' nodes. One virtual call per batch
   * and step (add_forces); the per-interface work is inlined in the law's
   * own loop. Laws of the fault and breakable classes are point laws (see
   * point_law.h): one loop, a point function per law.
   *
   * Sign conventions: jump = u_plus - u_minus, n from minus to plus; the
   * solution is the change from the initial state, so a law that needs the
   * total traction adds sigma0 . n itself and applies only the change.
   */
  class InterfaceLaw : public Plugin, public energy::Tractions
  {
  public:
    virtual void
    initialize(const Setup &setup_)
    {
      setup = setup_;
    }

    /// Adds the interface forces of the batch.
    virtual void
    add_forces(const ForceInput &input, double *force) = 0;

    /// Saves or restores (as @p archive says) every value the law changes
    /// while the run steps: a restarted run must continue bit for bit.
    virtual void
    serialize_state(base::StateArchive &archive) = 0;

    /// True if the law acts at vertex points with traction at split nodes
    /// (known after parse_parameters()): its cells must all be on one rank.
    virtual bool
    split_nodes() const
    {
      return false;
    }

    /// True if the law needs, on each rank, every cell around each vertex
    /// of its owned cells (vertex ghosts; known after parse_parameters()).
    virtual bool
    needs_vertex_ghosts() const
    {
      return false;
    }

    /// Counts the law reports at the end of a run, by name (the same names
    /// on every rank: the time loop sums them over the ranks).
    virtual std::map<std::string, double>
    run_counts() const
    {
      return {};
    }

    /// True if add_forces() reads ForceInput::cell_stress.
    virtual bool
    needs_cell_stress() const
    {
      return false;
    }

    /**
     * True for a breakable law whose intact interfaces the glue's ties hold
     * until the law inserts a crack at the peak traction (known after
     * parse_parameters(); needs a glue that ties).
     */
    virtual bool
    ties_until_failure() const
    {
      return false;
    }

    /**
     * For a Gershgorin bound of omega_max^2: adds, for every dof (6 per
     * cell), sum_j |K_ij| / sqrt(m_i m_j) of the law's (initial) stiffness;
     * @p mass is the nodal mass per cell.
     */
    virtual void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const = 0;

    /**
     * The same for the law's damping matrix (the interface dashpots), for
     * the damping ratio of the stable step; nothing without dashpots.
     */
    virtual void
    add_damping_row_sums(const std::vector<double> &mass,
                         std::vector<double>       &row_sums) const
    {
      (void)mass;
      (void)row_sums;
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

    /// The node copies the law ties to move as one (applied by the
    /// interface system after the glue and breakable forces, before the
    /// fault's), or nullptr.
    virtual const core::NodeTies *
    node_ties() const
    {
      return nullptr;
    }
    /// The same, for the interface system to hand a split-node fault the
    /// clusters at its vertices.
    virtual core::NodeTies *
    node_ties()
    {
      return nullptr;
    }

    /// Applies the ties (after every force but the fault's; the ghosts'
    /// forces fetched from their owners first).
    virtual void
    apply_ties(double *force)
    {
      (void)force;
    }

    /**
     * With accounting: brings the per-point accounts that a law keeps in
     * closed form (quiet points, energy::PointLedger::set_last_jump
     * and account_quiet_dashpot) up to date, before anything reads them (the
     * time loop calls it before the postprocessors run). Default: nothing to
     * do.
     */
    virtual void
    bring_accounts_up_to_date()
    {}

    /**
     * The points of interface i at which traction_change() is defined: their
     * number, positions s from end a and the length each stands for [m]
     * (the class's edge quadrature; not for vertex points).
     */
    unsigned int
    traction_points(const std::uint32_t i,
                    double              s[2],
                    double              weight[2]) const override
    {
      const double length = setup.data->interfaces.length[i];
      for (unsigned int q = 0; q < setup.quadrature.n; ++q)
        {
          s[q]      = setup.quadrature.s[q];
          weight[q] = setup.quadrature.w[q] * length;
        }
      return setup.quadrature.n;
    }

    /**
     * The stiffness of the intact springs of interface i, normal and
     * tangential, traction per jump [Pa/m] (the law's penalty or elastic
     * loading, before any damage); {0, 0} for a coupling with no spring
     * compliance (SIPG, split nodes). The compliance correction reads it.
     */
    virtual std::array<double, 2>
    intact_stiffness(const std::uint32_t i) const
    {
      (void)i;
      return {{0, 0}};
    }

    /**
     * The energy stored in interface i at u [J/m]: the glue's springs (and
     * SIPG's consistency term); 0 for the point laws, whose springs are in
     * their work on the jump.
     */
    virtual double
    interface_stored_energy(const std::uint32_t i, const double *u) const
    {
      (void)i;
      (void)u;
      return 0;
    }

    /// The per-point fields the law provides (point laws; known after
    /// parse_parameters()).
    virtual FieldSet
    declared_fields() const
    {
      return {};
    }

    /// A per-point field (one value per point of the class's
    /// PointGeometry), or nullptr if the law has none (or it exists only
    /// with accounting, which is off).
    virtual const std::vector<double> *
    field(const Field f) const
    {
      (void)f;
      return nullptr;
    }

  protected:
    Setup setup;
  };

  /// The law of the intact interfaces that never break (class glue).
  class GlueLaw : public InterfaceLaw
  {};

  /// The law of the main fault's interfaces (class fault).
  class FaultLaw : public InterfaceLaw
  {};

  /// The law of the off-fault breakable interfaces (class breakable).
  class BreakableLaw : public InterfaceLaw
  {};

  using GlueLawRegistry      = PluginRegistry<GlueLaw>;
  using FaultLawRegistry     = PluginRegistry<FaultLaw>;
  using BreakableLawRegistry = PluginRegistry<BreakableLaw>;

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
} // namespace fracas::interfaces

#define FRACAS_REGISTER_GLUE_LAW(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::interfaces::GlueLaw,    \
                         Class,                            \
                         name,                             \
                         description)
#define FRACAS_REGISTER_FAULT_LAW(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::interfaces::FaultLaw,    \
                         Class,                             \
                         name,                              \
                         description)
#define FRACAS_REGISTER_BREAKABLE_LAW(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::interfaces::BreakableLaw,    \
                         Class,                                 \
                         name,                                  \
                         description)

#endif
