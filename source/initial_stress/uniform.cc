// The uniform initial stress: a given tensor.

#include <deal.II/base/parameter_handler.h>

#include <fracas/initial_stress/model.h>


namespace fracas::initial_stress
{
  /// A given uniform tensor.
  class Uniform : public Model
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("sigma_xx",
                        "0",
                        dealii::Patterns::Double(),
                        "sigma_xx0 [Pa], tension positive.");
      prm.declare_entry("sigma_yy",
                        "0",
                        dealii::Patterns::Double(),
                        "sigma_yy0 [Pa], tension positive.");
      prm.declare_entry("sigma_xy",
                        "0",
                        dealii::Patterns::Double(),
                        "sigma_xy0 [Pa].");
    }

    void
    parse_parameters(dealii::ParameterHandler &prm) override
    {
      sigma = {{prm.get_double("sigma_xx"),
                prm.get_double("sigma_yy"),
                prm.get_double("sigma_xy")}};
    }

    bool
    uniform() const override
    {
      return true;
    }

    std::array<double, 3>
    stress(double, double) const override
    {
      return sigma;
    }

  private:
    std::array<double, 3> sigma = {{0, 0, 0}};
  };

  FRACAS_REGISTER_INITIAL_STRESS(Uniform,
                                 "uniform",
                                 "A uniform sigma0 given by its components.")
} // namespace fracas::initial_stress
