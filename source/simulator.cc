#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/offline_data_builder.h>
#include <fracas/simulator.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iomanip>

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
  Simulator::declare_parameters(ParameterHandler &prm)
  {
    mesh::Discretization::declare_parameters(prm);

    prm.enter_subsection("Material");
    prm.declare_entry("Density",
                      "2670",
                      Patterns::Double(1e-3),
                      "Mass density rho [kg/m^3].");
    prm.declare_entry("P-wave speed",
                      "6000",
                      Patterns::Double(1e-3),
                      "P-wave speed c_p [m/s].");
    prm.declare_entry(
      "S-wave speed",
      "3464",
      Patterns::Double(1e-3),
      "S-wave speed c_s [m/s]; c_p > sqrt(4/3) c_s (positive bulk modulus).");
    prm.leave_subsection();

    prm.enter_subsection("Interfaces");
    prm.declare_entry(
      "Coupling",
      "penalty",
      Patterns::Selection("penalty"),
      "Coupling of intact interfaces. `penalty': the FDEM joint, traction = k [u] "
      "with k = Penalty factor * E / h, h the smaller altitude of the two cells.");
    prm.declare_entry("Penalty factor",
                      "100",
                      Patterns::Double(1e-6, 1e8),
                      "k h / E of the penalty coupling [-].");
    prm.declare_entry(
      "Points per edge",
      "2",
      Patterns::Integer(1, 2),
      "Integration points per interface: 1 (midpoint) or 2 (Gauss).");
    prm.leave_subsection();

    prm.enter_subsection("Time");
    prm.declare_entry("End time",
                      "1",
                      Patterns::Double(0),
                      "Simulated time [s].");
    prm.declare_entry(
      "CFL number",
      "0.9",
      Patterns::Double(1e-6, 1),
      "Time step as a fraction of the stable bound 2 / omega_max [-].");
    prm.declare_entry(
      "Time step",
      "0",
      Patterns::Double(0),
      "Time step [s]; 0: CFL number times the stable bound. A value above the "
      "stable bound is refused.");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    prm.declare_entry("Directory",
                      "output",
                      Patterns::DirectoryName(),
                      "Directory of all output (created if missing).");
    prm.declare_entry(
      "Interval",
      "0.1",
      Patterns::Double(0),
      "Simulated time between output steps [s]: a row of statistics.csv and the "
      "postprocessors' output; 0: every time step.");
    prm.leave_subsection();

    prm.enter_subsection("Initial conditions");
    prm.enter_subsection("Displacement");
    Functions::ParsedFunction<2>::declare_parameters(prm, 2);
    prm.leave_subsection();
    prm.enter_subsection("Velocity");
    Functions::ParsedFunction<2>::declare_parameters(prm, 2);
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    prm.declare_entry(
      "List of postprocessors",
      "visualization, energy",
      Patterns::MultipleSelection(postprocess::Registry::names()),
      "Comma-separated postprocessors, run at every output step:" +
        postprocess::Registry::documentation());
    postprocess::Registry::declare_parameters(prm);
    prm.leave_subsection();
  }

  namespace
  {
    /// Reads a ParsedFunction in subsection @p name; a bad expression names the
    /// parameter.
    void
    parse_function(ParameterHandler             &prm,
                   const std::string            &name,
                   Functions::ParsedFunction<2> &function)
    {
      prm.enter_subsection(name);
      const std::string expression = prm.get("Function expression");
      try
        {
          function.parse_parameters(prm);
          // muparser compiles lazily: evaluate once so that errors show here.
          for (unsigned int component = 0; component < function.n_components;
               ++component)
            (void)function.value(Point<2>(), component);
        }
      catch (const ExceptionBase &e)
        {
          prm.leave_subsection();
          throw InputError("Initial conditions/" + name +
                           "/Function expression = <" + expression +
                           "> does not parse: " + describe(e));
        }
      prm.leave_subsection();
    }
  } // namespace

  void
  Simulator::parse_parameters(ParameterHandler &prm)
  {
    discretization_->parse_parameters(prm);

    prm.enter_subsection("Material");
    material_.density = prm.get_double("Density");
    material_.c_p     = prm.get_double("P-wave speed");
    material_.c_s     = prm.get_double("S-wave speed");
    prm.leave_subsection();
    require(material_.c_p > std::sqrt(4.0 / 3.0) * material_.c_s,
            "Material/P-wave speed = " + format_number(material_.c_p) +
              " m/s: must exceed sqrt(4/3) * S-wave speed = " +
              format_number(std::sqrt(4.0 / 3.0) * material_.c_s) + " m/s.");

    prm.enter_subsection("Interfaces");
    coupling.coupling        = prm.get("Coupling");
    coupling.penalty_factor  = prm.get_double("Penalty factor");
    coupling.points_per_edge = prm.get_integer("Points per edge");
    prm.leave_subsection();

    prm.enter_subsection("Time");
    time_parameters.end_time       = prm.get_double("End time");
    time_parameters.cfl_number     = prm.get_double("CFL number");
    time_parameters.user_time_step = prm.get_double("Time step");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    output_dir                      = prm.get("Directory");
    time_parameters.output_interval = prm.get_double("Interval");
    prm.leave_subsection();
    require(!output_dir.empty(), "Output/Directory: must not be empty.");

    prm.enter_subsection("Initial conditions");
    parse_function(prm, "Displacement", initial_displacement);
    parse_function(prm, "Velocity", initial_velocity);
    prm.leave_subsection();

    prm.enter_subsection("Postprocessors");
    postprocessors.clear();
    for (const std::string &name :
         Utilities::split_string_list(prm.get("List of postprocessors")))
      {
        postprocessors.push_back(postprocess::Registry::create(
          name, "Postprocessors/List of postprocessors"));
        prm.enter_subsection(name);
        postprocessors.back()->parse_parameters(prm);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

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
    op              = std::make_unique<core::ElasticOperator>(offline,
                                                 material_,
                                                 coupling.penalty_factor,
                                                 coupling.points_per_edge);
    exchange        = std::make_unique<core::GhostExchange>(offline.ghosts,
                                                     mpi_communicator,
                                                     core::dofs_per_cell);
    time_integrator = std::make_unique<core::TimeIntegrator>(offline,
                                                             *op,
                                                             *exchange,
                                                             material_.density);
    setup_time_step();
    set_initial_conditions();

    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      {
        std::filesystem::create_directories(output_dir);
        statistics.open(output_dir + "/statistics.csv");
      }
    MPI_Barrier(mpi_communicator);
    every_step_postprocessors.clear();
    for (auto &p : postprocessors)
      {
        p->initialize(*this);
        if (p->needs_every_step())
          every_step_postprocessors.push_back(p.get());
      }
  }

  void
  Simulator::setup_time_step()
  {
    const double omega2 =
      Utilities::MPI::max(op->max_eigenvalue_bound(), mpi_communicator);
    stable_dt = 2.0 / std::sqrt(omega2);
    if (time_parameters.user_time_step > 0)
      {
        require(
          time_parameters.user_time_step <= stable_dt,
          "Time/Time step = " + format_number(time_parameters.user_time_step) +
            " s is above the stable bound " + format_number(stable_dt) +
            " s (2 / omega_max of this mesh, material and coupling); choose at most that.");
        dt = time_parameters.user_time_step;
      }
    else
      dt = time_parameters.cfl_number * stable_dt;
    pcout << std::setprecision(6) << "Time step: dt = " << dt
          << " s (stable bound " << stable_dt << " s), "
          << std::ceil(time_parameters.end_time / dt) << " steps to "
          << time_parameters.end_time << " s\n";
  }

  void
  Simulator::set_initial_conditions()
  {
    auto &u = time_integrator->displacement();
    auto &v = time_integrator->velocity();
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
    time_integrator->initialize();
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
    pcout << std::setprecision(5) << "t = " << std::setw(10) << current_time
          << " s, step " << std::setw(7) << current_step
          << (line.empty() ? "" : ": ") << line << "\n";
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
    output();
    next_output += interval;
    const auto start = std::chrono::steady_clock::now();
    while (current_time < end_time - 1e-6 * dt)
      {
        {
          TimerOutput::Scope scope(*timer, "time steps");
          time_integrator->step(dt);
        }
        current_time += dt;
        ++current_step;
        for (auto *p : every_step_postprocessors)
          p->after_step(*this);
        const bool last = current_time >= end_time - 1e-6 * dt;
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
    pcout << std::setprecision(4) << "Done: " << current_step << " steps in "
          << seconds << " s wall, "
          << (seconds > 0 ? cells * current_step / seconds : 0.0)
          << " element-steps/s\n";
  }
} // namespace fracas
