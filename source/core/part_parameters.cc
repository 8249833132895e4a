// The parameter subsections of the core parts (Material, Boundary
// conditions, Damping, Sources, Time, Initial conditions).

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/part_parameters.h>

#include <cmath>

namespace fracas::core
{
  using namespace dealii;

  // ------------------------------------------------------------------ Material

  void
  MaterialParameters::declare(ParameterHandler &prm)
  {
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
  }

  Material
  MaterialParameters::parse(ParameterHandler &prm)
  {
    Material m;
    prm.enter_subsection("Material");
    m.density = prm.get_double("Density");
    m.c_p     = prm.get_double("P-wave speed");
    m.c_s     = prm.get_double("S-wave speed");
    prm.leave_subsection();
    require(m.c_p > std::sqrt(4.0 / 3.0) * m.c_s,
            "Material/P-wave speed = " + format_number(m.c_p) +
              " m/s: must exceed sqrt(4/3) * S-wave speed = " +
              format_number(std::sqrt(4.0 / 3.0) * m.c_s) + " m/s.");
    return m;
  }

  // ------------------------------------------------------ Boundary conditions

  namespace
  {
    const char *boundary_type_names =
      "free|absorbing|fixed normal|fixed tangential|fixed";
    const char *side_names[4] = {"Left", "Right", "Bottom", "Top"};

    BoundaryType
    boundary_type(const std::string &name)
    {
      if (name == "absorbing")
        return BoundaryType::absorbing;
      if (name == "fixed normal")
        return BoundaryType::fixed_normal;
      if (name == "fixed tangential")
        return BoundaryType::fixed_tangential;
      if (name == "fixed")
        return BoundaryType::fixed;
      return BoundaryType::free;
    }
  } // namespace

