#ifndef fracas_core_node_ties_h
#define fracas_core_node_ties_h

#include <fracas/core/offline_data.h>
#include <fracas/core/simd.h>

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace fracas::core
{
  /**
   * Node copies tied to move as one: at a vertex, the copies of the cells
   * around it that tied edges join (structure of arrays, one cluster after
   * the other). equalize() gives every copy of a cluster the cluster's
   * acceleration, sum f / sum m: the tie forces sum to zero on each cluster
   * and, as its copies move together, do no work. Plain C++: the laws' unit
   * tests build it from a list of tied pairs.
   */
  struct NodeTies
  {
    /// Copies of cluster c: [begin[c], begin[c + 1]).
    std::vector<std::uint32_t> begin;
    /// The copy's first dof (6 per cell: 2 per node).
    std::vector<std::uint32_t> dof;
    /// The copy's nodal mass [kg/m] and the cluster's sum of them.
    std::vector<double> mass, total_mass;
    /// The copy's global key (sort_copies(); empty before).
    std::vector<std::uint64_t> key;

    /**
     * The pairs that join cluster c: [pair_begin[c], pair_begin[c + 1]),
     * each by its two nodes (dof / 2) in pair_node. A released pair no
     * longer ties (release_pair(): a breakable edge inserted as a crack).
     */
    std::vector<std::uint32_t> pair_begin, pair_node;
    std::vector<std::uint8_t>  pair_released;
    /// Per copy, its component within its cluster: the copies that the
    /// unreleased pairs still join (0 until a pair is released).
    std::vector<std::uint8_t> component;
    /// Per cluster, the number of its components (1 until a release splits
    /// it), and 1 if its pairs may not be released (held).
    std::vector<std::uint8_t> n_components, held;

    std::uint32_t
    n_clusters() const
    {
      return begin.empty() ? 0 : std::uint32_t(begin.size() - 1);
    }

    /// The cluster of each copy, -1 if it is not tied (per dof / 2).
    std::vector<std::int64_t>
    cluster_of_nodes(std::size_t n_nodes) const;

    /**
     * With an energy budget's S_0: per copy, 1 if its cell is inside V_0
     * (empty without S_0), and per cluster the tie force on its copies
     * inside, sum_inside (m_c A - f_c), at the last equalize() (x, y; zero
     * for a cluster all inside or all outside): the work through S_0 where
     * it runs along tied edges.
     */
    std::vector<std::uint8_t>   inside;
    mutable std::vector<double> inside_tie_force;

    /// The pair of cluster c that joins nodes a and b (either order), or -1.
    std::int64_t
    find_pair(std::uint32_t c, std::uint32_t a, std::uint32_t b) const;

    /**
     * Releases pair k (of cluster c) unless c is held or k is released
     * already: the cluster's components become those that its other
     * unreleased pairs join, each moving on its own from then on. Returns
     * whether the pair was released.
     */
    bool
    release_pair(std::uint32_t c, std::uint32_t k);

    /// f_c = m_c sum f / sum m on every tied copy (the sums per component
    /// in a cluster that a release split).
    void
    equalize(double *force) const
    {
      for (std::uint32_t c = 0; c + 1 < begin.size(); ++c)
        {
          if (n_components[c] > 1)
            {
              equalize_components(c, force);
              continue;
            }
          // x and y in one register, the same sums as one by one. The
          // copies of later clusters are fetched ahead: the loop waits on
          // their scattered cells otherwise. (Measured slower: loops of a
          // fixed length, 8 slots masked, against the varying cluster size.)
          simd::xy sum = {0, 0};
          for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
            {
              if (k + prefetch_distance < dof.size())
                __builtin_prefetch(force + dof[k + prefetch_distance], 1);
              sum += simd::load_xy(force + dof[k]);
            }
          const simd::xy a = sum / total_mass[c];
          if (!inside.empty())
            record_inside_tie_force(c, a[0], a[1], force);
          for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
            simd::store_xy(mass[k] * a, force + dof[k]);
        }
    }

    /// Copies ahead whose forces equalize() prefetches (measured best of
    /// 24, 48, 96, 160 on the case study's 2 km damage scene).
    static constexpr std::uint32_t prefetch_distance = 96;

  private:
    /// equalize() of a cluster of several components (held clusters, the
    /// only ones with copies inside S_0, never split).
    void
    equalize_components(std::uint32_t c, double *force) const;

    void
    record_inside_tie_force(const std::uint32_t c,
                            const double        ax,
                            const double        ay,
                            const double       *force) const
    {
      double gx = 0, gy = 0;
      for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
        if (inside[k])
          {
            gx += mass[k] * ax - force[dof[k]];
            gy += mass[k] * ay - force[dof[k] + 1];
          }
      inside_tie_force[2 * c]     = gx;
      inside_tie_force[2 * c + 1] = gy;
    }
  };

  /**
   * The clusters of @p n_nodes node copies (node j has dof 2 j) joined by
   * @p pairs (each pair tied), with the nodal masses @p node_mass; copies
   * that no pair joins are left out.
   */
  NodeTies
  make_node_ties(
    std::size_t                                                 n_nodes,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs,
    const std::vector<double>                                  &node_mass);

  /**
   * Hands the clusters at a split-node fault's vertices to the fault: each
   * side of a vertex point of @p points gets every copy of the clusters its
   * copies belong to (the fault's loop then ties the whole side, as the
   * glue's springs carried the other copies along), and those clusters
   * leave @p ties. A cluster on both sides (a fault tip, where the glue
   * joins the sides around the end) puts all its copies on both sides: the
   * jump there is zero, and the fault's traction holds it so.
   */
  void
  hand_vertex_clusters_to_fault(PointGeometry &points, NodeTies &ties);

  /// Orders each cluster's copies by @p key (per node copy, 3 cell + node):
  /// a global key makes every rank sum a shared cluster in the same order.
  void
  sort_copies(NodeTies &ties, const std::vector<std::uint64_t> &key);

  /// Marks the copies inside V_0 (@p cell_inside per cell), for the work
  /// through S_0 along tied edges (NodeTies::inside_tie_force).
  void
  mark_inside_copies(NodeTies                        &ties,
                     const std::vector<std::uint8_t> &cell_inside);
} // namespace fracas::core

#endif
