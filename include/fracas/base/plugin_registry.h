#ifndef fracas_base_plugin_registry_h
#define fracas_base_plugin_registry_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/base/plugin.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace fracas
{
  /**
   * The plugins of one area (postprocessor, interface law, friction law, ...),
   * each registered at static-initialisation time with a name and a
   * description. A .prm selects them by name; --print-parameters shows the
   * descriptions. Every plugin class derives from Plugin and has a static
   * declare_parameters(prm), called inside a subsection named after the
   * plugin, and a default constructor.
   */
  template <typename Interface>
  class PluginRegistry
  {
  public:
    using Declarer = std::function<void(dealii::ParameterHandler &)>;
    using Factory  = std::function<std::unique_ptr<Interface>()>;

    struct Entry
    {
      std::string name;
      std::string description;
      Declarer    declare_parameters;
      Factory     create;
    };

    static bool
    register_plugin(const std::string &name,
                    const std::string &description,
                    const Declarer    &declare,
                    const Factory     &create)
    {
      entries_().push_back(Entry{name, description, declare, create});
      return true;
    }

    /// Names joined by '|', for Patterns::Selection and
    /// Patterns::MultipleSelection.
    static std::string
    names()
    {
      std::string result;
      for (const Entry &e : entries_())
        result += (result.empty() ? "" : "|") + e.name;
      return result;
    }

    /// "`name': description" for every plugin, for a parameter's help text.
    static std::string
    documentation()
    {
      std::string result;
      for (const Entry &e : entries_())
        result += "\n`" + e.name + "': " + e.description;
      return result;
    }

    /// Declares each plugin's own parameters in a subsection of its name.
    static void
    declare_parameters(dealii::ParameterHandler &prm)
    {
      for (const Entry &e : entries_())
        {
          prm.enter_subsection(e.name);
          if (e.declare_parameters)
            e.declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    static std::unique_ptr<Interface>
    create(const std::string &name, const std::string &parameter_name)
    {
      for (const Entry &e : entries_())
        if (e.name == name)
          return e.create();
      throw InputError(parameter_name + ": no plugin named <" + name +
                       ">; known: " + names());
    }

    /**
     * Creates the plugin @p name (the value of the selecting parameter @p
     * selector, for the message if there is none of that name), gives it
     * the @p constants, and has it read its subsection @p name of the
     * section that @p prm is in, whose path is @p section ("Interfaces/").
     */
    static std::unique_ptr<Interface>
    create_parsed(dealii::ParameterHandler &prm,
                  const std::string        &name,
                  const std::string        &section,
                  const std::string        &selector,
                  const Constants          &constants)
    {
      std::unique_ptr<Interface> plugin = create(name, selector);
      plugin->set_context(constants, section + name + "/");
      prm.enter_subsection(name);
      plugin->parse_parameters(prm);
      prm.leave_subsection();
      return plugin;
    }

  private:
    static std::vector<Entry> &
    entries_()
    {
      static std::vector<Entry> list;
      return list;
    }
  };
} // namespace fracas

/// Registers Class (with static declare_parameters) in the registry of
/// Interface.
#define FRACAS_REGISTER_PLUGIN(Interface, Class, name, description) \
  namespace                                                         \
  {                                                                 \
    [[maybe_unused]] const bool fracas_registered_##Class =         \
      ::fracas::PluginRegistry<Interface>::register_plugin(         \
        name,                                                       \
        description,                                                \
        &Class::declare_parameters,                                 \
        []() { return std::unique_ptr<Interface>(new Class()); });  \
  }

#endif
