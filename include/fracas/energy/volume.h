#ifndef fracas_energy_volume_h
#define fracas_energy_volume_h

#include <fracas/core/offline_data.h>

#include <mpi.h>

#include <array>
#include <cstdint>
#include <vector>

namespace fracas::energy
{
  /**
   * The volume V_0 of the energy budget: the cells inside the closed surface
   * S_0 (mesh edges the mesher embeds as a rectangle), or the whole domain
   * when the mesh has no S_0 edges. Found once at set-up from the geometry.
   */
  struct Volume
  {
    bool                  whole_domain = true;
    std::array<double, 4> box          = {
               {0, 0, 0, 0}}; ///< x min, x max, y min, y max [m]
    double tolerance = 0;     ///< of "on S_0" [m]
    /// Per cell (owned and ghost): 1 if inside V_0.
    std::vector<std::uint8_t> cell_inside;
    /// Per entry of Interfaces::energy_surface: 1 if its plus cell is the
    /// one inside V_0, 0 if its minus cell is.
    std::vector<std::uint8_t> plus_inside;

    /// The share of a point at (x, y) that lies in V_0: 1 inside, 0 outside,
    /// @p on_surface on S_0 itself.
    double
    share(const double x, const double y, const double on_surface) const
    {
      if (whole_domain)
        return 1;
      const double t = tolerance;
      if (x < box[0] - t || x > box[1] + t || y < box[2] - t || y > box[3] + t)
        return 0;
      if (x > box[0] + t && x < box[1] - t && y > box[2] + t && y < box[3] - t)
        return 1;
      return on_surface;
    }
  };

  /**
   * V_0 from the S_0 edges of @p data: the rectangle they bound (the
   * bounding box over all ranks); throws InputError if an S_0 edge is not on
   * that rectangle's sides.
   */
  Volume
  locate_volume(const core::OfflineData &data, MPI_Comm communicator);
} // namespace fracas::energy

#endif
