// Declaration and reading of the Simulator's parameters.

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/interfaces/fault_law.h>
#include <fracas/interfaces/registry.h>
#include <fracas/simulator.h>

#include <cmath>

namespace fracas
{
  using namespace dealii;

  namespace
  {
    const char *boundary_type_names =
      "free|absorbing|fixed normal|fixed tangential|fixed";
    const char *side_names[4] = {"Left", "Right", "Bottom", "Top"};

    core::BoundaryType
    boundary_type(const std::string &name)
    {
      if (name == "absorbing")
        return core::BoundaryType::absorbing;
      if (name == "fixed normal")
        return core::BoundaryType::fixed_normal;
      if (name == "fixed tangential")
        return core::BoundaryType::fixed_tangential;
      if (name == "fixed")
        return core::BoundaryType::fixed;
      return core::BoundaryType::free;
    }

    void
    declare_interfaces(ParameterHandler &prm)
    {
      prm.enter_subsection("Interfaces");
      prm.declare_entry(
        "Coupling",
        "penalty",
        Patterns::Selection(interfaces::Registry::names()),
        "Coupling of the intact interfaces (every interior edge, the fault "
        "included until a fault law is chosen):" +
          interfaces::Registry::documentation());
      prm.declare_entry(
        "Points per edge",
        "2",
        Patterns::Integer(1, 2),
        "Integration points per interface: 1 (midpoint) or 2 (Gauss) [-]. With 1, "
        "a jump that changes sign along the edge is not resisted.");
      interfaces::Registry::declare_parameters(prm);
      prm.declare_entry(
        "Fault law",
        "none",
        Patterns::Selection("none|" + interfaces::FaultLawRegistry::names()),
        "The law of the main fault's interfaces; `none': glued by the Coupling." +
          interfaces::FaultLawRegistry::documentation());
      interfaces::FaultLawRegistry::declare_parameters(prm);
      prm.leave_subsection();
    }

    void
    declare_boundary_and_damping(ParameterHandler &prm)
    {
      prm.enter_subsection("Boundary conditions");
      for (unsigned int id = 0; id < 4; ++id)
        prm.declare_entry(
          side_names[id],
          "free",
          Patterns::Selection(boundary_type_names),
          std::string("Boundary id ") + std::to_string(id) + " (the " +
            side_names[id] +
            " side of the generated rectangle). `free': traction-free; `absorbing': "
            "Lysmer-Kuhlemeyer dashpots rho c_p, rho c_s (implicit, no step limit); "
            "`fixed normal' (roller), `fixed tangential', `fixed': that part of the "
            "displacement held at zero by a penalty. Other ids are free.");
      prm.declare_entry(
        "Penalty factor",
        "100",
        Patterns::Double(1e-3, 1e8),
        "k h / E of the penalty springs of fixed boundaries [-].");
      prm.leave_subsection();

      prm.enter_subsection("Damping");
      prm.declare_entry(
        "Viscous fraction",
        "0",
        Patterns::Double(0, 10),
        "Munjiza's viscous damping: eta / eta_crit with eta_crit = 2 h sqrt(E rho) "
        "per cell [-]; viscous stress eta * sym(grad v). 0: none (and no cost).");
      prm.leave_subsection();
    }

    void
    declare_initial_state(ParameterHandler &prm)
    {
      prm.enter_subsection("Initial stress");
      prm.declare_entry(
        "Model",
        "uniform",
        Patterns::Selection(initial_stress::Registry::names()),
        "The initial stress sigma0 (the solution is the change from it):" +
          initial_stress::Registry::documentation());
      initial_stress::Registry::declare_parameters(prm);
      prm.leave_subsection();

      prm.enter_subsection("Initial conditions");
      for (const char *name : {"Displacement", "Velocity"})
        {
          prm.enter_subsection(name);
          Functions::ParsedFunction<2>::declare_parameters(prm, 2);
          prm.leave_subsection();
        }
      prm.leave_subsection();

      prm.enter_subsection("Sources");
      prm.enter_subsection("Point force");
      prm.declare_entry("Enable",
                        "false",
                        Patterns::Bool(),
                        "A point force F(t) = (Fx, Fy) ricker(t).");
      prm.declare_entry("x", "0", Patterns::Double(), "Position x [m].");
      prm.declare_entry("y", "0", Patterns::Double(), "Position y [m].");
      prm.declare_entry("Fx",
                        "0",
                        Patterns::Double(),
                        "Amplitude, x component [N/m].");
      prm.declare_entry("Fy",
                        "1e9",
                        Patterns::Double(),
                        "Amplitude, y component [N/m].");
      prm.declare_entry("Peak frequency",
                        "5",
                        Patterns::Double(1e-6),
                        "Ricker peak frequency f0 [Hz].");
      prm.declare_entry("Delay",
                        "0.3",
                        Patterns::Double(0),
                        "Time t0 of the Ricker peak [s].");
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    declare_time_and_output(ParameterHandler &prm)
    {
      prm.enter_subsection("Time");
      prm.declare_entry("End time",
                        "1",
                        Patterns::Double(0),
                        "Simulated time [s].");
      prm.declare_entry("CFL number",
                        "0.9",
                        Patterns::Double(1e-6, 1),
                        "Time step as a fraction of the stable bound [-].");
      prm.declare_entry(
        "Maximum number of steps",
        "0",
        Patterns::Integer(0),
        "Stop after this many steps even before End time (benchmarks) [-]; 0: no limit.");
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
    declare_interfaces(prm);
    declare_boundary_and_damping(prm);
    declare_initial_state(prm);
    declare_time_and_output(prm);
  }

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
              " m/s: must exceed sqrt(4/3) * " + "S-wave speed = " +
              format_number(std::sqrt(4.0 / 3.0) * material_.c_s) + " m/s.");

