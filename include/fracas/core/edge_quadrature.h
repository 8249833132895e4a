#ifndef fracas_core_edge_quadrature_h
#define fracas_core_edge_quadrature_h

namespace fracas::core
{
  /// Where the integration points of an edge sit.
  enum class PointPlacement
  {
    gauss, ///< 2-point Gauss (or the midpoint for 1 point)
    nodes  ///< the edge's two end nodes (2-point Lobatto: nodal quadrature)
  };

  /**
   * Integration points on an edge, at positions s in [0, 1] from end a with
   * weights summing to 1: the midpoint (1 point), 2-point Gauss, or the two
   * end nodes (Lobatto; each point then acts on one node pair only, as the
   * split-node fault of spectral-element and finite-difference codes).
   */
  struct EdgeQuadrature
  {
    unsigned int n    = 2;
    double       s[2] = {0.5 - 0.5 / 1.7320508075688772,
                         0.5 + 0.5 / 1.7320508075688772};
    double       w[2] = {0.5, 0.5};
    /// The rule applied to the product of two linear shape functions,
    /// sum_q w_q phi_a phi_b for (a, a), (a, b), (b, b): the spring traction
    /// k [u] integrated on a linear jump is k L (aa ja + ab jb) at end a and
    /// k L (ab ja + bb jb) at end b.
    double aa = 1.0 / 3, ab = 1.0 / 6, bb = 1.0 / 3;

    explicit EdgeQuadrature(
      const unsigned int   points_per_edge = 2,
      const PointPlacement placement       = PointPlacement::gauss)
      : n(points_per_edge)
    {
      if (n == 1)
        {
          s[0] = 0.5;
          w[0] = 1.0;
        }
      else if (placement == PointPlacement::nodes)
        {
          s[0] = 0.0;
          s[1] = 1.0;
        }
      aa = ab = bb = 0;
      for (unsigned int q = 0; q < n; ++q)
        {
          aa += w[q] * (1 - s[q]) * (1 - s[q]);
          ab += w[q] * (1 - s[q]) * s[q];
          bb += w[q] * s[q] * s[q];
        }
    }
  };
} // namespace fracas::core

#endif
