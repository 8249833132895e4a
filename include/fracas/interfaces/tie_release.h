#ifndef fracas_interfaces_tie_release_h
#define fracas_interfaces_tie_release_h

#include <fracas/base/state_archive.h>
#include <fracas/core/ghost_exchange.h>
#include <fracas/core/node_ties.h>
#include <fracas/core/offline_data.h>

#include <mpi.h>

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace fracas::interfaces
{
  /**
   * The glue's ties (Setup::ties) that hold a breakable law's intact
   * interfaces until the law releases them one by one (the extrinsic
   * insertion, doc/architecture.md "Releasing ties"). Per interface of the
   * batch: whether it is still tied, and its two ends' pairs in the ties
   * (found at the first release, after a split-node fault took the
   * clusters at its vertices). On several ranks, a bit per cell edge says
   * the edge was released; the owners send it to the ranks that ghost
   * their cells, which release the edges between two ghosts as their
   * owners did. Plain C++ (no deal.II).
   */
  class TieRelease
  {
  public:
    /// Every interface of [@p begin, @p end) of @p data tied by @p ties.
    void
    initialize(const core::OfflineData &data,
               std::uint32_t            begin,
               std::uint32_t            end,
               core::NodeTies          *ties,
               MPI_Comm                 communicator);

    bool
    tied(const std::size_t b) const
    {
      return is_tied[b];
    }

    /// Per interface of the batch a bit, 1 once released (bit b % 64 of
    /// word b / 64).
    const std::vector<std::uint64_t> &
    released_bits() const
    {
      return released;
    }

    /// Interface b (of the batch) failed: its ends' pairs are released
    /// (those of a held cluster stay) and its edge is flagged.
    void
    release(std::size_t b);

    /// Several ranks (their ghosts to share with).
    bool
    shares() const
    {
      return exchange != nullptr;
    }

    /**
     * Several ranks, after the batch's releases of this step and before the
     * ties act: the flags to and from the other ranks; the edges between
     * two ghosts that their owners released are released. Returns the
     * batch's interfaces still tied here that the rank of their ghost
     * released (the law inserts them late; they are counted).
     */
    std::vector<std::size_t>
    share();

    /// The state (tied flags, edge flags); a restored run releases the same
    /// pairs again.
    void
    serialize(base::StateArchive &archive);

    /// Interfaces released, each counted by the rank of its minus cell.
    double
    released_here() const;

    /// Insertions taken late from another rank (share()).
    std::uint64_t
    late() const
    {
      return late_count;
    }

  private:
    void
    index_slots();
    void
    index_ghost_edges(const std::vector<std::int64_t> &cluster);
    void
    release_ghost_edges();
    void
    flag(std::size_t b);

    using Slot = std::pair<std::int64_t, std::int64_t>; ///< cluster, pair
    /// A breakable edge between two ghosts: its cells, its bit in each,
    /// its ends' slots.
    struct GhostEdge
    {
      std::uint32_t       cell[2];
      unsigned int        bit[2];
      std::array<Slot, 2> slot;
      bool                released = false;
    };

    const core::OfflineData   *data  = nullptr;
    core::NodeTies            *ties  = nullptr;
    std::uint32_t              begin = 0, end = 0;
    std::vector<std::uint8_t>  is_tied;
    std::vector<std::uint64_t> released; ///< is_tied's complement, as bits
    std::vector<Slot> slots; ///< 2 per interface (empty: not found yet)
    // Several ranks: per cell the bits of its released edges (1 << the
    // node opposite), their exchange, the edges between two ghosts, the
    // batch's interfaces with a ghost cell (interface, ghost, bit).
    std::vector<double>                  released_edges;
    std::unique_ptr<core::GhostExchange> exchange;
    std::vector<GhostEdge>               ghost_edges;
    struct GhostSide
    {
      std::size_t   interface;
      std::uint32_t ghost;
      unsigned int  bit;
    };
    std::vector<GhostSide> ghost_sides;
    std::uint64_t          late_count = 0;
  };
} // namespace fracas::interfaces

#endif
