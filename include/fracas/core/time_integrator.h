#ifndef fracas_core_time_integrator_h
#define fracas_core_time_integrator_h

#include <fracas/base/state_archive.h>
#include <fracas/core/boundary_conditions.h>
#include <fracas/core/couplings.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/offline_data.h>
#include <fracas/core/point_source.h>

#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

namespace fracas::core
{
  /// The Time section: how long, and how the step is chosen.
  struct TimeParameters
  {
    double        end_time       = 1;   ///< [s]
    double        cfl_number     = 0.9; ///< fraction of the stable step
    double        user_time_step = 0;   ///< [s]; 0: CFL number * stable step
    unsigned long max_steps      = 0;   ///< 0: no limit
  };

  /// How the time step came about: omega_max^2 <= cells + couplings.
  struct StableStep
  {
    double stable_dt = 0, dt = 0;
    double element_bound = 0, coupling_bound = 0; ///< [1/s^2]
    double damping_ratio = 0;                     ///< xi [-]
    /// max eigenvalue bounds of M^-1 C: the cells' damping and the interface
    /// dashpots' (Gershgorin) [1/s]; xi = (cells + dashpots) / (2 omega).
    double cell_damping_rate = 0, dashpot_damping_rate = 0;
    /// The couplings' bound part by part (each interface law, the
    /// boundary), each alone [1/s^2]: their sum bounds coupling_bound.
    std::vector<std::pair<std::string, double>> part_bounds;
  };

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
    TimeIntegrator(const OfflineData        &data,
                   ElasticOperator          &op,
                   Couplings                &couplings,
                   const BoundaryConditions &boundary,
                   const PointSource        &source,
                   GhostExchange            &exchange,
                   double                    density,
                   const TimeParameters     &parameters);

    /**
     * The stable step: omega_max^2 is bounded by the largest element
     * eigenvalue (the cells' blocks are disjoint) plus a Gershgorin bound of
     * the interface and boundary springs, reduced for explicit damping,
     * dt <= 2 / omega (sqrt(1 + xi^2) - xi). Sets the Kelvin-Voigt damping's
     * unit, the cells' stable step 2 / sqrt(cells' bound), first. Sets dt (CFL
     * number times it, or the user's step, refused with InputError above it).
     */
    StableStep
    setup_time_step(MPI_Comm communicator);

    double
    time() const
    {
      return current_time;
    }
    unsigned long
    step_number() const
    {
      return current_step;
    }
    double
    time_step() const
    {
      return dt;
    }
    /// End time reached or the step limit.
    bool
    finished() const;

    /// Sum the dissipated, absorbed and source energies (else they cost
    /// nothing).
    void
    set_accounting(bool on)
    {
      accounting = on;
      cell_viscous.assign(on ? data.cells.n_owned : 0, 0.0);
    }

    /// The energy the damping dissipated in each owned cell so far (with
    /// accounting) [J/m].
    const std::vector<double> &
    viscous_dissipation_per_cell() const
    {
      return cell_viscous;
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

    /// Computes F_0 at t = 0 and starts the leapfrog: v_{-1/2} from v_0.
    void
    initialize();

    /// Saves or restores the step, time, u, v, F and the energy accounts
    /// (checkpoints; after initialize()).
    void
    serialize_state(base::StateArchive &archive);

    /// Advances by one step, from t_n to t_n + dt.
    void
    step();

    /// The velocity at the current step, v_n (owned cells; computed when
    /// asked).
    const std::vector<double> &
    velocity() const;

    /// v_n of one owned cell (6 values), without computing the whole field.
    void
    cell_velocity(std::uint32_t cell, double out[6]) const;

    /// a_n = F_n / m of one owned cell (6 values) [m/s^2].
    void
    cell_acceleration(std::uint32_t cell, double out[6]) const;

    /// The energies that left or entered up to the current step.
    EnergyAccount
    energy_account() const;

    /// Where this rank's stepping went so far [s wall]: the cell pass, the
    /// wait for the ghosts' displacements, the couplings (interfaces,
    /// boundaries, source). The load balance compares them across ranks.
    struct PhaseSeconds
    {
      double cells = 0, ghost_wait = 0, couplings = 0;
    };
    const PhaseSeconds &
    phase_seconds() const
    {
      return phases;
    }

    /// Nodal mass per cell, rho A / 3 (owned and ghost cells) [kg/m].
    const std::vector<double> &
    nodal_mass() const
    {
      return mass;
    }

    /// Kinetic energy of the owned cells at the current step [J/m].
    double
    kinetic_energy() const;

    /// Work of the interface laws' non-elastic forces on the cells so far
    /// [J/m].
    double
    interface_work() const;

    /// Each cell's elastic stress at u_n (3 per cell, ghosts included), if
    /// the couplings read it; else empty.
    const std::vector<double> &
    cell_stress() const
    {
      return stress;
    }

    const BoundaryConditions &
    boundary_conditions() const
    {
      return boundary;
    }

    const PointSource &
    point_source() const
    {
      return source;
    }

    /// Energy stored in the interfaces (each once over the ranks) and the
    /// boundary springs [J/m].
    double
    stored_interface_energy() const;

  private:
    /// The couplings' Gershgorin bound part by part (StableStep::part_bounds).
    std::vector<std::pair<std::string, double>>
    part_bounds(MPI_Comm communicator) const;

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

    const OfflineData        &data;
    ElasticOperator          &op; ///< its Kelvin-Voigt time is set here
    Couplings                &couplings;
    const BoundaryConditions &boundary;
    const PointSource        &source;
    GhostExchange            &exchange;
    TimeParameters            time_parameters;
    StableStep                stable;
    double                    dt           = 0;
    double                    current_time = 0;
    unsigned long             current_step = 0;
    std::vector<double>       mass, inverse_mass;
    std::vector<double>       u, v, f; ///< u_n, v_{n-1/2}, F_n
    std::vector<double>       stress;  ///< elastic stress at u_n, if asked for
    double                    half_step  = 0;
    bool                      accounting = false;
    EnergyAccount             account;
    std::vector<double>       cell_viscous; ///< per owned cell (accounting)
    std::vector<double>       dashpot_v_now,
      dashpot_v_next; ///< v_n, v_n+1 at the dashpot nodes (accounting)
    mutable std::vector<double> v_now;
    mutable bool                v_now_valid = false;
    PhaseSeconds                phases;
    /// The absorbing boundary's dashpots on tied copies, one per cluster:
    /// their C summed, and which dashpot entries they replace.
    struct TiedDashpot
    {
      std::uint32_t                  cluster;
      BoundaryConditions::NodeMatrix damping;
      std::vector<std::size_t>       entries;
    };
    const NodeTies           *ties = nullptr;
    std::vector<TiedDashpot>  tied_dashpots;
    std::vector<std::uint8_t> dashpot_tied; ///< per dashpot entry
    /// Groups the dashpots of tied copies by cluster (from the couplings).
    void
    group_tied_dashpots();
    /// Cluster c's mass-averaged velocity (of @p velocities, 6 per cell) and
    /// its summed force.
    void
    cluster_sums(std::uint32_t c,
                 const double *velocities,
                 double        velocity[2],
                 double        force[2]) const;
    /// The ghosts' tied copies (first dof each), whose velocity is advanced
    /// here as their owners advance it.
    std::vector<std::size_t> tied_ghost_dofs;
    void
    advance_tied_ghost_velocities(double dt);
  };
} // namespace fracas::core

#endif
