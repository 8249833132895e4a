#ifndef fracas_simulator_h
#define fracas_simulator_h

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/parsed_function.h>
#include <deal.II/base/timer.h>

#include <fracas/base/statistics.h>
#include <fracas/core/boundary_conditions.h>
#include <fracas/core/elastic_operator.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/material.h>
#include <fracas/core/offline_data.h>
#include <fracas/core/point_source.h>
#include <fracas/core/time_integrator.h>
#include <fracas/initial_stress/interface.h>
#include <fracas/interfaces/fault_law.h>
#include <fracas/interfaces/interface_law.h>
#include <fracas/mesh/discretization.h>
#include <fracas/postprocess/interface.h>

#include <array>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  /// Time-stepping parameters.
  struct TimeParameters
  {
    double        end_time        = 1;   ///< [s]
    double        cfl_number      = 0.9; ///< fraction of the stable step
    double        user_time_step  = 0;   ///< [s]; 0: CFL number * stable step
    double        output_interval = 0.1; ///< [s]
    unsigned long max_steps       = 0;   ///< 0: no limit
  };

  /// The point force of the Sources section.
  struct SourceParameters
  {
    bool   enabled = false;
    double x = 0, y = 0;
  };

  /**
   * Owns the discretization, the offline data, the operator, the interface
   * laws, the time integrator and the postprocessors, and runs the time loop.
   */
  class Simulator
  {
  public:
    explicit Simulator(MPI_Comm communicator);
    ~Simulator();

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads and checks every parameter; throws InputError naming the
    /// parameter.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    void
    run();

    // Read-only access for the postprocessors.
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
    double
    stable_time_step() const
    {
      return stable_dt;
    }
    MPI_Comm
    communicator() const
    {
      return mpi_communicator;
    }
    const std::string &
    output_directory() const
    {
      return output_dir;
    }
    const mesh::Discretization &
    discretization() const
    {
      return *discretization_;
    }
    const core::OfflineData &
    offline_data() const
    {
      return offline;
    }
    const core::Material &
    material() const
    {
      return material_;
    }
    const core::ElasticOperator &
    elastic_operator() const
    {
      return *op;
    }
    const core::TimeIntegrator &
    integrator() const
    {
      return *time_integrator;
    }
    const std::array<double, 3> &
    initial_stress() const
    {
      return sigma0;
    }
    /// Metres per length unit of the Mesh and Postprocessors sections (1, or
    /// R_0).
    double
    length_unit() const
    {
      return length_scale;
    }
    /// The main fault's law, or nullptr if the fault is glued.
    const interfaces::FaultLaw *
    fault_law() const
    {
      return fault_law_;
    }
    dealii::ConditionalOStream &
    log() const
    {
      return pcout;
    }

  private:
    void
    run_time_loop();
    void
    setup();
    void
    setup_interface_laws();
    void
    setup_time_step();
    void
    set_initial_conditions();
    void
    setup_source();
    void
    print_offline_summary() const;
    void
    output();

    MPI_Comm                              mpi_communicator;
    mutable dealii::ConditionalOStream    pcout;
    std::unique_ptr<mesh::Discretization> discretization_;
    core::OfflineData                     offline;
    core::Material                        material_;
    TimeParameters                        time_parameters;
    std::string                           output_dir;

    // Interfaces: the coupling of intact interfaces, one law per kind.
    std::string                                            coupling_name;
    unsigned int                                           points_per_edge = 2;
    std::vector<std::unique_ptr<interfaces::InterfaceLaw>> laws;
    const interfaces::FaultLaw                            *fault_law_ = nullptr;

    std::map<unsigned, core::BoundaryType>     boundary_types;
    double                                     boundary_penalty_factor = 100;
    double                                     damping_fraction        = 0;
    std::unique_ptr<initial_stress::Interface> initial_stress_model;
    double                                     length_scale = 1;
    std::array<double, 3>                      sigma0       = {{0, 0, 0}};
    SourceParameters                           source_parameters;
    core::PointSource                          source;

    std::unique_ptr<core::ElasticOperator>               op;
    std::unique_ptr<core::BoundaryConditions>            boundary;
    std::unique_ptr<core::GhostExchange>                 exchange;
    std::unique_ptr<core::TimeIntegrator>                time_integrator;
    dealii::Functions::ParsedFunction<2>                 initial_displacement;
    dealii::Functions::ParsedFunction<2>                 initial_velocity;
    std::vector<std::unique_ptr<postprocess::Interface>> postprocessors;
    std::vector<postprocess::Interface *> every_step_postprocessors;
    Statistics                            statistics;
    double                                current_time = 0;
    unsigned long                         current_step = 0;
    double                                dt           = 0;
    double                                stable_dt    = 0;
    std::unique_ptr<dealii::TimerOutput>  timer;
    std::chrono::steady_clock::time_point loop_start;
  };
} // namespace fracas

#endif
