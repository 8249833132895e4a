// The nucleation models of the slip-weakening fault (doc/model.md, section
// 3.4): each modifies the initial shear traction or the static friction
// along the fault.

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/interfaces/nucleation.h>

#include <algorithm>
#include <cmath>

namespace fracas::interfaces
{
  namespace Patterns = dealii::Patterns;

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
   * tau0 / (-sigma_n): a step, or (smooth) with Gaussian flanks beyond the
   * edges, which avoids wing cracks at the patch edges for large S.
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
        Patterns::Anything(),
        "The patch length L [m], an expression that may use the initial-stress model's "
        "constants: `Lc' the Griffith length 4 mu G / (pi (1-nu) (tau0-tau_r)^2) "
        "(e.g. `1.2*Lc'), `LcPR' the Palmer & Rice L_c = (1+nu)/pi (tau_p - tau_r) mu "
        "D_c / (tau0 - tau_r)^2, `R0'. The depth model prints both lengths.");
      prm.declare_entry(
        "Friction ratio",
        "0.999",
        Patterns::Double(0, 1),
        "f_s inside = ratio * tau0 / (-sigma_n) [-] (the smooth version: at the centre).");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      length =
        evaluate_expression(parameter("Length"), prm.get("Length"), constants);
      require(length > 0,
              parameter("Length") + " = " + format_number(length) +
                " m: must be > 0.");
      ratio = prm.get_double("Friction ratio");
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
      const double weight = std::exp(-(distance * distance) / (width * width));
      static_friction = static_friction - (static_friction - inside) * weight;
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
} // namespace fracas::interfaces
