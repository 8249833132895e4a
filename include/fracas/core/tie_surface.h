#ifndef fracas_core_tie_surface_h
#define fracas_core_tie_surface_h

#include <fracas/core/node_ties.h>
#include <fracas/core/offline_data.h>

#include <cstdint>
#include <vector>

namespace fracas::core
{
  /**
   * The traction through S_0 along tied edges (the energy budget's work
   * through S_0, energy::SurfaceWork): at each end of a tied S_0 edge, the
   * tie force on the inside copies of the cluster there
   * (NodeTies::inside_tie_force), shared equally among the tied S_0 edges
   * that end at the cluster and spread over the end's half of the edge, as
   * the traction of the plus side on the minus side. The edges counted at a
   * cluster are the glue's and, while a breakable law ties its intact
   * edges (the extrinsic insertion), the breakable ones, those between two
   * ghosts included: every law that reads this sees the same count. Plain
   * C++ (no deal.II).
   */
  class TieSurface
  {
  public:
    /// The S_0 edges of interfaces [@p begin, @p end) (after a split-node
    /// fault took the clusters at its vertices); @p with_breakable: the
    /// breakable edges are tied too.
    void
    index(const OfflineData &data,
          const NodeTies    &ties,
          std::uint32_t      begin,
          std::uint32_t      end,
          bool               with_breakable);

    /// The points at which traction() is defined: the edge's two ends,
    /// each for half of its @p length (the trapezoid, exact for the linear
    /// displacement and a uniform sigma0).
    static unsigned int
    end_points(const double length, double s[2], double weight[2])
    {
      s[0]      = 0;
      s[1]      = 1;
      weight[0] = weight[1] = 0.5 * length;
      return 2;
    }

    bool
    indexed() const
    {
      return ties != nullptr;
    }

    /**
     * The traction change at end @p q (0: node a, 1: node b) of S_0 edge
     * @p i [Pa]; zero at an end whose cluster a split-node fault took (the
     * fault accounts its copies).
     */
    void
    traction(std::uint32_t i, unsigned int q, double t[2]) const;

  private:
    const NodeTies *ties = nullptr;
    /// The S_0 edges of the range, ascending, and per end the cluster (-1:
    /// none) and the factor +-1 / (n_c L / 2), + if the minus side is inside.
    std::vector<std::uint32_t> edges;
    std::vector<std::int64_t>  end_cluster;
    std::vector<double>        end_scale;
  };
} // namespace fracas::core

#endif
