#ifndef fracas_interfaces_springs_h
#define fracas_interfaces_springs_h

#include <fracas/core/edge_quadrature.h>

#include <cstdint>

namespace fracas::interfaces
{
  /**
   * Forces of the spring traction t = k [u] along the edge, k L given per
   * interface: integrated with the edge quadrature on the linear jump;
   * minus is pulled toward plus.
   */
  inline void
  add_spring_forces(const core::EdgeQuadrature &q,
                    const double                k_length,
                    const std::uint8_t         *nodes,
                    const double               *um,
                    const double               *up,
                    double                     *fm,
                    double                     *fp)
  {
    const unsigned int ma = 2 * nodes[0], mb = 2 * nodes[1];
    const unsigned int pa = 2 * nodes[2], pb = 2 * nodes[3];
    for (unsigned int d = 0; d < 2; ++d)
      {
        const double ja = up[pa + d] - um[ma + d];
        const double jb = up[pb + d] - um[mb + d];
        const double fa = k_length * (q.aa * ja + q.ab * jb);
        const double fb = k_length * (q.ab * ja + q.bb * jb);
        fm[ma + d] += fa;
        fm[mb + d] += fb;
        fp[pa + d] -= fa;
        fp[pb + d] -= fb;
      }
  }

  inline double
  spring_energy(const core::EdgeQuadrature &q,
                const double                k_length,
                const std::uint8_t         *nodes,
                const double               *um,
                const double               *up)
  {
    double energy = 0;
    for (unsigned int d = 0; d < 2; ++d)
      {
        const double ja = up[2 * nodes[2] + d] - um[2 * nodes[0] + d];
        const double jb = up[2 * nodes[3] + d] - um[2 * nodes[1] + d];
        for (unsigned int k = 0; k < q.n; ++k)
          {
            const double j = (1 - q.s[k]) * ja + q.s[k] * jb;
            energy += 0.5 * q.w[k] * k_length * j * j;
          }
      }
    return energy;
  }

  /// The spring traction k [u] at quadrature point q.
  inline void
  spring_traction(const core::EdgeQuadrature &q,
                  const double                k,
                  const unsigned int          point,
                  const std::uint8_t         *nodes,
                  const double               *um,
                  const double               *up,
                  double                      t[2])
  {
    for (unsigned int d = 0; d < 2; ++d)
      {
        const double ja = up[2 * nodes[2] + d] - um[2 * nodes[0] + d];
        const double jb = up[2 * nodes[3] + d] - um[2 * nodes[1] + d];
        t[d]            = k * ((1 - q.s[point]) * ja + q.s[point] * jb);
      }
  }

} // namespace fracas::interfaces

#endif
