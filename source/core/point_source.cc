#include <fracas/core/point_source.h>

#include <cmath>
#include <limits>

namespace fracas::core
{
  double
  ricker(const double time, const double peak_frequency, const double delay)
  {
    const double a = std::pow(M_PI * peak_frequency * (time - delay), 2);
    return (1 - 2 * a) * std::exp(-a);
  }

  std::uint64_t
  PointSource::locate(const OfflineData &data, const double x, const double y)
  {
    active = false;
    for (std::uint32_t c = 0; c < data.cells.n_owned; ++c)
      {
        // Barycentric coordinates: N_i(x) = N_i(x_0) + grad N_i . (x - x_0),
        // N_i(x_0) = delta_i0.
        const double *gx = &data.cells.gradient[6 * std::size_t(c)];
        const double *xc = &data.cells.coordinates[6 * std::size_t(c)];
        double        w[3];
        bool          inside = true;
        for (unsigned int i = 0; i < 3; ++i)
          {
            w[i] = (i == 0 ? 1.0 : 0.0) + gx[i] * (x - xc[0]) +
                   gx[3 + i] * (y - xc[1]);
            inside = inside && w[i] >= -1e-12;
          }
        if (inside)
          {
            active = true;
            cell   = c;
            for (unsigned int i = 0; i < 3; ++i)
              weight[i] = w[i];
            return data.cells.global_index[c];
          }
      }
    return std::numeric_limits<std::uint64_t>::max();
  }

  void
  PointSource::add_force(const double time, double *force) const
  {
    if (!active)
      return;
    const double r = ricker(time, peak_frequency, delay);
    double      *f = force + 6 * std::size_t(cell);
    for (unsigned int i = 0; i < 3; ++i)
      {
        f[2 * i] += weight[i] * fx * r;
        f[2 * i + 1] += weight[i] * fy * r;
      }
  }

  double
  PointSource::work_rate(const double time, const double *velocity) const
  {
    if (!active)
      return 0;
    const double  r = ricker(time, peak_frequency, delay);
    const double *v = velocity + 6 * std::size_t(cell);
    double        p = 0;
    for (unsigned int i = 0; i < 3; ++i)
      p += weight[i] * r * (fx * v[2 * i] + fy * v[2 * i + 1]);
    return p;
  }
} // namespace fracas::core
