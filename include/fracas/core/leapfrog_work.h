#ifndef fracas_core_leapfrog_work_h
#define fracas_core_leapfrog_work_h

namespace fracas::core
{
  /**
   * The work of a force g over one step by the leapfrog energy identity,
   * 1/2 (g_n + g_n+1) . (u_n+1 - u_n), from the previous force and
   * displacement in @p q (gx, gy, ux, uy), which it then updates; 0 on the
   * first call (@p started false).
   */
  inline double
  leapfrog_work(double      *q,
                const double gx,
                const double gy,
                const double ux,
                const double uy,
                const bool   started)
  {
    const double work =
      started ? 0.5 * ((q[0] + gx) * (ux - q[2]) + (q[1] + gy) * (uy - q[3])) :
                0.0;
    q[0] = gx, q[1] = gy, q[2] = ux, q[3] = uy;
    return work;
  }
} // namespace fracas::core

#endif
