#include <deal.II/base/utilities.h>

#include <fracas/base/input_error.h>
#include <fracas/base/scene_constants.h>

#include <iomanip>

namespace fracas::base
{
  void
  SceneConstants::declare_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    prm.declare_entry(
      "Constants",
      "",
      dealii::Patterns::Anything(),
      "Named constants for every expression of the .prm, `name = value, "
      "...' [SI]: each value a number or an expression of cs, cp and the "
      "constants before it. The initial-stress expressions see these (and "
      "cs, cp); every other section also sees what the initial-stress model "
      "derives (the depth model's R0, Dc, Lc, LcPR, fs, fd, CIIp, Dcoff).");
    prm.leave_subsection();
  }

  void
  SceneConstants::parse_parameters(dealii::ParameterHandler &prm)
  {
    prm.enter_subsection("Scene");
    const std::string text = prm.get("Constants");
    prm.leave_subsection();
    const std::string key = "Scene/Constants";
    for (const std::string &pair :
         dealii::Utilities::split_string_list(text, ','))
      {
        const auto nv = dealii::Utilities::split_string_list(pair, '=');
        require(nv.size() == 2 && !nv[0].empty(),
                key + ": <" + pair + "> is not `name = value'.");
        add({{nv[0], evaluate_expression(key, nv[1], values)}}, key);
      }
  }

  void
  SceneConstants::add(const Constants &more, const std::string &source)
  {
    for (const auto &[name, value] : more)
      {
        const auto known = source_of.find(name);
        require(known == source_of.end(),
                source + ": the constant `" + name +
                  "' is already defined by " +
                  (known == source_of.end() ? "" : known->second) + ".");
        values[name]    = value;
        source_of[name] = source;
      }
  }

  void
  SceneConstants::print(std::ostream &out) const
  {
    out << std::setprecision(6) << "Scene constants:";
    const char *separator = " ";
    for (const auto &[name, value] : values)
      {
        out << separator << name << " = " << value << " (" << source_of.at(name)
            << ")";
        separator = ", ";
      }
    out << "\n";
  }
} // namespace fracas::base