    prm.enter_subsection("Interfaces");
    coupling_name   = prm.get("Coupling");
    points_per_edge = prm.get_integer("Points per edge");
    laws.clear();
    // One law object per interface kind, each with the coupling's parameters.
    for (unsigned int kind = 0;
         kind < static_cast<unsigned>(core::InterfaceKind::n_kinds);
         ++kind)
      {
        laws.push_back(
          interfaces::Registry::create(coupling_name, "Interfaces/Coupling"));
        prm.enter_subsection(coupling_name);
        laws.back()->parse_parameters(prm);
        prm.leave_subsection();
      }
    const std::string fault_law_name = prm.get("Fault law");
    fault_law_                       = nullptr;
    if (fault_law_name != "none")
      {
        auto law = interfaces::FaultLawRegistry::create(fault_law_name,
                                                        "Interfaces/Fault law");
        prm.enter_subsection(fault_law_name);
        law->parse_parameters(prm);
        prm.leave_subsection();
        fault_law_ = law.get();
        require(
          points_per_edge == 2,
          "Interfaces/Points per edge = 1 with Interfaces/Fault law = " +
            fault_law_name +
            ": the fault needs 2; with the midpoint alone a slip that changes sign along an edge "
            "is unresisted (TPV3-2D came out 125-140 % off in rupture time).");
        laws[static_cast<unsigned>(core::InterfaceKind::fault)] =
          std::move(law);
      }
    prm.leave_subsection();

    prm.enter_subsection("Boundary conditions");
    for (unsigned int id = 0; id < 4; ++id)
      boundary_types[id] = boundary_type(prm.get(side_names[id]));
    boundary_penalty_factor = prm.get_double("Penalty factor");
    prm.leave_subsection();
    prm.enter_subsection("Damping");
    damping_fraction = prm.get_double("Viscous fraction");
    prm.leave_subsection();

    prm.enter_subsection("Initial stress");
    const std::string model = prm.get("Model");
    initial_stress_model =
      initial_stress::Registry::create(model, "Initial stress/Model");
    prm.enter_subsection(model);
    initial_stress_model->parse_parameters(prm);
    prm.leave_subsection();
    prm.leave_subsection();
    initial_stress_model->initialize(material_);
    length_scale = 1.0;
    if (discretization_->length_unit() == "R_0")
      {
        length_scale = initial_stress_model->process_zone_size();
        require(
          length_scale > 0,
          "Mesh/Length unit = R_0: needs an initial stress model that defines R_0 "
          "(Initial stress/Model = depth), not `" +
            model + "'.");
        discretization_->scale_lengths(length_scale);
      }

    prm.enter_subsection("Initial conditions");
    parse_function(prm, "Displacement", initial_displacement);
    parse_function(prm, "Velocity", initial_velocity);
    prm.leave_subsection();

    prm.enter_subsection("Sources");
    prm.enter_subsection("Point force");
    source_parameters.enabled = prm.get_bool("Enable");
    source_parameters.x       = prm.get_double("x");
    source_parameters.y       = prm.get_double("y");
    source.fx                 = prm.get_double("Fx");
    source.fy                 = prm.get_double("Fy");
    source.peak_frequency     = prm.get_double("Peak frequency");
    source.delay              = prm.get_double("Delay");
    prm.leave_subsection();
    prm.leave_subsection();

    prm.enter_subsection("Time");
    time_parameters.end_time       = prm.get_double("End time");
    time_parameters.cfl_number     = prm.get_double("CFL number");
    time_parameters.user_time_step = prm.get_double("Time step");
    time_parameters.max_steps      = prm.get_integer("Maximum number of steps");
    prm.leave_subsection();

    prm.enter_subsection("Output");
    output_dir                      = prm.get("Directory");
    time_parameters.output_interval = prm.get_double("Interval");
    prm.leave_subsection();
    require(!output_dir.empty(), "Output/Directory: must not be empty.");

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
} // namespace fracas
