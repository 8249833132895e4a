#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/checkpoint.h>
#include <fracas/base/input_error.h>
#include <fracas/base/mpi_tools.h>
#include <fracas/base/parameters.h>
#include <fracas/base/stop_signal.h>
#include <fracas/core/compliance_correction.h>
#include <fracas/core/offline_data_builder.h>
#include <fracas/time_loop.h>

#include <sys/resource.h>

#include <chrono>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    double
    wall_clock()
    {
      return std::chrono::duration<double>(
               std::chrono::steady_clock::now().time_since_epoch())
        .count();
    }
  } // namespace

  TimeLoop::TimeLoop(MPI_Comm communicator)
    : comm(communicator)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(communicator) == 0)
    , discretization(std::make_unique<mesh::Discretization>(communicator))
  {}

  TimeLoop::~TimeLoop() = default;

  void
  TimeLoop::declare_parameters(ParameterHandler &prm)
  {
    mesh::Discretization::declare_parameters(prm);
    core::MaterialParameters::declare(prm);
    base::SceneConstants::declare_parameters(prm);
    interfaces::InterfaceSystem::declare_parameters(prm);
    core::BoundaryParameters::declare(prm);
    core::DampingParameters::declare(prm);
    initial_stress::declare_parameters(prm);
    core::InitialConditions::declare(prm);
    core::SourceParameters::declare(prm);
    core::TimeSection::declare(prm);
    core::CheckpointParameters::declare(prm);
    postprocess::Manager::declare_parameters(prm);
  }

  void
  TimeLoop::parse_parameters(ParameterHandler &prm)
  {
    discretization->parse_parameters(prm);
    material = core::MaterialParameters::parse(prm);
    constants.add({{"cs", material.c_s}, {"cp", material.c_p}}, "Material");
    constants.parse_parameters(prm);
    initial_stress_model =
      initial_stress::parse_parameters(prm, material, constants.all());
    const double r0 = initial_stress_model->process_zone_size();
    length_scale    = 1.0;
    if (discretization->length_unit() == "R_0")
      {
        require(
          r0 > 0,
          "Mesh/Length unit = R_0: needs an initial stress model that defines R_0 "
          "(Initial stress/Model = depth).");
        length_scale = r0;
        discretization->scale_lengths(length_scale);
      }
    constants.add(initial_stress_model->scene_constants(),
                  "Initial stress/" + prm.get({"Initial stress"}, "Model"));
    interfaces.parse_parameters(prm, constants.all());
    discretization->set_fault_on_one_rank(interfaces.fault_on_one_rank());
    discretization->set_fault_vertex_cells_together(interfaces.ties_glue());
    boundary_parameters.parse(prm);
    damping.parse(prm, constants.all());
    initial_conditions.parse(prm);
    source.parse(prm);
    time_parameters = core::TimeSection::parse(prm, constants.all());
    checkpoint.parse(prm, constants.all());
    {
      std::ostringstream text;
      prm.print_parameters(text, ParameterHandler::ShortPRM);
      parameters_text = text.str();
    }
    postprocessors.parse_parameters(prm, constants.all());
    postprocessors.check_required_fields(interfaces);
  }

  void
  TimeLoop::setup()
  {
    {
      TimerOutput::Scope scope(*timer, "setup: mesh");
      discretization->setup(pcout.get_stream());
    }
    {
      TimerOutput::Scope scope(*timer, "setup: offline data");
      offline = core::build_offline_data(
        discretization->triangulation(),
        [this](bool on_fault, double x, double y) {
          return interfaces.classify(on_fault, x, y);
        },
        interfaces.ties_glue());
      sigma0        = initial_stress_model->field();
      energy_volume = energy::locate_volume(offline, comm);
      // The energies are summed only if a postprocessor asks.
      if (postprocessors.needs_energy_accounting())
        ledger = std::make_unique<energy::Ledger>(offline, energy_volume);
      interfaces.initialize(offline, material, sigma0, ledger.get(), comm);
    }
    if (restart_state)
      check_restart_mesh();
    print_offline_summary();
    pcout << std::setprecision(6) << "Material: rho = " << material.density
          << " kg/m^3, c_p = " << material.c_p << " m/s, c_s = " << material.c_s
          << " m/s, E = " << material.youngs_modulus()
          << " Pa, nu = " << material.poisson_ratio()
          << ", mu = " << material.mu() << " Pa\n";
    if (pcout.is_active())
      {
        initial_stress_model->print(pcout.get_stream());
        constants.print(pcout.get_stream());
      }

    op       = std::make_unique<core::ElasticOperator>(offline,
                                                 material,
                                                 damping.fractions(offline),
                                                 damping.kelvin_voigt_fractions(
                                                   offline));
    boundary = std::make_unique<core::BoundaryConditions>(
      offline,
      material,
      boundary_parameters.types,
      boundary_parameters.penalty_factor);
    exchange = std::make_unique<core::GhostExchange>(offline.ghosts,
                                                     comm,
                                                     core::dofs_per_cell);
    correct_spring_compliance();
    setup_source();
    integrator               = std::make_unique<core::TimeIntegrator>(offline,
                                                        *op,
                                                        interfaces,
                                                        *boundary,
                                                        source.source,
                                                        *exchange,
                                                        material.density,
                                                        time_parameters);
    const core::StableStep s = integrator->setup_time_step(comm);
    pcout << std::setprecision(6) << "Time step: dt = " << s.dt
          << " s (stable bound " << s.stable_dt
          << " s; omega_max^2 <= " << s.element_bound << " cells + "
          << s.coupling_bound << " couplings 1/s^2, damping ratio "
          << s.damping_ratio << " from " << s.cell_damping_rate << " cells + "
          << s.dashpot_damping_rate << " dashpots 1/s), "
          << std::ceil(time_parameters.end_time / s.dt - 1e-6) << " steps to "
          << time_parameters.end_time << " s\n";
    // Each part alone: its bound and the step it would allow with the
    // cells (2 / sqrt(cells + part), undamped).
    pcout << "Step bound by part: cells " << s.element_bound << " 1/s^2 (dt "
          << 2 / std::sqrt(s.element_bound) << " s)";
    for (const auto &[name, bound] : s.part_bounds)
      pcout << ", " << name << " " << bound << " (dt "
            << 2 / std::sqrt(s.element_bound + bound) << " s)";
    pcout << "; damping: cells " << s.cell_damping_rate << ", dashpots "
          << s.dashpot_damping_rate << " 1/s\n";

    view =
      std::make_unique<postprocess::View>(comm,
                                          postprocessors.output_directory(),
                                          length_scale,
                                          offline,
                                          material,
                                          sigma0,
                                          *op,
                                          *integrator,
                                          interfaces,
                                          energy_volume,
                                          ledger.get());
    // With accounting, the state at t = 0 (F_0 included) before the
    // postprocessors first look at it.
    interfaces.check_declared_fields(comm);
    integrator->set_accounting(ledger != nullptr);
    initial_conditions.apply(offline,
                             integrator->displacement(),
                             integrator->initial_velocity());
    integrator->initialize();
    interfaces.bring_accounts_up_to_date();
    postprocessors.initialize(*view);
  }

  void
  TimeLoop::correct_spring_compliance()
  {
    if (!interfaces.corrects_spring_compliance())
      return;
    std::vector<double> stiffness = core::compliance_corrected_stiffness(
      offline,
      material.lambda(),
      material.mu(),
      interfaces.intact_stiffness(),
      "Interfaces/Correct spring compliance");
    // The shear modulus C_22 against mu: how much the springs soften.
    double largest = 0, sum = 0;
    for (std::uint32_t c = 0; c < offline.cells.n_owned; ++c)
      {
        const double ratio = stiffness[6 * std::size_t(c) + 5] / material.mu();
        largest            = std::max(largest, ratio);
        sum += ratio;
      }
    stiffness.resize(6 * std::size_t(offline.cells.n_total()));
    exchange->exchange(stiffness.data());
    op->set_cell_stiffness(std::move(stiffness));
    const double n_cells =
      Utilities::MPI::sum(double(offline.cells.n_owned), comm);
    pcout << std::setprecision(4)
          << "Spring compliance corrected: the cells' shear stiffness is "
          << Utilities::MPI::sum(sum, comm) / n_cells
          << " mu on average, up to " << Utilities::MPI::max(largest, comm)
          << " mu\n";
  }

  void
  TimeLoop::setup_source()
  {
    if (!source.enabled)
      return;
    // The point may sit on an edge between ranks: the cell of lowest global
    // index takes it.
    const std::uint64_t mine =
      source.source.locate(offline, source.x, source.y);
    const std::uint64_t best = min_over_ranks(mine, comm);
    require(best != std::numeric_limits<std::uint64_t>::max(),
            "Sources/Point force/x, y = (" + format_number(source.x) + ", " +
              format_number(source.y) + ") m: the point is outside the mesh.");
    source.source.active = (mine == best);
  }

  void
  TimeLoop::print_offline_summary() const
  {
    const core::Interfaces &in        = offline.interfaces;
    unsigned long           partition = 0;
    double                  area      = 0;
    for (std::uint32_t c = 0; c < offline.cells.n_owned; ++c)
      area += offline.cells.area[c];
    for (std::uint32_t i = 0; i < in.n(); ++i)
      partition += (in.owned[i] != 3);

    // Ghost check: the owners' node coordinates, received through the ghost
    // exchange, must equal the ghost cells' own coordinates.
    std::vector<double> received(offline.cells.coordinates);
    std::fill(received.begin() + 6 * std::size_t(offline.cells.n_owned),
              received.end(),
              0.0);
    core::GhostExchange(offline.ghosts, comm, 6).exchange(received.data());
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
      return Utilities::MPI::sum(value, comm);
    };
    const unsigned long cells =
      sum(static_cast<unsigned long>(offline.cells.n_owned));
    const unsigned long ghosts =
      sum(static_cast<unsigned long>(offline.cells.n_ghost));
    const double        total_area = sum(area);
    const unsigned long seen = sum(partition), ok = sum(matched);
    pcout << std::setprecision(12)
          << "Distributed: " << Utilities::MPI::n_mpi_processes(comm)
          << " rank(s), " << cells << " cells, " << ghosts
          << " ghost cells, area = " << total_area << " m^2\n";
    interfaces.print_summary(pcout.get_stream(), comm);
    pcout << "Partition: " << discretization->n_partition_faces()
          << " faces between ranks, seen " << seen
          << " times (from both sides), " << ok
          << " matched through the ghost exchange\n";
  }

  namespace
  {
    /// The owned cell with the largest |value| of a 6-per-cell field, a
    /// non-finite value counting as infinite (std::max would drop a NaN).
    std::pair<double, std::uint32_t>
    largest_magnitude(const std::vector<double> &field, const std::uint32_t n)
    {
      std::pair<double, std::uint32_t> worst = {0.0, 0};
      for (std::uint32_t c = 0; c < n; ++c)
        for (unsigned int k = 0; k < core::dofs_per_cell; ++k)
          {
            const double x = field[core::dofs_per_cell * std::size_t(c) + k];
            const double a = std::isfinite(x) ? std::abs(x) : HUGE_VAL;
            if (a > worst.first)
              worst = {a, c};
            if (a == HUGE_VAL)
              return worst;
          }
      return worst;
    }
  } // namespace

  void
  TimeLoop::check_finite() const
  {
    // A diverging run ends with a message, never with NaN output: a
    // non-finite displacement or velocity, or a particle speed above c_p
    // (strains of order one, far outside small strain).
    const std::uint32_t n = offline.cells.n_owned;
    const auto [u_worst, u_cell] =
      largest_magnitude(integrator->displacement(), n);
    const auto [v_worst, v_cell] = largest_magnitude(integrator->velocity(), n);
    // A non-finite velocity is named first: it makes u non-finite too.
    const bool   u_bad = u_worst == HUGE_VAL && v_worst != HUGE_VAL;
    const double worst = u_bad ? HUGE_VAL : v_worst;
    const auto   cell  = u_bad ? u_cell : v_cell;
    // The rank with the worst value tells where (the cell's centroid).
    struct
    {
      double value;
      int    rank;
    } local = {worst, static_cast<int>(Utilities::MPI::this_mpi_process(comm))},
      global;
    MPI_Allreduce(&local, &global, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm);
    if (global.value < material.c_p)
      return;
    double where[2] = {0, 0};
    if (local.rank == global.rank && n > 0)
      {
        const double *xc = &offline.cells.coordinates[6 * std::size_t(cell)];
        where[0]         = (xc[0] + xc[2] + xc[4]) / 3;
        where[1]         = (xc[1] + xc[3] + xc[5]) / 3;
      }
    MPI_Bcast(where, 2, MPI_DOUBLE, global.rank, comm);
    const bool infinite = global.value == HUGE_VAL;
    const bool in_u     = infinite && Utilities::MPI::max(u_bad ? 1 : 0, comm);
    const std::string what =
      infinite ?
        std::string("a non-finite ") + (in_u ? "displacement" : "velocity") :
        "a particle speed of " + format_number(global.value) + " m/s";
    throw InputError(
      "The solution diverged before t = " + format_number(integrator->time()) +
      " s (step " + std::to_string(integrator->step_number()) + "), with " +
      what + " in the cell at (" + format_number(where[0]) + ", " +
      format_number(where[1]) +
      ") m: the time step is above the stable limit, the coupling is not coercive "
      "(raise Interfaces/interior penalty/Penalty parameter, lower Time/CFL number), "
      "or an input (an initial condition, a law's parameter) is not finite.");
  }

  void
  TimeLoop::output()
  {
    check_finite();
    std::string line;
    {
      TimerOutput::Scope scope(*timer, "output");
      interfaces.bring_accounts_up_to_date();
      line = postprocessors.execute(*view);
    }
    // Progress: wall time so far and the estimated time to the end.
    const double t    = integrator->time();
    const double wall = wall_clock() - loop_wall_start;
    const double remaining =
      t > start_time ?
        wall * (time_parameters.end_time - t) / (t - start_time) :
        0.0;
    pcout << std::setprecision(5) << "t = " << std::setw(10) << t << " s, step "
          << std::setw(7) << integrator->step_number() << std::setprecision(3)
          << " (wall " << wall << " s, ETA " << std::max(remaining, 0.0)
          << " s)" << std::setprecision(5) << (line.empty() ? "" : ": ") << line
          << std::endl; // flushed: a log under nohup shows a live run
  }

  void
  TimeLoop::run()
  {
    timer = std::make_unique<TimerOutput>(comm,
                                          pcout,
                                          TimerOutput::never,
                                          TimerOutput::wall_times);
    try
      {
        // A checkpoint that does not belong to this scene is refused before
        // anything is written into the output directory.
        if (!restart_file.empty())
          read_restart_file();
        setup();
        const double interval = postprocessors.interval();
        const double dt       = integrator->time_step();
        const auto   due      = [&](const double next) {
          return integrator->time() >= next - 1e-6 * dt;
        };
        next_output          = 0;
        next_checkpoint      = checkpoint.interval;
        loop_wall_start      = wall_clock();
        last_checkpoint_wall = loop_wall_start;
        if (restart_file.empty())
          {
            output();
            next_output += interval;
          }
        else
          restore();
        start_time = integrator->time();
        start_step = integrator->step_number();
        // No barrier, timer scope or allocation per step: the steps are
        // timed by the clock around the loop.
        double step_seconds = 0;
        base::install_stop_handlers();
        while (!integrator->finished())
          {
            const double start = wall_clock();
            integrator->step();
            step_seconds += wall_clock() - start;
            postprocessors.after_step(*view);
            bool       wall_due = false;
            const bool stop     = stop_agreed(wall_due);
            const bool regular  = due(next_output) || integrator->finished();
            bool       saved    = false;
            // A stop between output steps: the checkpoint comes before the
            // stop's own output, so that a restart writes the same files as
            // a run that did not stop.
            if (stop && !regular && checkpoint.on_signal)
              {
                write_checkpoint();
                saved = true;
              }
            if (regular || stop)
              {
                output();
                while (due(next_output))
                  next_output += (interval > 0 ? interval : dt);
              }
            const bool timed = checkpoint.interval > 0 && due(next_checkpoint);
            while (checkpoint.interval > 0 && due(next_checkpoint))
              next_checkpoint += checkpoint.interval;
            if (!saved && (timed || wall_due || (stop && checkpoint.on_signal)))
              write_checkpoint();
            if (stop)
              break;
          }
        const double loop_seconds = wall_clock() - loop_wall_start;
        interfaces.bring_accounts_up_to_date();
        postprocessors.finalize(*view);
        print_figures(loop_seconds);
        pcout << std::setprecision(4)
              << "Time steps: " << integrator->step_number() - start_step
              << " in " << step_seconds << " s wall (rank 0)\n";
        print_load_balance();
        if (stopped_by != 0)
          pcout << "Stopped by signal " << stopped_by
                << " at t = " << integrator->time() << " s (step "
                << integrator->step_number() << "): the outputs are this step's"
                << (checkpoint.on_signal ?
                      "; continue with --restart and the checkpoint above." :
                      " (Checkpoint/On signal = false: no checkpoint).")
                << std::endl;
      }
    catch (const InputError &)
      {
        // Every rank sees the same input error: finish the timer collectively
        // and quietly before the error reaches main().
        timer.reset();
        throw;
      }
    timer->print_wall_time_statistics(comm);
  }

  bool
  TimeLoop::stop_agreed(bool &wall_checkpoint_due)
  {
    // Every 16 steps: one small reduction, so that every rank stops (and
    // checkpoints) at the same step (mpirun forwards the signal to each
    // rank at its own time; the wall clocks differ).
    wall_checkpoint_due = false;
    if (integrator->step_number() % 16 != 0)
      return false;
    int local[2] = {base::stop_signal(), 0};
    if (checkpoint.wall_interval > 0 &&
        Utilities::MPI::this_mpi_process(comm) == 0 &&
        wall_clock() - last_checkpoint_wall >= checkpoint.wall_interval)
      local[1] = 1;
    int global[2];
    MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, comm);
    stopped_by          = global[0];
    wall_checkpoint_due = global[1] != 0;
    return stopped_by != 0;
  }

  void
  TimeLoop::serialize_state(base::StateArchive &archive)
  {
    {
      base::StateArchive::Scope scope(archive, "time_loop");
      archive.io("next_output", next_output);
      archive.io("next_checkpoint", next_checkpoint);
    }
    integrator->serialize_state(archive);
    interfaces.serialize_state(archive);
    if (ledger)
      ledger->serialize_state(archive);
    postprocessors.serialize_state(archive);
  }

  std::uint64_t
  TimeLoop::mesh_hash() const
  {
    const std::uint64_t mine =
      base::hash_bytes(offline.cells.coordinates.data(),
                       6 * sizeof(double) * std::size_t(offline.cells.n_owned));
    const std::vector<std::uint64_t> all =
      Utilities::MPI::all_gather(comm, mine);
    return base::hash_bytes(all.data(), all.size() * sizeof(std::uint64_t));
  }

  void
  TimeLoop::write_checkpoint()
  {
    TimerOutput::Scope scope(*timer, "checkpoint");
    base::StateArchive archive(base::StateArchive::Mode::save);
    serialize_state(archive);
    base::CheckpointInfo info;
    info.step      = integrator->step_number();
    info.time      = integrator->time();
    info.ranks     = Utilities::MPI::n_mpi_processes(comm);
    info.mesh_hash = mesh_hash();
    info.cells =
      Utilities::MPI::sum(static_cast<std::uint64_t>(offline.cells.n_owned),
                          comm);
    info.parameters = parameters_text;
    const std::string file =
      base::write_checkpoint(comm,
                             postprocessors.output_directory() + "/checkpoints",
                             info,
                             archive,
                             checkpoint.keep);
    last_checkpoint_wall = wall_clock();
    pcout << std::setprecision(6) << "Checkpoint: " << file
          << " (t = " << info.time << " s, step " << info.step << ")"
          << std::endl;
  }

  void
  TimeLoop::read_restart_file()
  {
    restart_state = std::make_unique<base::StateArchive>(
      base::read_checkpoint(comm, restart_file, restart_info));
    const std::string differs =
      first_parameter_difference(restart_info.parameters, parameters_text);
    require(differs.empty(),
            "Cannot restart from " + restart_file + ": " + differs +
              " (only Time/End time, Time/Maximum number of steps, "
              "Output/Directory and the Checkpoint section may change at a "
              "restart).");
  }

  void
  TimeLoop::check_restart_mesh() const
  {
    const std::uint64_t cells =
      Utilities::MPI::sum(static_cast<std::uint64_t>(offline.cells.n_owned),
                          comm);
    require(restart_info.cells == cells &&
              restart_info.mesh_hash == mesh_hash(),
            "Cannot restart from " + restart_file + ": it was written for " +
              "another mesh or partition (" +
              std::to_string(restart_info.cells) + " cells; this run has " +
              std::to_string(cells) +
              "). Restart with the scene and rank count that wrote it.");
  }

  void
  TimeLoop::restore()
  {
    serialize_state(*restart_state);
    restart_state.reset();
    pcout << std::setprecision(6) << "Restarted from " << restart_file
          << " at t = " << integrator->time() << " s (step "
          << integrator->step_number() << ")" << std::endl;
  }

  void
  TimeLoop::print_load_balance() const
  {
    const auto &phases = integrator->phase_seconds();
    const auto  range  = [&](const double x) {
      const auto         m = Utilities::MPI::min_max_avg(x, comm);
      std::ostringstream out;
      out << std::setprecision(4) << m.min << " / " << m.max;
      return out.str();
    };
    const std::string cells = range(phases.cells),
                      wait  = range(phases.ghost_wait),
                      other = range(phases.couplings);
    pcout << "Stepping per rank (s wall, min / max over ranks): cells " << cells
          << ", wait for ghosts " << wait << ", couplings " << other << "\n";
  }

  void
  TimeLoop::print_figures(const double seconds) const
  {
    const double cells =
      Utilities::MPI::sum(static_cast<double>(offline.cells.n_owned), comm);
    rusage usage;
    getrusage(RUSAGE_SELF, &usage);
    const double resident =
      Utilities::MPI::sum(double(usage.ru_maxrss) * 1024.0, comm);
    const double offline_bytes =
      Utilities::MPI::sum(double(offline.memory_bytes()), comm);
    const double state_bytes = Utilities::MPI::sum(
      3.0 * sizeof(double) * integrator->displacement().size(), comm);
    const double streamed = Utilities::MPI::sum(
      double(op->streamed_bytes() + interfaces.streamed_bytes()), comm);
    const unsigned long steps = integrator->step_number() - start_step;
    pcout << std::setprecision(4) << "Done: " << steps << " steps in "
          << seconds << " s wall, "
          << (seconds > 0 ? cells * steps / seconds : 0.0)
          << " element-steps/s\n"
          << "Memory: peak resident " << resident / 1e6
          << " MB over all ranks (" << resident / cells
          << " bytes/cell); offline data " << offline_bytes / cells
          << " bytes/cell, state u, v, f " << state_bytes / cells
          << " bytes/cell\n"
          << "Streamed per step (estimate from the array sizes): "
          << streamed / cells << " bytes/cell\n";
    for (const auto &[name, value] : interfaces.run_counts())
      pcout << "Interfaces: " << name << " " << Utilities::MPI::sum(value, comm)
            << "\n";
  }
} // namespace fracas
