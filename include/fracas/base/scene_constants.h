#ifndef fracas_base_scene_constants_h
#define fracas_base_scene_constants_h

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/parameters.h>

#include <map>
#include <ostream>
#include <string>

namespace fracas::base
{
  /**
   * The scene's named constants, the one provider of what the .prm's
   * expressions may use: the medium's c_s, c_p (`cs', `cp'), the user's own
   * (`Scene/Constants', each a number or an expression of those before it),
   * and what the initial-stress model derives (the depth model's R0, Dc,
   * ...), added once it is parsed. Every name comes from one source: a
   * second definition is an error naming both.
   */
  class SceneConstants
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    /// Reads Scene/Constants, after the medium's constants were added.
    void
    parse_parameters(dealii::ParameterHandler &prm);

    /// Adds @p more, defined by @p source (for messages and the listing).
    void
    add(const Constants &more, const std::string &source);

    const Constants &
    all() const
    {
      return values;
    }

    /// One line: every constant with its value and source.
    void
    print(std::ostream &out) const;

  private:
    Constants                          values;
    std::map<std::string, std::string> source_of;
  };
} // namespace fracas::base

#endif