  void
  BoundaryParameters::declare(ParameterHandler &prm)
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
  }

  void
  BoundaryParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Boundary conditions");
    for (unsigned int id = 0; id < 4; ++id)
      types[id] = boundary_type(prm.get(side_names[id]));
    penalty_factor = prm.get_double("Penalty factor");
    prm.leave_subsection();
  }

  // ------------------------------------------------------------------ Damping

  void
  DampingParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Damping");
    prm.declare_entry(
      "Viscous fraction",
      "0",
      Patterns::Anything(),
      "Munjiza's viscous damping: eta / eta_crit with eta_crit = 2 h sqrt(E rho) per "
      "cell [-], a muparser expression of the cell centroid x, y [m] (with the "
      "initial-stress model's constants, e.g. R0), e.g. `0.1' everywhere or `abs(y) < 150 ? 0.1 : 0' "
      "for one element row along the fault; viscous stress eta * sym(grad v). "
      "0 everywhere: none (and no cost).");
    prm.declare_entry(
      "Kelvin-Voigt time",
      "0",
      Patterns::Anything(),
      "SEM2DPACK's Kelvin-Voigt damping, viscous stress tau C : sym(grad v), "
      "with tau in units of the cells' stable step dt_cells = 2 / "
      "sqrt(max eigenvalue of the cells' M^-1 K) (the step the waves alone "
      "allow; the interface springs do not enter it) [-], a muparser "
      "expression of the cell centroid x, y [m] (with the constants, e.g. R0), "
      "e.g. `abs(y) < 0.2*R0 ? 0.2 : 0' for two element rows along a fault "
      "at h = 0.1 R_0 (SEM2DPACK: 0.1-0.3 in one or two rows). Adds to the "
      "Viscous fraction's damping; 0 everywhere: none (and no cost). See "
      "doc/numerical-damping.md.");
    prm.leave_subsection();
  }

  void
  DampingParameters::parse(ParameterHandler &prm, const Constants &named)
  {
    prm.enter_subsection("Damping");
    expression              = prm.get("Viscous fraction");
    kelvin_voigt_expression = prm.get("Kelvin-Voigt time");
    prm.leave_subsection();
    constants = named;
    (void)parse_expression("Damping/Viscous fraction", expression, constants);
    (void)parse_expression("Damping/Kelvin-Voigt time",
                           kelvin_voigt_expression,
                           constants);
  }

  namespace
  {
    /// An expression of the centroid at each owned cell, in [0, 10].
    std::vector<double>
    cell_values(const OfflineData &data,
                const std::string &parameter,
                const std::string &expression,
                const Constants   &constants)
    {
      const auto f = parse_expression(parameter, expression, constants);
      std::vector<double> result(data.cells.n_owned);
      for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
        {
          const double *xc = &data.cells.coordinates[6 * std::size_t(c)];
          const double  x  = (xc[0] + xc[2] + xc[4]) / 3,
                       y   = (xc[1] + xc[3] + xc[5]) / 3;
          result[c]        = f->value(Point<2>(x, y));
          require(result[c] >= 0 && result[c] <= 10,
                  parameter + " = <" + expression + "> is " +
                    format_number(result[c]) + " at (" + format_number(x) +
                    ", " + format_number(y) + ") m: must lie in [0, 10].");
        }
      return result;
    }
  } // namespace

  std::vector<double>
  DampingParameters::fractions(const OfflineData &data) const
  {
    return cell_values(data, "Damping/Viscous fraction", expression, constants);
  }

  std::vector<double>
  DampingParameters::kelvin_voigt_fractions(const OfflineData &data) const
  {
    return cell_values(data,
                       "Damping/Kelvin-Voigt time",
                       kelvin_voigt_expression,
                       constants);
  }

  // ------------------------------------------------------------------ Sources

  void
  SourceParameters::declare(ParameterHandler &prm)
  {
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
  SourceParameters::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Sources");
    prm.enter_subsection("Point force");
    enabled               = prm.get_bool("Enable");
    x                     = prm.get_double("x");
    y                     = prm.get_double("y");
    source.fx             = prm.get_double("Fx");
    source.fy             = prm.get_double("Fy");
    source.peak_frequency = prm.get_double("Peak frequency");
    source.delay          = prm.get_double("Delay");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  // --------------------------------------------------------------------- Time

  void
  TimeSection::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Time");
    prm.declare_entry(
      "End time",
      "1",
      Patterns::Anything(),
      "Simulated time [s], an expression that may use the constants of the "
      "initial-stress model and cs, cp of the material (e.g. `50*R0/cs').");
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
  }

  TimeParameters
  TimeSection::parse(ParameterHandler &prm, const Constants &constants)
  {
    TimeParameters t;
    prm.enter_subsection("Time");
    t.end_time =
      evaluate_expression("Time/End time", prm.get("End time"), constants);
    require(t.end_time >= 0,
            "Time/End time = " + format_number(t.end_time) +
              " s: must be >= 0.");
    t.cfl_number     = prm.get_double("CFL number");
    t.user_time_step = prm.get_double("Time step");
    t.max_steps      = prm.get_integer("Maximum number of steps");
    prm.leave_subsection();
    return t;
  }

  // ------------------------------------------------------------ Checkpoint

  void
  CheckpointParameters::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Checkpoint");
    prm.declare_entry(
      "Interval",
      "0",
      Patterns::Anything(),
      "Simulated time between checkpoints [s], an expression that may use the "
      "constants of the initial-stress model and cs, cp (e.g. `10*R0/cs'); 0: "
      "none. A checkpoint is the HDF5 file <Output/Directory>/checkpoints/"
      "checkpoint-<step>.h5 with every part's state; `fracas FILE.prm "
      "--restart CHECKPOINT' continues the run from it, bit for bit as if it "
      "had not stopped (same rank count).");
    prm.declare_entry("Wall time interval",
                      "0",
                      Patterns::Double(0),
                      "Wall-clock time between checkpoints [s] (rank 0's "
                      "clock, checked every 16 steps); 0: none.");
    prm.declare_entry("On signal",
                      "true",
                      Patterns::Bool(),
                      "Write a checkpoint when SIGTERM or SIGINT stops the "
                      "run (a batch scheduler's warning before its time "
                      "limit).");
    prm.declare_entry("Keep",
                      "2",
                      Patterns::Integer(1, 1000),
                      "How many of the newest checkpoints are kept [-].");
    prm.leave_subsection();
  }

  void
  CheckpointParameters::parse(ParameterHandler &prm, const Constants &constants)
  {
    prm.enter_subsection("Checkpoint");
    interval = evaluate_expression("Checkpoint/Interval",
                                   prm.get("Interval"),
                                   constants);
    require(interval >= 0,
            "Checkpoint/Interval = " + format_number(interval) +
              " s: must be >= 0.");
    wall_interval = prm.get_double("Wall time interval");
    on_signal     = prm.get_bool("On signal");
    keep          = prm.get_integer("Keep");
    prm.leave_subsection();
  }

  // ------------------------------------------------------- Initial conditions

  InitialConditions::InitialConditions()
    : displacement(2)
    , velocity(2)
  {}

  void
  InitialConditions::declare(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial conditions");
    for (const char *name : {"Displacement", "Velocity"})
      {
        prm.enter_subsection(name);
        Functions::ParsedFunction<2>::declare_parameters(prm, 2);
        prm.leave_subsection();
      }
    prm.leave_subsection();
  }

  namespace
  {
    /// Reads a ParsedFunction in subsection @p name; a bad expression names
    /// the parameter.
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
  InitialConditions::parse(ParameterHandler &prm)
  {
    prm.enter_subsection("Initial conditions");
    parse_function(prm, "Displacement", displacement);
    parse_function(prm, "Velocity", velocity);
    prm.leave_subsection();
  }

  void
  InitialConditions::apply(const OfflineData   &data,
                           std::vector<double> &u,
                           std::vector<double> &v) const
  {
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      for (unsigned int i = 0; i < nodes_per_cell; ++i)
        {
          const Point<2> x(data.cells.coordinates[6 * c + 2 * i],
                           data.cells.coordinates[6 * c + 2 * i + 1]);
          for (unsigned int d = 0; d < 2; ++d)
            {
              u[6 * c + 2 * i + d] = displacement.value(x, d);
              v[6 * c + 2 * i + d] = velocity.value(x, d);
            }
        }
  }
} // namespace fracas::core
