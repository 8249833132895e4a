#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/input_error.h>
#include <fracas/base/mpi_tools.h>
#include <fracas/base/parameters.h>
#include <fracas/core/offline_data_builder.h>
#include <fracas/simulator.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>
#include <limits>

namespace fracas
{
  using namespace dealii;

  Simulator::Simulator(MPI_Comm communicator)
    : mpi_communicator(communicator)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , discretization_(std::make_unique<mesh::Discretization>(communicator))
    , initial_displacement(2)
    , initial_velocity(2)
  {}

  Simulator::~Simulator() = default;

  void
  Simulator::setup()
  {
    {
      TimerOutput::Scope scope(*timer, "setup: mesh");
      discretization_->setup(pcout.get_stream());
    }
    {
      TimerOutput::Scope scope(*timer, "setup: offline data");
      offline = core::build_offline_data(discretization_->triangulation());
      discretization_->clear_face_tags();
    }
    print_offline_summary();
    pcout << std::setprecision(6) << "Material: rho = " << material_.density
          << " kg/m^3, c_p = " << material_.c_p
          << " m/s, c_s = " << material_.c_s
          << " m/s, E = " << material_.youngs_modulus()
          << " Pa, nu = " << material_.poisson_ratio()
          << ", mu = " << material_.mu() << " Pa\n";
    sigma0 = initial_stress_model->stress();
    if (pcout.is_active())
      initial_stress_model->print(pcout.get_stream());

    op       = std::make_unique<core::ElasticOperator>(offline,
                                                 material_,
                                                 damping_fraction);
    boundary = std::make_unique<core::BoundaryConditions>(
      offline, material_, boundary_types, boundary_penalty_factor);
    exchange = std::make_unique<core::GhostExchange>(offline.ghosts,
                                                     mpi_communicator,
                                                     core::dofs_per_cell);
    setup_interface_laws();
    setup_source();
    std::vector<interfaces::InterfaceLaw *> law_pointers;
    for (const auto &law : laws)
      law_pointers.push_back(law.get());
    time_integrator = std::make_unique<core::TimeIntegrator>(offline,
                                                             *op,
                                                             law_pointers,
                                                             *boundary,
                                                             source,
                                                             *exchange,
                                                             material_.density);
    setup_time_step();

    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      {
        std::filesystem::create_directories(output_dir);
        statistics.open(output_dir + "/statistics.csv");
      }
    MPI_Barrier(mpi_communicator);
    every_step_postprocessors.clear();
    bool accounting = false;
    for (auto &p : postprocessors)
      {
        p->initialize(*this);
        if (p->needs_every_step())
          every_step_postprocessors.push_back(p.get());
        accounting = accounting || p->needs_energy_accounting();
      }
    time_integrator->set_accounting(accounting);
    set_initial_conditions();
  }

  void
  Simulator::setup_interface_laws()
  {
    for (unsigned int kind = 0; kind < laws.size(); ++kind)
      {
        interfaces::Setup setup;
        setup.data            = &offline;
        setup.material        = material_;
        setup.points_per_edge = points_per_edge;
        setup.initial_stress  = sigma0;
        setup.batch           = {offline.interfaces.begin[kind],
                                 offline.interfaces.begin[kind + 1]};
        laws[kind]->initialize(setup);
      }
  }

  void
  Simulator::setup_source()
  {
    if (!source_parameters.enabled)
      return;
    // The point may sit on an edge between ranks: the cell of lowest global
    // index takes it.
    const std::uint64_t mine =
      source.locate(offline, source_parameters.x, source_parameters.y);
    const std::uint64_t best = min_over_ranks(mine, mpi_communicator);
    require(best != std::numeric_limits<std::uint64_t>::max(),
            "Sources/Point force/x, y = (" +
              format_number(source_parameters.x) + ", " +
              format_number(source_parameters.y) +
              ") m: the point is outside the mesh.");
    source.active = (mine == best);
  }

