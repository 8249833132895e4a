#include <fracas/core/boundary_conditions.h>

#include <cmath>

namespace fracas::core
{
  namespace
  {
    /// Adds (weight) * (a n (x) n + b (I - n (x) n)) at a dof, merging nodes
    /// seen twice.
    void
    add_node(std::map<std::size_t, BoundaryConditions::NodeMatrix> &nodes,
             const std::size_t                                      dof,
             const double                                           nx,
             const double                                           ny,
             const double                                           a,
             const double                                           b)
    {
      auto &m =
        nodes.try_emplace(dof, BoundaryConditions::NodeMatrix{dof, 0, 0, 0})
          .first->second;
      m.xx += a * nx * nx + b * (1 - nx * nx);
      m.yy += a * ny * ny + b * (1 - ny * ny);
      m.xy += (a - b) * nx * ny;
    }
  } // namespace

  BoundaryConditions::BoundaryConditions(
    const OfflineData                      &data,
    const Material                         &material,
    const std::map<unsigned, BoundaryType> &types,
    const double                            penalty_factor)
  {
    std::map<std::size_t, NodeMatrix> dashpot, penalty;
    const BoundaryEdges              &b      = data.boundary;
    const double                      youngs = material.youngs_modulus();
    for (std::size_t e = 0; e < b.n(); ++e)
      {
        const auto         found = types.find(b.boundary_id[e]);
        const BoundaryType type =
          found == types.end() ? BoundaryType::free : found->second;
        if (type == BoundaryType::free)
          continue;
        const double nx = b.normal[2 * e], ny = b.normal[2 * e + 1],
                     half = 0.5 * b.length[e];
        const double k = penalty_factor * youngs / data.cells.size[b.cell[e]];
        for (unsigned int end = 0; end < 2; ++end)
          {
            const std::size_t dof =
              6 * std::size_t(b.cell[e]) + 2 * b.nodes[2 * e + end];
            if (type == BoundaryType::absorbing)
              add_node(dashpot,
                       dof,
                       nx,
                       ny,
                       half * material.density * material.c_p,
                       half * material.density * material.c_s);
            else if (type == BoundaryType::fixed_normal)
              add_node(penalty, dof, nx, ny, half * k, 0);
            else if (type == BoundaryType::fixed_tangential)
              add_node(penalty, dof, nx, ny, 0, half * k);
            else
              add_node(penalty, dof, nx, ny, half * k, half * k);
          }
      }
    for (const auto &entry : dashpot)
      dashpot_nodes.push_back(entry.second);
    for (const auto &entry : penalty)
      penalty_nodes.push_back(entry.second);
  }

  void
  BoundaryConditions::add_penalty_forces(const double *u, double *force) const
  {
    for (const NodeMatrix &m : penalty_nodes)
      {
        const double ux = u[m.dof], uy = u[m.dof + 1];
        force[m.dof] -= m.xx * ux + m.xy * uy;
        force[m.dof + 1] -= m.xy * ux + m.yy * uy;
      }
  }

  double
  BoundaryConditions::penalty_energy(const double *u) const
  {
    double energy = 0;
    for (const NodeMatrix &m : penalty_nodes)
      {
        const double ux = u[m.dof], uy = u[m.dof + 1];
        energy += 0.5 * (m.xx * ux * ux + 2 * m.xy * ux * uy + m.yy * uy * uy);
      }
    return energy;
  }

  double
  BoundaryConditions::absorbed_power(const double *v) const
  {
    double power = 0;
    for (const NodeMatrix &m : dashpot_nodes)
      {
        const double vx = v[m.dof], vy = v[m.dof + 1];
        power += m.xx * vx * vx + 2 * m.xy * vx * vy + m.yy * vy * vy;
      }
    return power;
  }

  void
  BoundaryConditions::add_stiffness_row_sums(
    const std::vector<double> &mass,
    std::vector<double>       &row_sums) const
  {
    for (const NodeMatrix &m : penalty_nodes)
      {
        const double node_mass = mass[m.dof / 6];
        row_sums[m.dof] += (std::abs(m.xx) + std::abs(m.xy)) / node_mass;
        row_sums[m.dof + 1] += (std::abs(m.yy) + std::abs(m.xy)) / node_mass;
      }
  }
} // namespace fracas::core
