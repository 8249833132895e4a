// The traction through S_0 along tied edges (see core/tie_surface.h).

#include <fracas/core/tie_surface.h>

#include <algorithm>

namespace fracas::core
{
  namespace
  {
    /// The tied S_0 edges of class @p k that end at each cluster: +1 per
    /// end, those between two ghosts included.
    void
    count_surface_ends(const OfflineData               &data,
                       const std::vector<std::int64_t> &cluster,
                       const InterfaceClass             k,
                       std::vector<double>             &count)
    {
      const Interfaces   &in    = data.interfaces;
      const std::uint32_t begin = in.begin[unsigned(k)],
                          end   = in.begin[unsigned(k) + 1];
      for (const std::uint32_t i : in.energy_surface)
        if (i >= begin && i < end)
          for (unsigned int q = 0; q < 2; ++q)
            if (const std::int64_t c =
                  cluster[3 * std::size_t(in.cell_minus[i]) +
                          in.nodes[4 * std::size_t(i) + q]];
                c >= 0)
              count[c] += 1;
      const bool  glue = k == InterfaceClass::glue;
      const auto &pairs =
        glue ? data.ghost_glue_pairs : data.ghost_breakable_pairs;
      const auto &on_surface = glue ? data.ghost_glue_pair_on_surface :
                                      data.ghost_breakable_pair_on_surface;
      for (std::size_t p = 0; p < on_surface.size(); ++p)
        if (on_surface[p])
          if (const std::int64_t c = cluster[pairs[2 * p]]; c >= 0)
            count[c] += 1;
    }
  } // namespace

  void
  TieSurface::index(const OfflineData  &data,
                    const NodeTies     &node_ties,
                    const std::uint32_t begin,
                    const std::uint32_t end,
                    const bool          with_breakable)
  {
    ties                 = &node_ties;
    const Interfaces &in = data.interfaces;
    const auto        cluster =
      node_ties.cluster_of_nodes(3 * std::size_t(data.cells.n_total()));
    std::vector<std::uint8_t> inside_node(cluster.size(), 0);
    for (std::size_t k = 0; k < node_ties.dof.size(); ++k)
      inside_node[node_ties.dof[k] / 2] = node_ties.inside[k];
    std::vector<double> count(node_ties.n_clusters(), 0.0);
    count_surface_ends(data, cluster, InterfaceClass::glue, count);
    if (with_breakable)
      count_surface_ends(data, cluster, InterfaceClass::breakable, count);
    edges.clear();
    for (const std::uint32_t i : in.energy_surface)
      if (i >= begin && i < end)
        edges.push_back(i);
    end_cluster.assign(2 * edges.size(), -1);
    end_scale.assign(2 * edges.size(), 0.0);
    for (std::size_t e = 0; e < edges.size(); ++e)
      for (unsigned int q = 0; q < 2; ++q)
        {
          const std::uint32_t i    = edges[e];
          const std::size_t   node = 3 * std::size_t(in.cell_minus[i]) +
                                   in.nodes[4 * std::size_t(i) + q];
          const std::int64_t c = cluster[node];
          if (c < 0)
            continue;
          end_cluster[2 * e + q] = c;
          end_scale[2 * e + q] =
            (inside_node[node] ? 1.0 : -1.0) / (count[c] * 0.5 * in.length[i]);
        }
  }

  void
  TieSurface::traction(const std::uint32_t i,
                       const unsigned int  q,
                       double              t[2]) const
  {
    t[0] = t[1]   = 0;
    const auto it = std::lower_bound(edges.begin(), edges.end(), i);
    if (it == edges.end() || *it != i)
      return;
    const std::size_t  k = 2 * std::size_t(it - edges.begin()) + q;
    const std::int64_t c = end_cluster[k];
    if (c < 0)
      return;
    t[0] = end_scale[k] * ties->inside_tie_force[2 * c];
    t[1] = end_scale[k] * ties->inside_tie_force[2 * c + 1];
  }
} // namespace fracas::core
