#ifndef fracas_base_plugin_h
#define fracas_base_plugin_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/parameters.h>

#include <string>

namespace fracas
{
  /**
   * The base of every plugin (interface law, nucleation model, initial
   * stress model, postprocessor): its registry (base/plugin_registry.h)
   * creates it, gives it its context, the scene's named constants and the
   * path of its parameter subsection, and has it read its parameters inside
   * that subsection (PluginRegistry::create_parsed).
   */
  class Plugin
  {
  public:
    virtual ~Plugin() = default;

    /// The named constants the expressions may use (R0, Dc, ... [SI]) and
    /// the path of the plugin's subsection ("Interfaces/cohesive/").
    void
    set_context(const Constants &named_constants, const std::string &path)
    {
      constants      = named_constants;
      parameter_path = path;
    }

    /// Reads the parameters; prm is inside this plugin's subsection.
    virtual void
    parse_parameters(dealii::ParameterHandler &prm)
    {
      (void)prm;
    }

  protected:
    /// The full name of one of this plugin's parameters, for a message
    /// that names it: parameter("Length") = "Interfaces/.../Length".
    std::string
    parameter(const std::string &key) const
    {
      return parameter_path + key;
    }

    Constants   constants;
    std::string parameter_path;
  };
} // namespace fracas

#endif