  void
  Simulator::setup_time_step()
  {
    // omega_max^2 <= max element eigenvalue (the cells' blocks are disjoint)
    // + a Gershgorin bound of the interface and boundary springs.
    std::vector<double> row_sums(core::dofs_per_cell *
                                   std::size_t(offline.cells.n_total()),
                                 0.0);
    for (const auto &law : laws)
      law->add_stiffness_row_sums(time_integrator->nodal_mass(), row_sums);
    boundary->add_stiffness_row_sums(time_integrator->nodal_mass(), row_sums);
    const double coupling_bound =
      *std::max_element(row_sums.begin(),
                        row_sums.begin() +
                          core::dofs_per_cell *
                            std::size_t(offline.cells.n_owned));
    const double element_bound = op->max_element_eigenvalue();
    const double omega         = std::sqrt(
      Utilities::MPI::max(element_bound + coupling_bound, mpi_communicator));
    // Explicit damping: dt <= 2 / omega (sqrt(1 + xi^2) - xi), xi = rate / (2
    // omega).
    const double xi =
      Utilities::MPI::max(op->max_damping_rate(), mpi_communicator) /
      (2 * omega);
    stable_dt = 2.0 / omega * (std::sqrt(1 + xi * xi) - xi);
    if (time_parameters.user_time_step > 0)
      {
        require(
          time_parameters.user_time_step <= stable_dt,
          "Time/Time step = " + format_number(time_parameters.user_time_step) +
            " s is above the stable bound " + format_number(stable_dt) +
            " s (of this mesh, material, coupling and damping); choose at most that.");
        dt = time_parameters.user_time_step;
      }
    else
      dt = time_parameters.cfl_number * stable_dt;
    pcout << std::setprecision(6) << "Time step: dt = " << dt
          << " s (stable bound " << stable_dt << " s; omega_max^2 <= "
          << Utilities::MPI::max(element_bound, mpi_communicator) << " cells + "
          << Utilities::MPI::max(coupling_bound, mpi_communicator)
          << " couplings 1/s^2, damping ratio " << xi << "), "
          << std::ceil(time_parameters.end_time / dt - 1e-6) << " steps to "
          << time_parameters.end_time << " s\n";
  }

  void
  Simulator::set_initial_conditions()
  {
    auto &u = time_integrator->displacement();
    auto &v = time_integrator->initial_velocity();
    for (std::uint32_t c = 0; c < offline.cells.n_owned; ++c)
      for (unsigned int i = 0; i < core::nodes_per_cell; ++i)
        {
          const Point<2> x(offline.cells.coordinates[6 * c + 2 * i],
                           offline.cells.coordinates[6 * c + 2 * i + 1]);
          for (unsigned int d = 0; d < 2; ++d)
            {
              u[6 * c + 2 * i + d] = initial_displacement.value(x, d);
              v[6 * c + 2 * i + d] = initial_velocity.value(x, d);
            }
        }
    time_integrator->initialize(0.0, dt);
  }

  void
  Simulator::print_offline_summary() const
  {
    const core::Interfaces &in         = offline.interfaces;
    unsigned long           counted[3] = {0, 0, 0}, partition = 0;
    double                  area = 0, fault_length = 0;
    for (std::uint32_t c = 0; c < offline.cells.n_owned; ++c)
      area += offline.cells.area[c];
    for (unsigned int k = 0; k < 3; ++k)
      for (std::uint32_t i = in.begin[k]; i < in.begin[k + 1]; ++i)
        if (in.owned[i] & 1)
          {
            ++counted[k];
            if (k == static_cast<unsigned>(core::InterfaceKind::fault))
              fault_length += in.length[i];
          }
    for (std::uint32_t i = 0; i < in.n(); ++i)
      partition += (in.owned[i] != 3);

    // Ghost check: the owners' node coordinates, received through the ghost
    // exchange, must equal the ghost cells' own coordinates.
    std::vector<double> received(offline.cells.coordinates);
    std::fill(received.begin() + 6 * std::size_t(offline.cells.n_owned),
              received.end(),
              0.0);
    core::GhostExchange(offline.ghosts, mpi_communicator, 6)
      .exchange(received.data());
    unsigned long matched = 0;
    for (std::uint32_t i = 0; i < in.n(); ++i)
      if (in.owned[i] != 3)
        {
          const std::size_t m    = 6 * std::size_t(in.cell_minus[i]),
                            p    = 6 * std::size_t(in.cell_plus[i]);
          const std::uint8_t *n  = &in.nodes[4 * std::size_t(i)];
          bool                ok = true;
          for (unsigned int d = 0; d < 2; ++d)
            ok = ok &&
                 received[m + 2 * n[0] + d] == received[p + 2 * n[2] + d] &&
                 received[m + 2 * n[1] + d] == received[p + 2 * n[3] + d];
          matched += ok;
        }

    const auto sum = [this](auto value) {
      return Utilities::MPI::sum(value, mpi_communicator);
    };
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(mpi_communicator);
    pcout << std::setprecision(12) << "Distributed: " << n_ranks << " rank(s), "
          << sum(static_cast<unsigned long>(offline.cells.n_owned))
          << " cells, "
          << sum(static_cast<unsigned long>(offline.cells.n_ghost))
          << " ghost cells, area = " << sum(area) << " m^2\n"
          << "Interfaces: " << sum(counted[0]) << " fault, " << sum(counted[1])
          << " S_0, " << sum(counted[2])
          << " plain; fault length = " << sum(fault_length) << " m\n"
          << "Partition: " << discretization_->n_partition_faces()
          << " faces between ranks, seen " << sum(partition)
          << " times (from both sides), " << sum(matched)
          << " matched through the ghost exchange\n";
  }

