// The ties of a breakable law's intact interfaces, released one by one (see
// interfaces/tie_release.h).

#include <fracas/core/node_ties.h>
#include <fracas/interfaces/tie_release.h>

#include <stdexcept>

namespace fracas::interfaces
{
  namespace
  {
    /// Bit of the edge with local nodes a, b of a cell: 1 << (the third
    /// node).
    unsigned int
    edge_bit(const unsigned int a, const unsigned int b)
    {
      return 1u << (3 - a - b);
    }

    bool
    flagged(const std::vector<double> &edges,
            const std::uint32_t        cell,
            const unsigned int         bit)
    {
      return unsigned(edges[cell]) & bit;
    }
  } // namespace

  void
  TieRelease::initialize(const core::OfflineData &offline,
                         const std::uint32_t      first,
                         const std::uint32_t      last,
                         core::NodeTies          *glue_ties,
                         const MPI_Comm           communicator)
  {
    data  = &offline;
    begin = first;
    end   = last;
    ties  = glue_ties;
    if (!ties)
      throw std::logic_error("Releasable ties without the glue's ties.");
    is_tied.assign(end - begin, 1);
    released.assign((end - begin + 63) / 64, 0);
    if (data->cells.n_ghost > 0)
      {
        released_edges.assign(data->cells.n_total(), 0.0);
        exchange =
          std::make_unique<core::GhostExchange>(data->ghosts, communicator, 1);
      }
  }

  void
  TieRelease::release(const std::size_t b)
  {
    is_tied[b] = 0;
    released[b / 64] |= std::uint64_t(1) << (b % 64);
    flag(b);
    if (slots.empty())
      index_slots();
    for (unsigned int e = 0; e < 2; ++e)
      if (const auto [c, k] = slots[2 * b + e]; c >= 0)
        ties->release_pair(std::uint32_t(c), std::uint32_t(k));
  }

  std::vector<std::size_t>
  TieRelease::share()
  {
    exchange->exchange(released_edges.data());
    if (slots.empty())
      index_slots();
    std::vector<std::size_t> late;
    for (const GhostSide &g : ghost_sides)
      if (is_tied[g.interface] && flagged(released_edges, g.ghost, g.bit))
        late.push_back(g.interface);
    late_count += late.size();
    release_ghost_edges();
    return late;
  }

  void
  TieRelease::serialize(base::StateArchive &archive)
  {
    archive.io_fixed("tied", is_tied);
    archive.io_fixed("released_edges", released_edges);
    for (std::size_t b = 0; b < is_tied.size(); ++b)
      if (!is_tied[b])
        release(b);
    if (exchange)
      release_ghost_edges();
  }

  double
  TieRelease::released_here() const
  {
    double                  count = 0;
    const core::Interfaces &in    = data->interfaces;
    for (std::size_t b = 0; b < is_tied.size(); ++b)
      count += !is_tied[b] && (in.owned[begin + b] & 1);
    return count;
  }

  /// Flags interface b's edge as released in both its cells (the owners
  /// send the flags to the ranks that ghost them).
  void
  TieRelease::flag(const std::size_t b)
  {
    if (released_edges.empty())
      return;
    const core::Interfaces &in = data->interfaces;
    const std::uint32_t     i  = begin + std::uint32_t(b);
    const std::uint8_t     *n  = &in.nodes[4 * std::size_t(i)];
    for (const auto &[cell, bit] :
         {std::pair{in.cell_minus[i], edge_bit(n[0], n[1])},
          std::pair{in.cell_plus[i], edge_bit(n[2], n[3])}})
      released_edges[cell] = double(unsigned(released_edges[cell]) | bit);
  }

  /**
   * Per end of each interface, its cluster and pair in the ties (-1: a
   * split-node fault took its cluster). The clusters of S_0's vertices
   * (inside and outside copies) are held: the budget's work through S_0
   * takes their tie force whole. (The integrator holds those of the
   * absorbing boundary's dashpots.)
   */
  void
  TieRelease::index_slots()
  {
    const core::Interfaces &in = data->interfaces;
    const auto              cluster =
      ties->cluster_of_nodes(3 * std::size_t(data->cells.n_total()));
    if (!ties->inside.empty())
      for (std::uint32_t c = 0; c < ties->n_clusters(); ++c)
        for (std::uint32_t k = ties->begin[c] + 1; k < ties->begin[c + 1]; ++k)
          if (ties->inside[k] != ties->inside[ties->begin[c]])
            ties->held[c] = 1;
    if (exchange)
      index_ghost_edges(cluster);
    slots.assign(2 * std::size_t((end - begin)), {-1, -1});
    for (std::uint32_t i = begin; i < end; ++i)
      for (unsigned int e = 0; e < 2; ++e)
        {
          const std::uint8_t *n  = &in.nodes[4 * std::size_t(i)];
          const std::uint32_t a  = 3 * in.cell_minus[i] + n[e],
                              pl = 3 * in.cell_plus[i] + n[2 + e];
          const std::int64_t c   = cluster[a];
          if (c < 0)
            continue;
          const std::int64_t k = ties->find_pair(std::uint32_t(c), a, pl);
          if (k < 0)
            throw std::logic_error("A tied breakable edge without its pair.");
          slots[2 * std::size_t(i - begin) + e] = {c, k};
        }
  }

  /// The breakable edges between two ghosts (their clusters' pairs) and the
  /// batch's interfaces with a ghost cell.
  void
  TieRelease::index_ghost_edges(const std::vector<std::int64_t> &cluster)
  {
    const auto &pairs = data->ghost_breakable_pairs;
    ghost_edges.clear();
    for (std::size_t k = 0; k + 3 < pairs.size(); k += 4)
      {
        GhostEdge e;
        for (unsigned int side = 0; side < 2; ++side)
          {
            e.cell[side] = pairs[k + side] / 3;
            e.bit[side] =
              edge_bit(pairs[k + side] % 3, pairs[k + 2 + side] % 3);
          }
        for (unsigned int edge_end = 0; edge_end < 2; ++edge_end)
          {
            const std::uint32_t a = pairs[k + 2 * edge_end],
                                b = pairs[k + 2 * edge_end + 1];
            const std::int64_t c  = cluster[a];
            e.slot[edge_end]      = {
                   c, c < 0 ? -1 : ties->find_pair(std::uint32_t(c), a, b)};
          }
        ghost_edges.push_back(e);
      }
    const core::Interfaces &in      = data->interfaces;
    const std::uint32_t     n_owned = data->cells.n_owned;
    ghost_sides.clear();
    for (std::uint32_t i = begin; i < end; ++i)
      {
        const std::uint8_t *n = &in.nodes[4 * std::size_t(i)];
        const std::size_t   b = i - begin;
        if (in.cell_minus[i] >= n_owned)
          ghost_sides.push_back({b, in.cell_minus[i], edge_bit(n[0], n[1])});
        if (in.cell_plus[i] >= n_owned)
          ghost_sides.push_back({b, in.cell_plus[i], edge_bit(n[2], n[3])});
      }
  }

  /// Releases the ties of the edges between two ghosts that a ghost's owner
  /// released.
  void
  TieRelease::release_ghost_edges()
  {
    if (slots.empty())
      index_slots();
    for (GhostEdge &e : ghost_edges)
      if (!e.released && (flagged(released_edges, e.cell[0], e.bit[0]) ||
                          flagged(released_edges, e.cell[1], e.bit[1])))
        {
          e.released = true;
          for (const auto &[c, k] : e.slot)
            if (c >= 0)
              ties->release_pair(std::uint32_t(c), std::uint32_t(k));
        }
  }
} // namespace fracas::interfaces
