#ifndef fracas_interfaces_nucleation_h
#define fracas_interfaces_nucleation_h

#include <fracas/base/parameters.h>
#include <fracas/base/plugin_registry.h>

namespace fracas::interfaces
{
  /**
   * Nucleation: modifies the initial shear traction tau0 and the static
   * friction f_s along the fault (doc/model.md, section 3.4).
   */
  class Nucleation : public Plugin
  {
  public:
    /// @p sigma_n: initial normal traction (< 0), @p tau0 initial shear
    /// traction, at x [m].
    virtual void
    apply(double  x,
          double  sigma_n,
          double &tau0,
          double &static_friction,
          double  dynamic_friction) const = 0;
  };

  using NucleationRegistry = PluginRegistry<Nucleation>;
} // namespace fracas::interfaces

#endif
