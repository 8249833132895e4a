// The main fault: linear slip-weakening friction with FDEM elastic loading
// (MODEL.md section 3), and the nucleation plugins.

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/core/edge_quadrature.h>
#include <fracas/interfaces/fault_law.h>
#include <fracas/interfaces/springs.h>
#include <fracas/laws/fault_point.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

namespace fracas::interfaces
{
  namespace Patterns = dealii::Patterns;

  // ---------------------------------------------------------------- nucleation

  class NoNucleation : public Nucleation
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {}

    void
    apply(double, double, double &, double &, double) const override
    {}
  };

  /// TPV3: a higher initial shear traction on a patch |x| <= half-length.
  class Overstress : public Nucleation
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Half-length",
                        "1500",
                        Patterns::Double(0),
                        "The patch is |x| <= this [m].");
      prm.declare_entry(
        "Shear traction",
        "81.6e6",
        Patterns::Double(0),
        "Initial shear traction inside the patch, in the direction of tau0 [Pa].");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      half_length = prm.get_double("Half-length");
      traction    = prm.get_double("Shear traction");
    }

    void
    apply(const double x, double, double &tau0, double &, double) const override
    {
      if (std::abs(x) <= half_length * (1 + 1e-12))
        tau0 = (tau0 < 0 ? -traction : traction);
    }

  private:
    double half_length = 1500, traction = 81.6e6;
  };

  /**
   * The paper's patch |x| <= L_c / 2 whose static friction is just below
   * tau0 / (-sigma_n): a step, or (smooth) with Gaussian flanks beyond the edges,
   * which avoids wing cracks at the patch edges for large S.
   */
  class WeakPatch : public Nucleation
  {
  public:
    explicit WeakPatch(const bool smooth = false)
      : smooth(smooth)
    {}

    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "Length",
        "1612",
        Patterns::Double(0),
        "L_c [m]; the depth model prints the Palmer & Rice value "
        "L_c = (1+nu)/pi (tau_p - tau_r) mu D_c / (tau0 - tau_r)^2.");
      prm.declare_entry(
        "Friction ratio",
        "0.999",
        Patterns::Double(0, 1),
        "f_s inside = ratio * tau0 / (-sigma_n) [-] (the smooth version: at the centre).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      length = prm.get_double("Length");
      ratio  = prm.get_double("Friction ratio");
    }

    void
    apply(const double x,
          const double sigma_n,
          double      &tau0,
          double      &static_friction,
          const double dynamic_friction) const override
    {
      const double inside =
        std::max(dynamic_friction,
                 ratio * std::abs(tau0) / std::max(-sigma_n, 1e-300));
      if (!smooth)
        {
          if (std::abs(x) <= 0.5 * length)
            static_friction = inside;
          return;
        }
      // The patch with Gaussian flanks: f_s inside |x| <= L_c / 2, rising
      // as exp(-(d / w)^2), d the distance beyond the edge, w = L_c / 10,
      // so the strength has no jump (and no kink) at the patch edges.
      const double width    = 0.1 * length;
      const double distance = std::max(0.0, std::abs(x) - 0.5 * length);
      const double weight   = std::exp(-(distance * distance) / (width * width));
      static_friction       = static_friction - (static_friction - inside) * weight;
    }

  protected:
    bool   smooth = false;
    double length = 1612, ratio = 0.999;
  };

  class SmoothWeakPatch : public WeakPatch
  {
  public:
    SmoothWeakPatch()
      : WeakPatch(true)
    {}
  };

  FRACAS_REGISTER_PLUGIN(Nucleation, NoNucleation, "none", "No nucleation.")
  FRACAS_REGISTER_PLUGIN(
    Nucleation,
    Overstress,
    "overstress",
    "TPV3: the initial shear traction is raised on |x| <= Half-length.")
  FRACAS_REGISTER_PLUGIN(
    Nucleation,
    WeakPatch,
    "weak patch",
    "The paper's patch |x| <= L_c/2 with f_s just below tau0 / (-sigma_n) (a step).")
  FRACAS_REGISTER_PLUGIN(
    Nucleation,
    SmoothWeakPatch,
    "smooth weak patch",
    "The weak patch with Gaussian flanks (f_s rises as exp(-(d/w)^2) beyond |x| = L_c/2, "
    "w = L_c/10): no strength jump, so no wing cracks at the patch edges for large S.")

  // -------------------------------------------------------------- fault law

  /**
   * Linear slip weakening on the total normal traction, no cohesion, FDEM
   * elastic loading springs k = factor E / h before slip, zero traction when
   * open, penalty contact (laws::fault_point_traction at every point).
   * f_s, f_d, D_c are functions of (x, y); the nucleation modifies tau0, f_s.
   */
  class SlipWeakeningFault : public FaultLaw
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("Static friction",
                        "0.677",
                        Patterns::Anything(),
                        "f_s(x, y) [-], a muparser expression.");
      prm.declare_entry("Dynamic friction",
                        "0.525",
                        Patterns::Anything(),
                        "f_d(x, y) [-], a muparser expression.");
      prm.declare_entry("Critical slip distance",
                        "0.4",
                        Patterns::Anything(),
                        "D_c(x, y) [m], a muparser expression (> 0).");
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
      const std::string path = "Interfaces/slip weakening/";
      for (const auto &[name, target] :
           {std::pair<const char *, std::string *>{"Static friction",
                                                   &fs_expression},
            {"Dynamic friction", &fd_expression},
            {"Critical slip distance", &dc_expression}})
        {
          *target = prm.get(name);
          try
            {
              dealii::FunctionParser<2> f;
              f.initialize("x,y", *target, {});
              (void)f.value(dealii::Point<2>());
            }
          catch (const dealii::ExceptionBase &e)
            {
              throw InputError(path + name + " = <" + *target +
                               "> does not parse: " + describe(e));
            }
        }
      loading_factor = prm.get_double("Elastic loading factor");
      threshold      = prm.get_double("Slip rate threshold");
      prm.enter_subsection("Nucleation");
      const std::string model = prm.get("Model");
      nucleation = NucleationRegistry::create(model, path + "Nucleation/Model");
      prm.enter_subsection(model);
      nucleation->parse_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }

    void
    initialize(const Setup &s) override
    {
      InterfaceLaw::initialize(s);
      quadrature = core::EdgeQuadrature(s.points_per_edge);
      dealii::FunctionParser<2> fs, fd, dc;
      fs.initialize("x,y", fs_expression, {});
      fd.initialize("x,y", fd_expression, {});
      dc.initialize("x,y", dc_expression, {});
      const core::Interfaces &in = s.data->interfaces;
      const std::size_t       n =
        std::size_t(s.batch.end - s.batch.begin) * quadrature.n;
      for (auto *v : {&friction_s,
                      &friction_d,
                      &critical_slip,
                      &sigma_n0,
                      &tau0,
                      &previous_slip})
        v->assign(n, 0.0);
      states.assign(n, laws::FaultPointState());
      previous_jump.assign(2 * n, 0.0);
      previous_force.assign(2 * n, 0.0);
      for (auto *v : {&out.x,
                      &out.weight,
                      &out.slip,
                      &out.slip_rate,
                      &out.shear,
                      &out.normal,
                      &out.peak_strength,
                      &out.dissipated,
                      &out.slip_path,
                      &out.normal_slip_integral,
                      &out.normal_weakening_integral})
        v->assign(n, 0.0);
      previous_traction.assign(2 * n, 0.0);
      out.time_peak.assign(n, std::numeric_limits<double>::quiet_NaN());
      out.time_rate.assign(n, std::numeric_limits<double>::quiet_NaN());
      out.reported.assign(n, 0);
      stiffness.resize(s.batch.end - s.batch.begin);
      const double youngs = s.material.youngs_modulus();
      for (std::uint32_t i = s.batch.begin; i < s.batch.end; ++i)
        {
          const std::size_t b = i - s.batch.begin;
          stiffness[b]        = loading_factor * youngs / in.size[i];
          const double nx = in.normal[2 * i], ny = in.normal[2 * i + 1];
          const double tx = ny,
                       ty =
                         -nx; // t = (n_y, -n_x): along +x on a fault at y = 0
          const auto   &sig    = s.initial_stress;
          const double  txn[2] = {sig[0] * nx + sig[2] * ny,
                                  sig[2] * nx + sig[1] * ny};
          const double *xm =
            &s.data->cells.coordinates[6 * std::size_t(in.cell_minus[i])];
          const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
          for (unsigned int q = 0; q < quadrature.n; ++q)
            {
              const std::size_t      p = b * quadrature.n + q;
              const dealii::Point<2> x(
                (1 - quadrature.s[q]) * xm[2 * nodes[0]] +
                  quadrature.s[q] * xm[2 * nodes[1]],
                (1 - quadrature.s[q]) * xm[2 * nodes[0] + 1] +
                  quadrature.s[q] * xm[2 * nodes[1] + 1]);
              out.x[p]         = x[0];
              out.weight[p]    = quadrature.w[q] * in.length[i];
              sigma_n0[p]      = txn[0] * nx + txn[1] * ny;
              tau0[p]          = txn[0] * tx + txn[1] * ty;
              friction_s[p]    = fs.value(x);
              friction_d[p]    = fd.value(x);
              critical_slip[p] = dc.value(x);
              if (!(critical_slip[p] > 0))
                throw InputError(
                  "Interfaces/slip weakening/Critical slip distance: must be > 0, is " +
                  format_number(critical_slip[p]) +
                  " m at x = " + format_number(x[0]) + " m.");
              nucleation->apply(
                x[0], sigma_n0[p], tau0[p], friction_s[p], friction_d[p]);
              out.peak_strength[p] =
                friction_s[p] * std::max(0.0, -sigma_n0[p]);
              out.shear[p]  = tau0[p];
              out.normal[p] = sigma_n0[p];
              out.reported[p] = in.owned[i] & 1;
            }
        }
    }

    void
    add_forces(const double *u, double *force, const double time) override
    {
      const core::Interfaces &in      = setup.data->interfaces;
      const double            rate_dt = time - previous_time;
      for (std::uint32_t i = setup.batch.begin; i < setup.batch.end; ++i)
        {
          const std::size_t b       = i - setup.batch.begin;
          const std::size_t m       = 6 * std::size_t(in.cell_minus[i]),
                            pl      = 6 * std::size_t(in.cell_plus[i]);
          const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
          const double        nx = in.normal[2 * i], ny = in.normal[2 * i + 1],
                       tx = ny, ty = -nx;
          const double ja[2] = {u[pl + 2 * nodes[2]] - u[m + 2 * nodes[0]],
                                u[pl + 2 * nodes[2] + 1] -
                                  u[m + 2 * nodes[0] + 1]};
          const double jb[2] = {u[pl + 2 * nodes[3]] - u[m + 2 * nodes[1]],
                                u[pl + 2 * nodes[3] + 1] -
                                  u[m + 2 * nodes[1] + 1]};
          for (unsigned int q = 0; q < quadrature.n; ++q)
            {
              const std::size_t p  = b * quadrature.n + q;
              const double      s  = quadrature.s[q];
              const double      jx = (1 - s) * ja[0] + s * jb[0],
                           jy      = (1 - s) * ja[1] + s * jb[1];
              const laws::SlipWeakening friction{friction_s[p],
                                                 friction_d[p],
                                                 critical_slip[p]};
              const laws::FaultTraction t =
                laws::fault_point_traction(friction,
                                           stiffness[b],
                                           stiffness[b],
                                           sigma_n0[p],
                                           tau0[p],
                                           jx * nx + jy * ny,
                                           jx * tx + jy * ty,
                                           states[p]);
              // The change of traction, on the minus side, in x, y.
              const double dn = t.normal - sigma_n0[p], dt = t.shear - tau0[p];
              const double w  = quadrature.w[q] * in.length[i];
              const double fx = w * (dn * nx + dt * tx),
                           fy = w * (dn * ny + dt * ty);
              // Work on the cells, the leapfrog energy identity:
              // -1/2 (F_n + F_n+1) . (jump_n+1 - jump_n), once over the ranks.
              // The energy dissipated at the point per unit length: the work of
              // the total traction on the jump, by the same identity.
              const double tx_total = t.normal * nx + t.shear * tx,
                           ty_total = t.normal * ny + t.shear * ty;
              if (started)
                {
                  if (in.owned[i] & 1)
                    work -= 0.5 * ((previous_force[2 * p] + fx) * (jx - previous_jump[2 * p]) +
                                   (previous_force[2 * p + 1] + fy) * (jy - previous_jump[2 * p + 1]));
                  out.dissipated[p] +=
                    0.5 * ((previous_traction[2 * p] + tx_total) * (jx - previous_jump[2 * p]) +
                           (previous_traction[2 * p + 1] + ty_total) * (jy - previous_jump[2 * p + 1]));
                }
              previous_traction[2 * p]     = tx_total;
              previous_traction[2 * p + 1] = ty_total;
              previous_force[2 * p]     = fx;
              previous_force[2 * p + 1] = fy;
              previous_jump[2 * p]      = jx;
              previous_jump[2 * p + 1]  = jy;
              force[m + 2 * nodes[0]] += (1 - s) * fx;
              force[m + 2 * nodes[0] + 1] += (1 - s) * fy;
              force[m + 2 * nodes[1]] += s * fx;
              force[m + 2 * nodes[1] + 1] += s * fy;
              force[pl + 2 * nodes[2]] -= (1 - s) * fx;
              force[pl + 2 * nodes[2] + 1] -= (1 - s) * fy;
              force[pl + 2 * nodes[3]] -= s * fx;
              force[pl + 2 * nodes[3] + 1] -= s * fy;
              record(p, t, time, rate_dt);
            }
        }
      previous_time = time;
      started       = true;
    }

    double
    stored_energy(const double *) const override
    {
      // Friction is not derived from a stored energy: the fault's forces
      // (springs included) are accounted as work, see work_on_bulk().
      return 0;
    }

    double
    work_on_bulk() const override
    {
      return work;
    }

    std::size_t
    streamed_bytes() const override
    {
      // Per interface: cells, nodes, normal, stiffness; per point: 6 inputs,
      // the state, the previous jump, force and traction, and 11 outputs.
      const std::size_t n_interfaces = setup.batch.end - setup.batch.begin;
      return n_interfaces * (8 + 4 + 3 * 8) +
             n_interfaces * quadrature.n *
               (6 * 8 + sizeof(laws::FaultPointState) + 2 * 6 * 8 + 2 * 11 * 8);
    }

    void
    add_stiffness_row_sums(const std::vector<double> &mass,
                           std::vector<double>       &row_sums) const override
    {
      // The stick stiffness: isotropic springs k (the same bound as the penalty
      // joint).
      const core::Interfaces &in = setup.data->interfaces;
      add_probed_row_sums(*setup.data,
                          setup.batch,
                          mass,
                          row_sums,
                          [&](std::uint32_t i,
                              const double *um,
                              const double *up,
                              double       *fm,
                              double       *fp) {
                            add_spring_forces(quadrature,
                                              stiffness[i - setup.batch.begin] *
                                                in.length[i],
                                              &in.nodes[4 * std::size_t(i)],
                                              um,
                                              up,
                                              fm,
                                              fp);
                          });
    }

    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double *,
                    double t[2]) const override
    {
      const std::size_t p =
        std::size_t(i - setup.batch.begin) * quadrature.n + q;
      const double nx = setup.data->interfaces.normal[2 * i],
                   ny = setup.data->interfaces.normal[2 * i + 1];
      const double dn = out.normal[p] - sigma_n0[p],
                   ds = out.shear[p] - tau0[p];
      t[0]            = dn * nx + ds * ny;
      t[1]            = dn * ny - ds * nx;
    }

    const FaultPoints &
    points() const override
    {
      return out;
    }

  private:
    /// Output values and rupture times of point p after a force evaluation at
    /// @p time.
    void
    record(const std::size_t          p,
           const laws::FaultTraction &t,
           const double               time,
           const double               rate_dt)
    {
      const double previous_shear = out.shear[p];
      // The kinematic integrals int |sigma_n| ds and int |sigma_n| min(s, D_c)
      // ds over the slip path (trapezoidal), for checks of the dissipated work.
      const double path      = states[p].slip_path;
      const double increment = path - out.slip_path[p];
      if (increment > 0)
        {
          const double dc = critical_slip[p];
          const double a = std::abs(out.normal[p]), b = std::abs(t.normal);
          out.normal_slip_integral[p] += 0.5 * (a + b) * increment;
          out.normal_weakening_integral[p] +=
            0.5 *
            (a * std::min(out.slip_path[p], dc) + b * std::min(path, dc)) *
            increment;
        }
      out.slip_path[p] = path;
      out.normal[p]    = t.normal;
      out.shear[p]                = t.shear;
      out.slip[p]                 = states[p].plastic_slip;
      if (rate_dt > 0)
        out.slip_rate[p] =
          (states[p].plastic_slip - previous_slip[p]) / rate_dt;
      previous_slip[p] = states[p].plastic_slip;
      // First slide: the shear traction reached the strength. As the
      // reference does, interpolate linearly between the last shear traction
      // below it and the uncapped trial traction of this step.
      if (std::isnan(out.time_peak[p]) && t.sliding)
        {
          const double previous = std::abs(previous_shear);
          const double fraction =
            std::abs(t.trial) > previous ?
              (std::abs(t.shear) - previous) / (std::abs(t.trial) - previous) :
              1.0;
          out.time_peak[p] =
            rate_dt > 0 ?
              time - rate_dt * (1 - std::clamp(fraction, 0.0, 1.0)) :
              time;
        }
      if (std::isnan(out.time_rate[p]) &&
          std::abs(out.slip_rate[p]) > threshold)
        out.time_rate[p] = time;
    }

    std::string                 fs_expression, fd_expression, dc_expression;
    double                      loading_factor = 100, threshold = 1e-3;
    std::unique_ptr<Nucleation> nucleation;
    core::EdgeQuadrature        quadrature;
    std::vector<double>         stiffness; ///< per interface [Pa/m]
    std::vector<double> friction_s, friction_d, critical_slip, sigma_n0, tau0,
      previous_slip;
    std::vector<laws::FaultPointState> states;
    FaultPoints                        out;
    double                             previous_time = 0;
    std::vector<double> previous_jump, previous_force,
      previous_traction; ///< 2 per point
    double                             work    = 0;
    bool                               started = false;
  };

  FRACAS_REGISTER_PLUGIN(
    FaultLaw,
    SlipWeakeningFault,
    "slip weakening",
    "Linear slip-weakening friction f_s -> f_d over D_c on the total normal traction, "
    "no cohesion, FDEM elastic-loading springs before slip, open faces free, "
    "penalty contact; f_s, f_d, D_c functions of x, y; a nucleation model.")
} // namespace fracas::interfaces
