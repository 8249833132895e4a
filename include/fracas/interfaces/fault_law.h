#ifndef fracas_interfaces_fault_law_h
#define fracas_interfaces_fault_law_h

#include <fracas/base/plugin_registry.h>
#include <fracas/interfaces/interface_law.h>

#include <vector>

namespace fracas::interfaces
{
  /**
   * What a fault law shows of its integration points, in the convention of
   * the output: x along the fault, slip = u(+y side) - u(-y side) along +x,
   * shear traction on the -y side along +x, normal traction tension
   * positive. Times are NaN until reached.
   */
  struct FaultPoints
  {
    std::vector<double> x;      ///< position along the fault [m]
    std::vector<double> weight; ///< length the point stands for (quadrature
                                ///< weight x edge length) [m]
    std::vector<double> slip;   ///< slip beyond the elastic-loading spring [m]
    std::vector<double> slip_rate; ///< its rate [m/s]
    std::vector<double> shear;     ///< total shear traction [Pa]
    std::vector<double> normal;    ///< total normal traction [Pa]
    std::vector<double>
      peak_strength; ///< static strength f_s max(0, -sigma_n0) [Pa]
    std::vector<double> time_peak; ///< first time the shear traction reached
                                   ///< the peak strength [s]
    std::vector<double>
      time_rate; ///< first time the slip rate exceeded the threshold [s]
    std::vector<double> dissipated; ///< work of the total traction on the
                                    ///< jump since t = 0 [J/m^2]
    std::vector<double> slip_path; ///< accumulated |slip increment| [m]
    std::vector<double>
      normal_slip_integral; ///< int |sigma_n| ds over the path [Pa m]
    std::vector<double>
      normal_weakening_integral; ///< int |sigma_n| min(s, D_c) ds [Pa m^2]
    std::vector<unsigned char>
      reported; ///< 1: this rank reports the point (minus cell owned)
  };

  /// An interface law for the main fault, with its points for the output.
  class FaultLaw : public InterfaceLaw
  {
  public:
    virtual const FaultPoints &
    points() const = 0;
  };

  using FaultLawRegistry = PluginRegistry<FaultLaw>;

  /**
   * Nucleation: modifies the initial shear traction tau0 and the static
   * friction f_s along the fault (MODEL.md section 3).
   */
  class Nucleation
  {
  public:
    virtual ~Nucleation() = default;

    virtual void
    parse_parameters(dealii::ParameterHandler &prm)
    {
      (void)prm;
    }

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
