#ifndef fracas_initial_stress_model_h
#define fracas_initial_stress_model_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/plugin_registry.h>
#include <fracas/core/initial_stress_field.h>
#include <fracas/core/material.h>

#include <array>
#include <map>
#include <memory>
#include <ostream>
#include <string>

namespace fracas::initial_stress
{
  /**
   * The initial stress sigma0, uniform or a function of the position: the
   * solution is the change from it (initial strain zero). The laws that need
   * total tractions add sigma0 . n at their points (core::InitialStressField).
   */
  class Model : public Plugin
  {
  public:
    /// Called once with the medium; may derive quantities from it.
    virtual void
    initialize(const core::Material &material)
    {
      (void)material;
    }

    /// sigma0 (xx, yy, xy) [Pa] at (x, y) [m], tension positive.
    virtual std::array<double, 3>
    stress(double x, double y) const = 0;

    /// True if stress() is the same everywhere.
    virtual bool
    uniform() const
    {
      return false;
    }

    /// sigma0 as the parts read it (this model must outlive it).
    core::InitialStressField
    field() const;

    /// R_0 of the model [m] if it defines one, else 0 (for Mesh/Length unit =
    /// R_0).
    virtual double
    process_zone_size() const
    {
      return 0;
    }

    /// Named constants for the .prm's expressions (R0, Dc, Lc, ... [SI]);
    /// none by default.
    virtual std::map<std::string, double>
    scene_constants() const
    {
      return {};
    }

    /// Prints sigma0 and what the model derives from it.
    virtual void
    print(std::ostream &out) const;
  };

  using Registry = PluginRegistry<Model>;

  /// Declares the Initial stress section (Model and each model's
  /// subsection).
  void
  declare_parameters(dealii::ParameterHandler &prm);

  /// Reads the Initial stress section: the chosen model, parsed (its
  /// expressions see @p constants) and initialized with the medium.
  std::unique_ptr<Model>
  parse_parameters(dealii::ParameterHandler &prm,
                   const core::Material     &material,
                   const Constants          &constants);
} // namespace fracas::initial_stress

#define FRACAS_REGISTER_INITIAL_STRESS(Class, name, description) \
  FRACAS_REGISTER_PLUGIN(::fracas::initial_stress::Model,        \
                         Class,                                  \
                         name,                                   \
                         description)

#endif
