#ifndef fracas_core_edge_quadrature_h
#define fracas_core_edge_quadrature_h

namespace fracas::core
{
  /**
   * Integration points on an edge, at positions s in [0, 1] from end a with
   * weights summing to 1: the midpoint (1 point) or 2-point Gauss.
   */
  struct EdgeQuadrature
  {
    unsigned int n    = 2;
    double       s[2] = {0.5 - 0.5 / 1.7320508075688772,
                         0.5 + 0.5 / 1.7320508075688772};
    double       w[2] = {0.5, 0.5};

    explicit EdgeQuadrature(const unsigned int points_per_edge = 2)
      : n(points_per_edge)
    {
      if (n == 1)
        {
          s[0] = 0.5;
          w[0] = 1.0;
        }
    }
  };
} // namespace fracas::core

#endif
