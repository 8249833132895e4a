// The main fault: linear slip-weakening friction with FDEM elastic loading
// (doc/model.md, section 3); its nucleation models are in nucleation.cc.

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/interfaces/nucleation.h>
#include <fracas/interfaces/point_law.h>
#include <fracas/laws/fault_point.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace fracas::interfaces
{
  namespace Patterns = dealii::Patterns;

  /**
   * Linear slip weakening on the total normal traction, no cohesion, FDEM
   * elastic loading springs k = factor E / h before slip, zero traction when
   * open, penalty contact (laws::fault_point_traction at every point).
   * f_s, f_d, D_c are functions of (x, y); the nucleation modifies tau0, f_s.
   * Per point: the parameters (written once), the return-mapping state and
   * the output values (every step), the rupture times (once), and with
   * energy accounting the frictional work and heat and two kinematic
   * integrals for checks.
   */
  class SlipWeakeningFault : public PointLaw<SlipWeakeningFault, FaultLaw>
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Static friction",
        "0.677",
        Patterns::Anything(),
        "f_s(x, y) [-], a muparser expression (x, y in m; the constant R0 "
        "is R_0 [m] of the depth model).");
      prm.declare_entry("Dynamic friction",
                        "0.525",
                        Patterns::Anything(),
                        "f_d(x, y) [-], a muparser expression.");
      prm.declare_entry("Critical slip distance",
                        "0.4",
                        Patterns::Anything(),
                        "D_c(x, y) [m], a muparser expression (> 0).");
      prm.declare_entry(
        "Traction",
        "split nodes",
        Patterns::Selection("elastic loading|split nodes"),
        "How the fault's traction is found: `elastic loading' (FDEM: stiff springs "
        "k = factor E / h before slip, a penalty contact; any point placement) or "
        "`split nodes' (traction at split nodes, as SEM2DPACK and FD rupture codes: "
        "one point per fault vertex, the node copies of each side tied together, and the "
        "traction that keeps the pair stuck and closed over the next step, capped by the "
        "strength; no spring compliance and no time-step limit; Point placement does not "
        "apply; the fault's cells are kept on one rank).");
      prm.declare_entry(
        "Elastic loading factor",
        "100",
        Patterns::Double(1e-3, 1e8),
        "k h / E of the elastic-loading springs before slip, normal and shear [-].");
      prm.declare_entry(
        "Slip rate threshold",
        "1e-3",
        Patterns::Double(0),
        "Slip rate that marks the rupture time t_slip_rate [m/s].");
      prm.enter_subsection("Nucleation");
      prm.declare_entry("Model",
                        "none",
                        Patterns::Selection(NucleationRegistry::names()),
                        "How the rupture starts:" +
                          NucleationRegistry::documentation());
      NucleationRegistry::declare_parameters(prm);
      prm.leave_subsection();
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      for (const auto &[name, target] :
           {std::pair<const char *, std::string *>{"Static friction",
                                                   &fs_expression},
            {"Dynamic friction", &fd_expression},
            {"Critical slip distance", &dc_expression}})
        {
          *target = prm.get(name);
          (void)parse_expression(parameter(name), *target, constants);
        }
      split          = prm.get("Traction") == "split nodes";
      loading_factor = prm.get_double("Elastic loading factor");
      threshold      = prm.get_double("Slip rate threshold");
      prm.enter_subsection("Nucleation");
      nucleation =
        NucleationRegistry::create_parsed(prm,
                                          prm.get("Model"),
                                          parameter("Nucleation/"),
                                          parameter("Nucleation/Model"),
                                          constants);
      prm.leave_subsection();
    }

    std::size_t
    streamed_bytes() const override
    {
      // Per interface: cells, nodes, normal; per point: geometry (weight),
      // 5 parameters, the state, the frame's 4 tractions, 7 outputs.
      const std::size_t n_interfaces = setup.batch.size();
      return n_interfaces * (8 + 4 + 2 * 8) +
             points->n() *
               (8 + 5 * 8 + sizeof(laws::FaultPointState) + 4 * 8 + 2 * 7 * 8);
    }

    void
    declare_law_fields(FieldSet &set) const
    {
      for (const Field f : {Field::slip,
                            Field::slip_rate,
                            Field::slip_path,
                            Field::peak_strength,
                            Field::time_peak_strength,
                            Field::time_slip_rate})
        set.add(f);
      for (const Field f : {Field::frictional_work,
                            Field::heat,
                            Field::normal_slip_integral,
                            Field::normal_weakening_integral})
        set.add_with_accounting(f);
    }

    // The point-law contract (see PointLaw).
    void
    initialize_points()
    {
      const std::size_t n    = points->n();
      const auto fs_function = parse_expression(parameter("Static friction"),
                                                fs_expression,
                                                constants);
      const auto fd_function = parse_expression(parameter("Dynamic friction"),
                                                fd_expression,
                                                constants);
      const auto dc_function =
        parse_expression(parameter("Critical slip distance"),
                         dc_expression,
                         constants);
      const auto &fs = *fs_function, &fd = *fd_function, &dc = *dc_function;
      for (auto *v : {&friction_s,
                      &friction_d,
                      &critical_slip,
                      &stiffness,
                      &previous_slip,
                      &slip,
                      &slip_rate,
                      &slip_path,
                      &peak_strength})
        v->assign(n, 0.0);
      time_peak.assign(n, std::numeric_limits<double>::quiet_NaN());
      time_rate.assign(n, std::numeric_limits<double>::quiet_NaN());
      states.assign(n, laws::FaultPointState());
      split_states.assign(split ? n : 0, laws::SplitNodeState());
      const core::Interfaces &in     = setup.data->interfaces;
      const double            youngs = setup.material.youngs_modulus();
      for (std::size_t p = 0; p < n; ++p)
        {
          if (!split)
            stiffness[p] =
              loading_factor * youngs /
              in.size[setup.batch.begin + p / points->n_per_interface];
          // A Gauss point samples the parameters; a vertex point stands for
          // the stretch of fault around it and takes their average over it
          // (so a patch edge between two vertices is not moved to one of
          // them): 8 samples along the tangent.
          const unsigned int n_samples = points->at_vertices ? 8 : 1;
          const double       tx = points->ny[p], ty = -points->nx[p];
          double             sum[4] = {0, 0, 0, 0};
          for (unsigned int k = 0; k < n_samples; ++k)
            {
              const double offset =
                points->at_vertices ?
                  ((k + 0.5) / n_samples - 0.5) * points->weight[p] :
                  0.0;
              const dealii::Point<2> x(points->x[p] + offset * tx,
                                       points->y[p] + offset * ty);
              double f_s = fs.value(x), f_d = fd.value(x), tau = frame.tau0[p];
              const double d_c = dc.value(x);
              if (!(d_c > 0))
                throw InputError(parameter("Critical slip distance") +
                                 ": must be > 0, is " + format_number(d_c) +
                                 " m at x = " + format_number(x[0]) + " m.");
              nucleation->apply(x[0], frame.sigma_n0[p], tau, f_s, f_d);
              sum[0] += f_s;
              sum[1] += f_d;
              sum[2] += d_c;
              sum[3] += tau;
            }
          friction_s[p]    = sum[0] / n_samples;
          friction_d[p]    = sum[1] / n_samples;
          critical_slip[p] = sum[2] / n_samples;
          frame.tau0[p]    = sum[3] / n_samples;
          peak_strength[p] = friction_s[p] * std::max(0.0, -frame.sigma_n0[p]);
        }
      add_field(Field::slip, &slip);
      add_field(Field::slip_rate, &slip_rate);
      add_field(Field::slip_path, &slip_path);
      add_field(Field::peak_strength, &peak_strength);
      add_field(Field::time_peak_strength, &time_peak);
      add_field(Field::time_slip_rate, &time_rate);
    }

    std::array<double, 2>
    initial_stiffness(const std::size_t p) const
    {
      // Split nodes: no spring (the pairs stuck together only add mass).
      return split ? std::array<double, 2>{{0.0, 0.0}} :
                     std::array<double, 2>{{stiffness[p], stiffness[p]}};
    }

    bool
    split_nodes() const override
    {
      return split;
    }

    template <bool energy>
    PointTraction
    split_point(const std::size_t p,
                const double      trial_normal,
                const double      trial_shear,
                const double,
                const double           tangential_jump,
                energy::WorkIncrement &work)
    {
      const laws::SlipWeakening friction{friction_s[p],
                                         friction_d[p],
                                         critical_slip[p]};
      const laws::FaultTraction t = laws::split_node_traction(
        friction, trial_normal, trial_shear, tangential_jump, split_states[p]);
      // The output's slip is the whole tangential jump (no spring).
      states[p].plastic_slip = tangential_jump;
      states[p].slip_path    = split_states[p].slip_path;
      if constexpr (energy)
        account(p, t, work);
      record(p, t);
      return {t.normal, t.shear};
    }

    void
    serialize_law_state(base::StateArchive &archive)
    {
      archive.io("previous_time", previous_time);
      archive.io("current_time", current_time);
      archive.io("rate_dt", rate_dt);
      archive.io_fixed("states", states);
      archive.io_fixed("split_states", split_states);
      for (auto &[name, values] : std::initializer_list<
             std::pair<const char *, std::vector<double> *>>{
             {"peak_strength", &peak_strength},
             {"slip", &slip},
             {"slip_rate", &slip_rate},
             {"slip_path", &slip_path},
             {"previous_slip", &previous_slip},
             {"time_peak", &time_peak},
             {"time_rate", &time_rate}})
        archive.io_fixed(name, *values);
    }

    void
    begin_step(const double time)
    {
      rate_dt       = time - previous_time;
      current_time  = time;
      previous_time = time;
    }

    template <bool energy>
    PointTraction
    point(const std::size_t p,
          const std::size_t,
          const double           opening,
          const double           tangential_jump,
          energy::WorkIncrement &work)
    {
      const laws::SlipWeakening friction{friction_s[p],
                                         friction_d[p],
                                         critical_slip[p]};
      const laws::FaultTraction t =
        laws::fault_point_traction(friction,
                                   stiffness[p],
                                   stiffness[p],
                                   frame.sigma_n0[p],
                                   frame.tau0[p],
                                   opening,
                                   tangential_jump,
                                   states[p]);
      if constexpr (energy)
        account(p, t, work);
      record(p, t);
      return {t.normal, t.shear};
    }

  private:
    /// The frictional work, the heat f_d |sigma_n| ds and the kinematic
    /// integrals int |sigma_n| ds and int |sigma_n| min(s, D_c) ds over the
    /// slip path (trapezoidal) of this evaluation, before record() updates
    /// the point's values.
    void
    account(const std::size_t          p,
            const laws::FaultTraction &t,
            energy::WorkIncrement     &work) const
    {
      const double path      = states[p].slip_path;
      const double increment = path - slip_path[p];
      if (!(increment > 0))
        return;
      const double a = std::abs(frame.normal[p]), b = std::abs(t.normal);
      const double dc = critical_slip[p];
      work.friction =
        0.5 * (std::abs(frame.shear[p]) + std::abs(t.shear)) * increment;
      work.heat        = 0.5 * friction_d[p] * (a + b) * increment;
      work.normal_slip = 0.5 * (a + b) * increment;
      work.normal_weakening =
        0.5 * (a * std::min(slip_path[p], dc) + b * std::min(path, dc)) *
        increment;
    }

    /// Output values and rupture times of point p after an evaluation.
    void
    record(const std::size_t p, const laws::FaultTraction &t)
    {
      const double previous_shear = frame.shear[p];
      slip_path[p]                = states[p].slip_path;
      slip[p]                     = states[p].plastic_slip;
      if (rate_dt > 0)
        slip_rate[p] = (states[p].plastic_slip - previous_slip[p]) / rate_dt;
      previous_slip[p] = states[p].plastic_slip;
      // First slide: the shear traction reached the strength. As the
      // reference does, interpolate linearly between the last shear traction
      // below it and the uncapped trial traction of this step.
      if (std::isnan(time_peak[p]) && t.sliding)
        {
          const double previous = std::abs(previous_shear);
          const double fraction =
            std::abs(t.trial) > previous ?
              (std::abs(t.shear) - previous) / (std::abs(t.trial) - previous) :
              1.0;
          time_peak[p] =
            rate_dt > 0 ?
              current_time - rate_dt * (1 - std::clamp(fraction, 0.0, 1.0)) :
              current_time;
        }
      if (std::isnan(time_rate[p]) && std::abs(slip_rate[p]) > threshold)
        time_rate[p] = current_time;
    }

    std::string                 fs_expression, fd_expression, dc_expression;
    bool                        split          = false;
    double                      loading_factor = 100, threshold = 1e-3;
    std::unique_ptr<Nucleation> nucleation;
    // Per point, written once:
    std::vector<double> friction_s, friction_d, critical_slip, stiffness,
      peak_strength;
    // Per point, every step:
    std::vector<laws::FaultPointState> states;
    std::vector<laws::SplitNodeState>  split_states; ///< with split nodes
    std::vector<double> slip, slip_rate, slip_path, previous_slip;
    // Per point, once (NaN until reached):
    std::vector<double> time_peak, time_rate;
    double              previous_time = 0, current_time = 0, rate_dt = 0;
  };

  FRACAS_REGISTER_FAULT_LAW(
    SlipWeakeningFault,
    "slip weakening",
    "Linear slip-weakening friction f_s -> f_d over D_c on the total normal traction, "
    "no cohesion, FDEM elastic-loading springs before slip, open faces free, "
    "penalty contact; f_s, f_d, D_c functions of x, y; a nucleation model.")
} // namespace fracas::interfaces
