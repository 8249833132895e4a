// sigma0 as muparser expressions of the position.

#include <deal.II/base/function_parser.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/utilities.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/initial_stress/model.h>

#include <iomanip>

namespace fracas::initial_stress
{
  /**
   * sigma0 (xx, yy, xy) as three expressions of x, y [m] with the scene's
   * constants (Scene/Constants, cs, cp): a stress that varies along the fault
   * or away from it. Where it is not divergence free, the body force -div
   * sigma0 that holds it is implied (doc/model.md 2.6).
   */
  class Function : public Model
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const char *component : {"sigma_xx", "sigma_yy", "sigma_xy"})
        prm.declare_entry(component,
                          "0",
                          dealii::Patterns::Anything(),
                          std::string(component) +
                            "0(x, y) [Pa], tension positive: a muparser "
                            "expression of x, y [m], cs, cp and the "
                            "Scene/Constants.");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      const char *keys[3] = {"sigma_xx", "sigma_yy", "sigma_xy"};
      for (unsigned int k = 0; k < 3; ++k)
        {
          expressions[k] = prm.get(keys[k]);
          components[k] =
            parse_expression(parameter(keys[k]), expressions[k], constants);
        }
    }

    std::array<double, 3>
    stress(const double x, const double y) const override
    {
      const dealii::Point<2> p(x, y);
      return {{components[0]->value(p),
               components[1]->value(p),
               components[2]->value(p)}};
    }

    void
    print(std::ostream &out) const override
    {
      Model::print(out);
      out << "Initial stress function: sigma_xx0 = " << expressions[0]
          << ", sigma_yy0 = " << expressions[1]
          << ", sigma_xy0 = " << expressions[2] << " [Pa]\n";
    }

  private:
    std::array<std::string, 3>                                expressions;
    std::array<std::unique_ptr<dealii::FunctionParser<2>>, 3> components;
  };

  FRACAS_REGISTER_INITIAL_STRESS(
    Function,
    "function",
    "sigma0 as muparser expressions of x, y [m] (sigma_xx, sigma_yy, sigma_xy "
    "[Pa]) with cs, cp and the Scene/Constants; evaluated once at every "
    "interface point and edge point that needs it.")
} // namespace fracas::initial_stress
