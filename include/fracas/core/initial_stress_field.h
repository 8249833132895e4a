#ifndef fracas_core_initial_stress_field_h
#define fracas_core_initial_stress_field_h

#include <fracas/core/offline_data.h>

#include <array>
#include <functional>
#include <utility>
#include <vector>

namespace fracas::core
{
  /**
   * The initial stress sigma0 (xx, yy, xy) [Pa], tension positive, as the
   * parts read it: one tensor (uniform) or a function of the position [m],
   * evaluated once at set-up where a part needs it (each interface point,
   * each edge point of the energy budget). The solution is the change from
   * sigma0. Where sigma0 is not divergence free, the body force -div sigma0
   * that holds it in equilibrium is implied and held fixed; its work is part
   * of the energy budget's Delta W (doc/model.md, section 2.6).
   */
  class InitialStressField
  {
  public:
    using Tensor   = std::array<double, 3>;
    using Function = std::function<Tensor(double x, double y)>;

    InitialStressField() = default;

    explicit InitialStressField(const Tensor &value)
      : value(value)
    {}

    /// A field; @p reference is what reference() returns (its value at the
    /// origin).
    InitialStressField(Function function, const Tensor &reference)
      : function(std::move(function))
      , value(reference)
    {}

    bool
    uniform() const
    {
      return !function;
    }

    Tensor
    at(const double x, const double y) const
    {
      return function ? function(x, y) : value;
    }

    /// The uniform tensor, or the field at the origin: for what needs one
    /// number (printing, the budget's D_c^eff, the sign of the shear).
    const Tensor &
    reference() const
    {
      return value;
    }

    /// sigma0 . n [Pa] for the unit normal (nx, ny).
    static std::array<double, 2>
    traction(const Tensor &s, const double nx, const double ny)
    {
      return {{s[0] * nx + s[2] * ny, s[2] * nx + s[1] * ny}};
    }

  private:
    Function function;
    Tensor   value = {{0, 0, 0}};
  };

  /**
   * sigma0 at the points of class @p c as its law applies it: at an edge
   * point its value there; at a vertex point (split nodes) the mean that
   * makes w_p sigma0_p the point's share of int sigma0 ds over its edges (by
   * 2-point Gauss on each, N_p the edge's linear shape function), so that
   * the laws' sigma0 . n [u] at their points is int sigma0 . n [u] ds on
   * every edge, as the energy budget integrates it.
   */
  std::vector<InitialStressField::Tensor>
  initial_stress_at_points(const OfflineData        &data,
                           InterfaceClass            c,
                           const InitialStressField &sigma0);

  /// The two 2-point Gauss positions on an edge, as fractions of its length.
  inline constexpr std::array<double, 2> edge_gauss_positions = {
    {0.21132486540518711775, 0.78867513459481288225}};
} // namespace fracas::core

#endif
