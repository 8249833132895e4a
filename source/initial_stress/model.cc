// The initial-stress section: the model chosen by name, and what every
// model prints.

#include <deal.II/base/parameter_handler.h>

#include <fracas/initial_stress/model.h>

#include <cmath>
#include <iomanip>

namespace fracas::initial_stress
{
  void
  declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Initial stress");
    prm.declare_entry(
      "Model",
      "uniform",
      dealii::Patterns::Selection(Registry::names()),
      "The initial stress sigma0 (the solution is the change from it):" +
        Registry::documentation());
    Registry::declare_parameters(prm);
    prm.leave_subsection();
  }

  std::unique_ptr<Model>
  parse_parameters(dealii::ParameterHandler &prm,
                   const core::Material     &material,
                   const Constants          &constants)
  {
    prm.enter_subsection("Initial stress");
    auto result = Registry::create_parsed(prm,
                                          prm.get("Model"),
                                          "Initial stress/",
                                          "Initial stress/Model",
                                          constants);
    prm.leave_subsection();
    result->initialize(material);
    return result;
  }

  core::InitialStressField
  Model::field() const
  {
    if (uniform())
      return core::InitialStressField(stress(0, 0));
    return core::InitialStressField(
      [this](const double x, const double y) { return stress(x, y); },
      stress(0, 0));
  }

  void
  Model::print(std::ostream &out) const
  {
    const auto   s      = stress(0, 0);
    const double center = 0.5 * (s[0] + s[1]);
    const double radius = std::hypot(0.5 * (s[0] - s[1]), s[2]);
    out << std::setprecision(6) << "Initial stress"
        << (uniform() ? "" : " at (0, 0) m") << ": sigma_xx0 = " << s[0] / 1e6
        << " MPa, sigma_yy0 = " << s[1] / 1e6
        << " MPa, sigma_xy0 = " << s[2] / 1e6
        << " MPa; principal sigma_1 = " << (center - radius) / 1e6
        << " MPa, sigma_2 = " << (center + radius) / 1e6 << " MPa\n";
  }
} // namespace fracas::initial_stress
