// The intact interfaces tied exactly: the node copies that glue edges join
// move as one, so that the glue adds no compliance and no stiffness to the
// step bound (the stiff limit of the penalty joint at the cells' own step).

#include <deal.II/base/parameter_handler.h>

#include <fracas/base/input_error.h>
#include <fracas/core/node_ties.h>
#include <fracas/interfaces/interface_law.h>

#include <algorithm>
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
   * On one rank for now (a vertex on the partition would need an exchange
   * of its clusters' sums, doc/architecture.md).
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
      const core::OfflineData &d  = *s.data;
      const core::Interfaces  &in = d.interfaces;
      if (d.cells.n_ghost > 0)
        throw InputError(
          "Interfaces/Glue law = tie runs on one rank only (for now): the "
          "clusters of a vertex on the partition need an exchange of their "
          "sums (doc/architecture.md). Run it with one rank.");
      if (s.ledger)
        for (const std::uint32_t i : in.energy_surface)
          if (i >= s.batch.begin && i < s.batch.end)
            throw InputError(
              "Interfaces/Glue law = tie: the energy budget's S_0 runs along "
              "tied edges, whose traction the budget does not have yet; use "
              "Glue law = penalty with the energy budget.");
      std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
      pairs.reserve(2 * s.batch.size());
      for (std::uint32_t i = s.batch.begin; i < s.batch.end; ++i)
        {
          const std::uint32_t m = 3 * in.cell_minus[i], p = 3 * in.cell_plus[i];
          const std::uint8_t *n = &in.nodes[4 * std::size_t(i)];
          pairs.emplace_back(m + n[0], p + n[2]);
          pairs.emplace_back(m + n[1], p + n[3]);
        }
      // The nodal masses as the time integrator forms them.
      const std::size_t   n_nodes = 3 * std::size_t(d.cells.n_total());
      std::vector<double> node_mass(n_nodes);
      for (std::size_t j = 0; j < n_nodes; ++j)
        node_mass[j] = s.material.density * d.cells.area[j / 3] / 3.0;
      ties = core::make_node_ties(n_nodes, pairs, node_mass);
    }

    /// The tie acts through node_ties(), after the other laws' forces.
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
      return ties.dof.size() * (sizeof(std::size_t) + sizeof(double)) +
             ties.total_mass.size() * (sizeof(double) + sizeof(std::uint32_t));
    }

    /// Not known to the tie (the budget's S_0 is refused along tied edges).
    void
    traction_change(const std::uint32_t,
                    const unsigned int,
                    const double *,
                    double t[2]) const override
    {
      t[0] = t[1] = 0;
    }

  private:
    core::NodeTies ties;
  };

  FRACAS_REGISTER_GLUE_LAW(
    Tie,
    "tie",
    "The intact interfaces tied exactly: the node copies that glue edges join "
    "move as one (the conforming limit of the penalty joint), so the glue adds "
    "no compliance and does not set the time step. One rank only for now; "
    "not with an energy budget whose S_0 runs along glue edges.")
} // namespace fracas::interfaces
