// The intact interfaces tied exactly: the node copies that glue edges join
// move as one, so that the glue adds no compliance and no stiffness to the
// step bound (the stiff limit of the penalty joint at the cells' own step).

#include <deal.II/base/parameter_handler.h>

#include <fracas/core/ghost_exchange.h>
#include <fracas/core/node_ties.h>
#include <fracas/core/tie_surface.h>
#include <fracas/interfaces/interface_law.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

namespace fracas::interfaces
{
  /**
   * The tie of every glue edge: at each vertex, the copies of the cells
   * around it that glue edges join form a cluster (core::NodeTies), and the
   * interface system gives each cluster one acceleration, sum f / sum m,
   * after the breakable forces and before a split-node fault, which ties
   * its own vertices per side. No spring, no state, no energy: the tie
   * forces sum to zero on each cluster and its copies move together.
   * On several ranks the offline data has vertex ghosts, the ghosts' raw
   * forces are fetched before the tie, and every cluster is summed in the
   * global order of its copies (doc/architecture.md).
   */
  class Tie : public GlueLaw
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &)
    {}

    void
    parse_parameters(dealii::ParameterHandler &) override
    {}

    void
    initialize(const Setup &s) override
    {
      GlueLaw::initialize(s);
      const core::OfflineData                             &d  = *s.data;
      const core::Interfaces                              &in = d.interfaces;
      std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
      // The node copies at both ends of interfaces [begin, end).
      const auto add_interfaces = [&](const std::uint32_t begin,
                                      const std::uint32_t end) {
        for (std::uint32_t i = begin; i < end; ++i)
          {
            const std::uint32_t m = 3 * in.cell_minus[i],
                                p = 3 * in.cell_plus[i];
            const std::uint8_t *n = &in.nodes[4 * std::size_t(i)];
            pairs.emplace_back(m + n[0], p + n[2]);
            pairs.emplace_back(m + n[1], p + n[3]);
          }
      };
      add_interfaces(s.batch.begin, s.batch.end);
      // The breakable edges, tied until their law releases them.
      if (s.ties_breakable)
        {
          const auto b = unsigned(core::InterfaceClass::breakable);
          add_interfaces(in.begin[b], in.begin[b + 1]);
          for (std::size_t k = 0; k + 1 < d.ghost_breakable_pairs.size();
               k += 2)
            pairs.emplace_back(d.ghost_breakable_pairs[k],
                               d.ghost_breakable_pairs[k + 1]);
        }
      // The glue edges between two ghosts (vertex ghosts, several ranks).
      for (std::size_t k = 0; k + 1 < d.ghost_glue_pairs.size(); k += 2)
        pairs.emplace_back(d.ghost_glue_pairs[k], d.ghost_glue_pairs[k + 1]);
      // The nodal masses as the time integrator forms them.
      const std::size_t   n_nodes = 3 * std::size_t(d.cells.n_total());
      std::vector<double> node_mass(n_nodes);
      for (std::size_t j = 0; j < n_nodes; ++j)
        node_mass[j] = s.material.density * d.cells.area[j / 3] / 3.0;
      ties = core::make_node_ties(n_nodes, pairs, node_mass);
      // Every rank sums a shared cluster in the global order of its copies.
      std::vector<std::uint64_t> key(n_nodes);
      for (std::size_t j = 0; j < n_nodes; ++j)
        key[j] = 3 * std::uint64_t(d.cells.global_index[j / 3]) + j % 3;
      core::sort_copies(ties, key);
      if (d.cells.n_ghost > 0)
        force_exchange =
          std::make_unique<core::GhostExchange>(d.ghosts, s.communicator, 6);
    }

    /// The ghosts' forces from their owners (several ranks), then one
    /// acceleration per cluster.
    void
    apply_ties(double *force) override
    {
      if (force_exchange)
        force_exchange->exchange(force);
      ties.equalize(force);
    }

    /// The tie acts in apply_ties(), after the other laws' forces.
    void
    add_forces(const ForceInput &, double *) override
    {}

    const core::NodeTies *
    node_ties() const override
    {
      return &ties;
    }
    core::NodeTies *
    node_ties() override
    {
      return &ties;
    }

    /// Clusters need every cell around a vertex on each rank.
    bool
    needs_vertex_ghosts() const override
    {
      return true;
    }

    void
    serialize_state(base::StateArchive &) override
    {}

    /// No spring: the tie adds nothing to the step bound.
    void
    add_stiffness_row_sums(const std::vector<double> &,
                           std::vector<double> &) const override
    {}

    std::size_t
    streamed_bytes() const override
    {
      return ties.dof.size() * (sizeof(std::uint32_t) + sizeof(double)) +
             ties.total_mass.size() * (sizeof(double) + sizeof(std::uint32_t));
    }

    /// At the edge's two ends (for the energy budget's S_0).
    unsigned int
    traction_points(const std::uint32_t i,
                    double              s[2],
                    double              weight[2]) const override
    {
      return core::TieSurface::end_points(setup.data->interfaces.length[i],
                                          s,
                                          weight);
    }

    /// On an S_0 edge: its share of the tie force at end q
    /// (core::TieSurface; indexed at the first use, after the fault took
    /// its vertices).
    void
    traction_change(const std::uint32_t i,
                    const unsigned int  q,
                    const double *,
                    double t[2]) const override
    {
      t[0] = t[1] = 0;
      if (ties.inside.empty())
        return;
      if (!surface.indexed())
        surface.index(*setup.data,
                      ties,
                      setup.batch.begin,
                      setup.batch.end,
                      setup.ties_breakable);
      surface.traction(i, q, t);
    }

  private:
    core::NodeTies                       ties;
    std::unique_ptr<core::GhostExchange> force_exchange;
    mutable core::TieSurface             surface;
  };

  FRACAS_REGISTER_GLUE_LAW(
    Tie,
    "tie",
    "The intact interfaces tied exactly: the node copies that glue edges join "
    "move as one (the conforming limit of the penalty joint), so the glue adds "
    "no compliance and does not set the time step (doc/model.md 1.3).")
} // namespace fracas::interfaces