  void
  Simulator::output()
  {
    // A diverging run ends with a message, never with NaN output: a particle
    // speed above c_p means strains of order one, far outside small strain.
    double largest = 0;
    for (std::size_t k = 0;
         k < core::dofs_per_cell * std::size_t(offline.cells.n_owned);
         ++k)
      largest = std::max(largest, std::abs(time_integrator->velocity()[k]));
    largest = Utilities::MPI::max(largest, mpi_communicator);
    if (!(largest < material_.c_p))
      throw InputError(
        "The solution diverged before t = " + format_number(current_time) +
        " s (step " + std::to_string(current_step) +
        "), with a particle speed of " + format_number(largest) +
        " m/s: the time step is above the stable limit or the coupling is not coercive "
        "(raise Interfaces/interior penalty/Penalty parameter, lower Time/CFL number).");
    TimerOutput::Scope scope(*timer, "output");
    statistics.begin_row(current_time, current_step);
    std::string line;
    for (auto &p : postprocessors)
      {
        const std::string text = p->execute(*this, statistics);
        if (!text.empty())
          line += (line.empty() ? "" : ", ") + text;
      }
    statistics.end_row();
    // Progress: wall time so far and the estimated time to the end.
    const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - loop_start).count();
    const double remaining = current_time > 0 ?
                               wall * (time_parameters.end_time - current_time) / current_time :
                               0.0;
    pcout << std::setprecision(5) << "t = " << std::setw(10) << current_time
          << " s, step " << std::setw(7) << current_step << std::setprecision(3)
          << " (wall " << wall << " s, ETA " << std::max(remaining, 0.0) << " s)"
          << std::setprecision(5) << (line.empty() ? "" : ": ") << line
          << std::endl; // flushed: a log under nohup shows a live run
  }

  void
  Simulator::run()
  {
    timer = std::make_unique<TimerOutput>(mpi_communicator,
                                          pcout,
                                          TimerOutput::never,
                                          TimerOutput::wall_times);
    try
      {
        run_time_loop();
      }
    catch (const InputError &)
      {
        // Every rank sees the same input error: finish the timer collectively
        // and quietly before the error reaches main().
        timer.reset();
        throw;
      }
    timer->print_wall_time_statistics(mpi_communicator);
  }

  void
  Simulator::run_time_loop()
  {
    setup();
    const double end_time    = time_parameters.end_time;
    const double interval    = time_parameters.output_interval;
    double       next_output = 0;
    const auto due = [&]() { return current_time >= next_output - 1e-6 * dt; };
    loop_start = std::chrono::steady_clock::now();
    output();
    next_output += interval;
    const auto          start     = loop_start;
    const unsigned long max_steps = time_parameters.max_steps > 0 ?
                                      time_parameters.max_steps :
                                      std::numeric_limits<unsigned long>::max();
    while (current_time < end_time - 1e-6 * dt && current_step < max_steps)
      {
        {
          TimerOutput::Scope scope(*timer, "time steps");
          time_integrator->step(current_time, dt);
        }
        current_time += dt;
        ++current_step;
        for (auto *p : every_step_postprocessors)
          p->after_step(*this);
        const bool last =
          current_time >= end_time - 1e-6 * dt || current_step >= max_steps;
        if (due() || last)
          {
            output();
            while (due())
              next_output += (interval > 0 ? interval : dt);
          }
      }
    const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start)
        .count();
    for (auto &p : postprocessors)
      p->finalize(*this);
    const double cells =
      Utilities::MPI::sum(static_cast<double>(offline.cells.n_owned),
                          mpi_communicator);
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    const double resident =
      Utilities::MPI::sum(double(usage.ru_maxrss) * 1024.0, mpi_communicator);
    const double offline_bytes =
      Utilities::MPI::sum(double(offline.memory_bytes()), mpi_communicator);
    const double state_bytes =
      Utilities::MPI::sum(3.0 * sizeof(double) *
                            time_integrator->displacement().size(),
                          mpi_communicator);
    double streamed = op->streamed_bytes();
    for (const auto &law : laws)
      streamed += law->streamed_bytes();
    streamed = Utilities::MPI::sum(streamed, mpi_communicator);
    pcout << std::setprecision(4) << "Done: " << current_step << " steps in "
          << seconds << " s wall, "
          << (seconds > 0 ? cells * current_step / seconds : 0.0)
          << " element-steps/s\n"
          << "Memory: peak resident " << resident / 1e6
          << " MB over all ranks (" << resident / cells
          << " bytes/cell); offline data " << offline_bytes / cells
          << " bytes/cell, state u, v, f " << state_bytes / cells
          << " bytes/cell\n"
          << "Streamed per step (estimate from the array sizes): "
          << streamed / cells << " bytes/cell\n";
  }
} // namespace fracas
