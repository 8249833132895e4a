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

  /**
   * int sigma0 N_a ds and int sigma0 N_b ds over the straight edge from a to
   * b (N the edge's linear shape functions), by 2-point Gauss [Pa m]: the
   * one edge rule of sigma0, shared by the split-node vertices' mean and the
   * energy budget's nodal forces.
   */
  inline std::array<InitialStressField::Tensor, 2>
  edge_stress_integrals(const InitialStressField &sigma0,
                        const double             *a,
                        const double             *b,
                        const double              length)
  {
    std::array<InitialStressField::Tensor, 2> result{};
    for (const double s : edge_gauss_positions)
      {
        const auto value =
          sigma0.at((1 - s) * a[0] + s * b[0], (1 - s) * a[1] + s * b[1]);
        for (unsigned int m = 0; m < 3; ++m)
          {
            result[0][m] += 0.5 * length * (1 - s) * value[m];
            result[1][m] += 0.5 * length * s * value[m];
          }
      }
    return result;
  }
} // namespace fracas::core

#endif
