// Node copies tied to move as one (see core/node_ties.h).

#include <fracas/core/node_ties.h>

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace fracas::core
{
  namespace
  {
    std::uint32_t
    find_root(std::vector<std::uint32_t> &parent, std::uint32_t j)
    {
      while (parent[j] != j)
        {
          parent[j] = parent[parent[j]];
          j         = parent[j];
        }
      return j;
    }
  } // namespace

  NodeTies
  make_node_ties(
    const std::size_t                                           n_nodes,
    const std::vector<std::pair<std::uint32_t, std::uint32_t>> &pairs,
    const std::vector<double>                                  &node_mass)
  {
    if (2 * n_nodes > std::numeric_limits<std::uint32_t>::max())
      throw std::length_error(
        "More node copies than the ties index (2^31 / 3 cells per rank).");
    std::vector<std::uint32_t> parent(n_nodes);
    std::iota(parent.begin(), parent.end(), 0u);
    for (const auto &[a, b] : pairs)
      {
        const std::uint32_t ra = find_root(parent, a),
                            rb = find_root(parent, b);
        if (ra != rb)
          parent[std::max(ra, rb)] = std::min(ra, rb);
      }
    // Clusters in the order of their smallest copy, copies in increasing
    // order within each.
    std::vector<std::int64_t>  cluster(n_nodes, -1);
    std::vector<std::uint32_t> size;
    std::vector<std::uint8_t>  tied(n_nodes, 0);
    for (const auto &[a, b] : pairs)
      tied[a] = tied[b] = 1;
    for (std::uint32_t j = 0; j < n_nodes; ++j)
      if (tied[j])
        {
          const std::uint32_t r = find_root(parent, j);
          if (cluster[r] < 0)
            {
              cluster[r] = std::int64_t(size.size());
              size.push_back(0);
            }
          cluster[j] = cluster[r];
          ++size[cluster[j]];
        }
    NodeTies ties;
    ties.begin.assign(size.size() + 1, 0);
    for (std::size_t c = 0; c < size.size(); ++c)
      ties.begin[c + 1] = ties.begin[c] + size[c];
    // The pairs of each cluster, in their given order.
    ties.pair_begin.assign(size.size() + 1, 0);
    for (const auto &[a, b] : pairs)
      ++ties.pair_begin[cluster[a] + 1];
    for (std::size_t c = 0; c < size.size(); ++c)
      ties.pair_begin[c + 1] += ties.pair_begin[c];
    ties.pair_node.resize(2 * pairs.size());
    std::vector<std::uint32_t> next_pair(ties.pair_begin.begin(),
                                         ties.pair_begin.end() - 1);
    for (const auto &[a, b] : pairs)
      {
        const std::uint32_t k     = next_pair[cluster[a]]++;
        ties.pair_node[2 * k]     = a;
        ties.pair_node[2 * k + 1] = b;
      }
    ties.pair_released.assign(pairs.size(), 0);
    ties.n_components.assign(size.size(), 1);
    ties.held.assign(size.size(), 0);
    ties.dof.resize(ties.begin.back());
    ties.mass.resize(ties.begin.back());
    ties.component.assign(ties.begin.back(), 0);
    ties.total_mass.assign(size.size(), 0.0);
    std::vector<std::uint32_t> next(ties.begin.begin(), ties.begin.end() - 1);
    for (std::uint32_t j = 0; j < n_nodes; ++j)
      if (cluster[j] >= 0)
        {
          const std::uint32_t k = next[cluster[j]]++;
          ties.dof[k]           = 2 * j;
          ties.mass[k]          = node_mass[j];
          ties.total_mass[cluster[j]] += node_mass[j];
        }
    return ties;
  }

  std::int64_t
  NodeTies::find_pair(const std::uint32_t c,
                      const std::uint32_t a,
                      const std::uint32_t b) const
  {
    for (std::uint32_t k = pair_begin[c]; k < pair_begin[c + 1]; ++k)
      if ((pair_node[2 * k] == a && pair_node[2 * k + 1] == b) ||
          (pair_node[2 * k] == b && pair_node[2 * k + 1] == a))
        return k;
    return -1;
  }

  bool
  NodeTies::release_pair(const std::uint32_t c, const std::uint32_t k)
  {
    if (held[c] || pair_released[k])
      return false;
    pair_released[k]      = 1;
    const std::uint32_t n = begin[c + 1] - begin[c];
    if (n > 255)
      throw std::logic_error("A tied cluster of more than 255 copies.");
    // The copies' local indices, then the components of the unreleased
    // pairs, numbered in the order of their first copies.
    const auto local = [&](const std::uint32_t node) {
      std::uint32_t m = 0;
      while (dof[begin[c] + m] / 2 != node)
        ++m;
      return m;
    };
    std::vector<std::uint32_t> parent(n);
    std::iota(parent.begin(), parent.end(), 0u);
    for (std::uint32_t q = pair_begin[c]; q < pair_begin[c + 1]; ++q)
      if (!pair_released[q])
        {
          const std::uint32_t ra = find_root(parent, local(pair_node[2 * q])),
                              rb =
                                find_root(parent, local(pair_node[2 * q + 1]));
          if (ra != rb)
            parent[std::max(ra, rb)] = std::min(ra, rb);
        }
    std::vector<std::int32_t> label(n, -1);
    std::uint32_t             count = 0;
    for (std::uint32_t m = 0; m < n; ++m)
      {
        const std::uint32_t r = find_root(parent, m);
        if (label[r] < 0)
          label[r] = std::int32_t(count++);
        component[begin[c] + m] = std::uint8_t(label[r]);
      }
    n_components[c] = std::uint8_t(count);
    return true;
  }

  void
  NodeTies::equalize_components(const std::uint32_t c, double *force) const
  {
    // At most 255 components (release_pair()).
    double             sums[3 * 256];
    const unsigned int n = n_components[c];
    std::fill(sums, sums + 3 * n, 0.0);
    for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
      {
        double *s = &sums[3 * component[k]];
        s[0] += force[dof[k]];
        s[1] += force[dof[k] + 1];
        s[2] += mass[k];
      }
    for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
      {
        const double *s   = &sums[3 * component[k]];
        force[dof[k]]     = mass[k] * (s[0] / s[2]);
        force[dof[k] + 1] = mass[k] * (s[1] / s[2]);
      }
  }

  void
  sort_copies(NodeTies &ties, const std::vector<std::uint64_t> &key)
  {
    for (std::uint32_t c = 0; c < ties.n_clusters(); ++c)
      {
        std::vector<std::pair<std::uint64_t, std::uint32_t>> order;
        for (std::uint32_t k = ties.begin[c]; k < ties.begin[c + 1]; ++k)
          order.emplace_back(key[ties.dof[k] / 2], k);
        std::sort(order.begin(), order.end());
        std::vector<std::uint32_t> dof;
        std::vector<double>        mass;
        std::vector<std::uint8_t>  component;
        for (const auto &entry : order)
          {
            dof.push_back(ties.dof[entry.second]);
            mass.push_back(ties.mass[entry.second]);
            component.push_back(ties.component[entry.second]);
          }
        std::copy(component.begin(),
                  component.end(),
                  ties.component.begin() + ties.begin[c]);
        ties.key.resize(ties.dof.size());
        for (std::size_t m = 0; m < order.size(); ++m)
          ties.key[ties.begin[c] + m] = order[m].first;
        std::copy(dof.begin(), dof.end(), ties.dof.begin() + ties.begin[c]);
        std::copy(mass.begin(), mass.end(), ties.mass.begin() + ties.begin[c]);
        ties.total_mass[c] = 0;
        for (const double m : mass)
          ties.total_mass[c] += m;
      }
  }

  void
  mark_inside_copies(NodeTies                        &ties,
                     const std::vector<std::uint8_t> &cell_inside)
  {
    ties.inside.resize(ties.dof.size());
    for (std::size_t k = 0; k < ties.dof.size(); ++k)
      ties.inside[k] = cell_inside[ties.dof[k] / 6];
    ties.inside_tie_force.assign(2 * std::size_t(ties.n_clusters()), 0.0);
  }

  std::vector<std::int64_t>
  NodeTies::cluster_of_nodes(const std::size_t n_nodes) const
  {
    std::vector<std::int64_t> result(n_nodes, -1);
    for (std::uint32_t c = 0; c < n_clusters(); ++c)
      for (std::uint32_t k = begin[c]; k < begin[c + 1]; ++k)
        result[dof[k] / 2] = c;
    return result;
  }

  namespace
  {
    /// ties without the clusters marked in @p drop.
    NodeTies
    without_clusters(const NodeTies                  &ties,
                     const std::vector<std::uint8_t> &drop)
    {
      NodeTies kept;
      kept.begin.push_back(0);
      kept.pair_begin.push_back(0);
      for (std::uint32_t c = 0; c < ties.n_clusters(); ++c)
        if (!drop[c])
          {
            for (std::uint32_t k = ties.begin[c]; k < ties.begin[c + 1]; ++k)
              {
                kept.dof.push_back(ties.dof[k]);
                kept.mass.push_back(ties.mass[k]);
                kept.component.push_back(ties.component[k]);
                if (!ties.key.empty())
                  kept.key.push_back(ties.key[k]);
              }
            for (std::uint32_t k = ties.pair_begin[c];
                 k < ties.pair_begin[c + 1];
                 ++k)
              {
                kept.pair_node.push_back(ties.pair_node[2 * k]);
                kept.pair_node.push_back(ties.pair_node[2 * k + 1]);
                kept.pair_released.push_back(ties.pair_released[k]);
              }
            kept.begin.push_back(kept.dof.size());
            kept.pair_begin.push_back(kept.pair_released.size());
            kept.total_mass.push_back(ties.total_mass[c]);
            kept.n_components.push_back(ties.n_components[c]);
            kept.held.push_back(ties.held[c]);
          }
      return kept;
    }
  } // namespace

  void
  hand_vertex_clusters_to_fault(PointGeometry &points, NodeTies &ties)
  {
    if (ties.n_clusters() == 0)
      return;
    std::size_t n_nodes = 0;
    for (const std::size_t d : ties.dof)
      n_nodes = std::max(n_nodes, d / 2 + 1);
    for (const std::size_t d : points.copy_dof)
      n_nodes = std::max(n_nodes, d / 2 + 1);
    const auto                cluster = ties.cluster_of_nodes(n_nodes);
    std::vector<std::uint8_t> handed(ties.n_clusters(), 0);
    PointGeometry             out = points;
    out.copy_begin.assign(1, 0);
    out.copy_cell.clear();
    out.copy_dof.clear();
    out.copy_plus.clear();
    for (std::size_t p = 0; p + 1 < points.copy_begin.size(); ++p)
      {
        // The clusters of each side, and whether one is on both.
        std::vector<std::int64_t> side[2];
        for (std::uint32_t k = points.copy_begin[p];
             k < points.copy_begin[p + 1];
             ++k)
          if (const std::int64_t c = cluster[points.copy_dof[k] / 2]; c >= 0)
            side[points.copy_plus[k]].push_back(c);
        bool welded = false;
        for (const std::int64_t c : side[0])
          welded = welded || std::find(side[1].begin(), side[1].end(), c) !=
                               side[1].end();
        const auto add = [&](const std::size_t dof, const std::uint8_t plus) {
          out.copy_cell.push_back(std::uint32_t(dof / 6));
          out.copy_dof.push_back(dof);
          out.copy_plus.push_back(plus);
        };
        for (std::uint8_t s = 0; s < 2; ++s)
          {
            // The copies of no cluster, then every copy of the side's (of
            // both sides' if welded) clusters, each once.
            for (std::uint32_t k = points.copy_begin[p];
                 k < points.copy_begin[p + 1];
                 ++k)
              if (points.copy_plus[k] == s &&
                  cluster[points.copy_dof[k] / 2] < 0)
                add(points.copy_dof[k], s);
            std::vector<std::int64_t> clusters = side[s];
            if (welded)
              clusters.insert(clusters.end(),
                              side[1 - s].begin(),
                              side[1 - s].end());
            // In the order of their first copies' global keys (if sorted):
            // the fault sums a side alike on any number of ranks.
            const auto first_key = [&](const std::int64_t c) {
              return ties.key.empty() ? std::uint64_t(c) :
                                        ties.key[ties.begin[c]];
            };
            std::sort(clusters.begin(),
                      clusters.end(),
                      [&](const std::int64_t a, const std::int64_t b) {
                        return first_key(a) < first_key(b);
                      });
            clusters.erase(std::unique(clusters.begin(), clusters.end()),
                           clusters.end());
            for (const std::int64_t c : clusters)
              {
                handed[c] = 1;
                for (std::uint32_t k = ties.begin[c]; k < ties.begin[c + 1];
                     ++k)
                  add(ties.dof[k], s);
              }
          }
        out.copy_begin.push_back(out.copy_cell.size());
      }
    points = std::move(out);
    ties   = without_clusters(ties, handed);
  }
} // namespace fracas::core
