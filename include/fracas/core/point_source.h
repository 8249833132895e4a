#ifndef fracas_core_point_source_h
#define fracas_core_point_source_h

#include <fracas/core/offline_data.h>

#include <cstdint>

namespace fracas::core
{
  /// Ricker wavelet (1 - 2 a) exp(-a), a = (pi f0 (t - t0))^2 [-].
  double
  ricker(double time, double peak_frequency, double delay);

  /**
   * A point force F(t) = (fx, fy) ricker(t) [N/m] at a point, spread over
   * the nodes of the cell that contains it by the barycentric weights
   * (consistent with the linear shape functions).
   */
  struct PointSource
  {
    double fx = 0, fy = 0;                ///< amplitude [N/m]
    double peak_frequency = 1, delay = 1; ///< f0 [Hz], t0 [s]
    bool   active = false; ///< the point lies in an owned cell of this rank
    std::uint32_t cell      = 0;
    double        weight[3] = {0, 0, 0};

    /// Finds the owned cell containing (x, y) and its weights; @return the
    /// cell's global index or UINT64_MAX.
    std::uint64_t
    locate(const OfflineData &data, double x, double y);

    void
    add_force(double time, double *force) const;

    /// Power of the source at nodal velocity v [W/m].
    double
    work_rate(double time, const double *velocity) const;
  };
} // namespace fracas::core

#endif
