#ifndef fracas_time_loop_h
#define fracas_time_loop_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <fracas/base/checkpoint.h>
#include <fracas/base/scene_constants.h>
#include <fracas/base/state_archive.h>
#include <fracas/core/boundary_conditions.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>
#include <fracas/core/part_parameters.h>
#include <fracas/core/time_integrator.h>
#include <fracas/energy/ledger.h>
#include <fracas/energy/volume.h>
#include <fracas/initial_stress/model.h>
#include <fracas/interfaces/interface_system.h>
#include <fracas/mesh/discretization.h>
#include <fracas/postprocess/manager.h>
#include <fracas/postprocess/view.h>

#include <array>
#include <memory>

namespace fracas
{
  /**
   * Owns the parts of a run (discretization, offline data, elastic operator,
   * interface system, boundary conditions, time integrator, postprocessors),
   * each reading its own parameter subsection, and runs the loop: a step,
   * the every-step postprocessors, and the output at the output cadence.
   */
  class TimeLoop
  {
  public:
    explicit TimeLoop(MPI_Comm communicator);
    ~TimeLoop();

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads and checks every parameter; throws InputError naming the
    /// parameter.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /// Continue from this checkpoint (base/checkpoint.h) instead of t = 0;
    /// empty: start at t = 0.
    void
    set_restart(const std::string &checkpoint_file)
    {
      restart_file = checkpoint_file;
    }

    void
    run();

    /// The signal (SIGTERM, SIGINT) that stopped run() early, 0 if none.
    int
    stopped_by_signal() const
    {
      return stopped_by;
    }

  private:
    void
    setup();
    /// Interfaces/Correct spring compliance: each cell's own stiffness.
    void
    correct_spring_compliance();
    void
    setup_source();
    void
    print_offline_summary() const;
    void
    check_finite() const;
    void
    output();
    void
    print_figures(double loop_seconds) const;
    /// The cell pass, the wait for ghosts and the couplings' time, min and
    /// max over the ranks: a partition that balances cells but not the
    /// interface work shows as a long wait on the lighter rank.
    void
    print_load_balance() const;
    /// Every 16 steps: whether a stop signal reached any rank (then
    /// stopped_by is set) and whether the wall-time checkpoint is due (rank
    /// 0's clock), agreed over the ranks.
    bool
    stop_agreed(bool &wall_checkpoint_due);
    /// Saves or restores the state of every part (checkpoints).
    void
    serialize_state(base::StateArchive &archive);
    void
    write_checkpoint();
    /// Reads restart_file and checks that it belongs to this scene and rank
    /// count (before anything is written), ...
    void
    read_restart_file();
    /// ... and to this mesh (once it is built), ...
    void
    check_restart_mesh() const;
    /// ... then restores the state (after the set-up).
    void
    restore();
    /// Hash of the owned cells' coordinates, rank by rank (the same on every
    /// rank).
    std::uint64_t
    mesh_hash() const;

    MPI_Comm                              comm;
    dealii::ConditionalOStream            pcout;
    std::unique_ptr<mesh::Discretization> discretization;
    core::OfflineData                     offline;
    energy::Volume                        energy_volume;
    /// The energy accounts (only if a postprocessor needs energies).
    std::unique_ptr<energy::Ledger>        ledger;
    core::Material                         material;
    std::unique_ptr<initial_stress::Model> initial_stress_model;
    double                                 length_scale = 1;
    core::InitialStressField               sigma0;
    base::SceneConstants                   constants;
    interfaces::InterfaceSystem            interfaces;
    core::BoundaryParameters               boundary_parameters;
    core::DampingParameters                damping;
    core::InitialConditions                initial_conditions;
    core::SourceParameters                 source;
    core::TimeParameters                   time_parameters;
    core::CheckpointParameters             checkpoint;
    std::string                            restart_file;
    std::unique_ptr<base::StateArchive>    restart_state;
    base::CheckpointInfo                   restart_info;
    /// The parameters as read (ShortPRM), kept in each checkpoint.
    std::string          parameters_text;
    postprocess::Manager postprocessors;

    std::unique_ptr<core::ElasticOperator>    op;
    std::unique_ptr<core::BoundaryConditions> boundary;
    std::unique_ptr<core::GhostExchange>      exchange;
    std::unique_ptr<core::TimeIntegrator>     integrator;
    std::unique_ptr<postprocess::View>        view;
    std::unique_ptr<dealii::TimerOutput>      timer;
    double                                    loop_wall_start = 0;
    int                                       stopped_by      = 0;
    double next_output = 0, next_checkpoint = 0; ///< [s]
    double last_checkpoint_wall = 0;             ///< [s], rank 0's clock
    /// Where this run (or this restart) began: time [s] and step.
    double        start_time = 0;
    unsigned long start_step = 0;
  };
} // namespace fracas

#endif
