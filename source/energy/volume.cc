#include <fracas/base/input_error.h>
#include <fracas/energy/volume.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace fracas::energy
{
  using core::Interfaces;
  using core::OfflineData;

  namespace
  {
    /// Ends a, b of interface i (from its minus cell's nodes) [m].
    std::array<double, 4>
    interface_ends(const OfflineData &data, const std::uint32_t i)
    {
      const double *xy =
        &data.cells.coordinates[6 * std::size_t(data.interfaces.cell_minus[i])];
      const std::uint8_t *nodes = &data.interfaces.nodes[4 * std::size_t(i)];
      return {{xy[2 * nodes[0]],
               xy[2 * nodes[0] + 1],
               xy[2 * nodes[1]],
               xy[2 * nodes[1] + 1]}};
    }

    bool
    on_side(const double value, const double side, const double tolerance)
    {
      return std::abs(value - side) <= tolerance;
    }
  } // namespace

  Volume
  locate_volume(const OfflineData &data, const MPI_Comm comm)
  {
    Volume            v;
    const Interfaces &in   = data.interfaces;
    unsigned long     mine = in.energy_surface.size(), n_surface = 0;
    MPI_Allreduce(&mine, &n_surface, 1, MPI_UNSIGNED_LONG, MPI_SUM, comm);
    v.cell_inside.assign(data.cells.n_total(), 1);
    if (n_surface == 0)
      return v;
    v.whole_domain       = false;
    constexpr double big = std::numeric_limits<double>::max();
    double low[2] = {big, big}, high[2] = {-big, -big}, shortest = big;
    for (const std::uint32_t i : in.energy_surface)
      {
        const auto e = interface_ends(data, i);
        for (unsigned int d = 0; d < 2; ++d)
          {
            low[d]  = std::min({low[d], e[d], e[2 + d]});
            high[d] = std::max({high[d], e[d], e[2 + d]});
          }
        shortest = std::min(shortest, in.length[i]);
      }
    // One reduction: the minima of (x, y, -x, -y, shortest edge).
    double local[5] = {low[0], low[1], -high[0], -high[1], shortest}, global[5];
    MPI_Allreduce(local, global, 5, MPI_DOUBLE, MPI_MIN, comm);
    low[0] = global[0], low[1] = global[1];
    high[0] = -global[2], high[1] = -global[3];
    v.box       = {{low[0], high[0], low[1], high[1]}};
    v.tolerance = 1e-3 * global[4];
    for (const std::uint32_t i : in.energy_surface)
      {
        const auto e  = interface_ends(data, i);
        bool       ok = false;
        for (unsigned int d = 0; d < 2; ++d)
          for (const double side : {low[d], high[d]})
            ok = ok || (on_side(e[d], side, v.tolerance) &&
                        on_side(e[2 + d], side, v.tolerance));
        if (!ok)
          throw InputError(
            "The S_0 edges (the energy budget's surface) do not bound a "
            "rectangle: the edge from (" +
            std::to_string(e[0]) + ", " + std::to_string(e[1]) + ") to (" +
            std::to_string(e[2]) + ", " + std::to_string(e[3]) +
            ") m is not on a side of their bounding box.");
      }
    for (std::uint32_t c = 0; c < data.cells.n_total(); ++c)
      {
        const double *xy = &data.cells.coordinates[6 * std::size_t(c)];
        const double  x  = (xy[0] + xy[2] + xy[4]) / 3,
                     y   = (xy[1] + xy[3] + xy[5]) / 3;
        v.cell_inside[c] = v.share(x, y, 0.0) > 0 ? 1 : 0;
      }
    v.plus_inside.reserve(in.energy_surface.size());
    for (const std::uint32_t i : in.energy_surface)
      {
        const bool minus = v.cell_inside[in.cell_minus[i]],
                   plus  = v.cell_inside[in.cell_plus[i]];
        if (minus == plus)
          throw InputError("An S_0 edge has both of its cells " +
                           std::string(minus ? "inside" : "outside") +
                           " the rectangle S_0 bounds: S_0 is not closed.");
        v.plus_inside.push_back(plus ? 1 : 0);
      }
    return v;
  }
} // namespace fracas::energy
