// The work through S_0 of the energy budget (see energy/surface_work.h).

#include <fracas/core/leapfrog_work.h>
#include <fracas/energy/surface_work.h>

namespace fracas::energy
{
  void
  SurfaceWork::initialize(const core::OfflineData &offline,
                          const energy::Volume    &volume,
                          const LawOf             &law_of)
  {
    data = &offline;
    entries.clear();
    const core::Interfaces &in = offline.interfaces;
    for (std::size_t k = 0; k < in.energy_surface.size(); ++k)
      {
        const std::uint32_t i    = in.energy_surface[k];
        const bool          plus = volume.plus_inside[k];
        const std::uint32_t cell = plus ? in.cell_plus[i] : in.cell_minus[i];
        if (cell >= offline.cells.n_owned)
          continue;
        Entry e;
        e.interface               = i;
        e.law                     = law_of(i);
        e.sign                    = plus ? -1 : 1;
        const std::uint8_t *nodes = &in.nodes[4 * std::size_t(i)];
        e.dof_a    = 6 * std::size_t(cell) + 2 * nodes[plus ? 2 : 0];
        e.dof_b    = 6 * std::size_t(cell) + 2 * nodes[plus ? 3 : 1];
        e.n_points = e.law->traction_points(i, e.s, e.weight);
        entries.push_back(e);
      }
    previous.assign(4 * 2 * entries.size(), 0.0);
    work    = 0;
    started = false;
  }

  void
  SurfaceWork::inside_point(const Entry       &e,
                            const unsigned int q,
                            const double      *u,
                            double             out[2]) const
  {
    const double s = e.s[q];
    out[0]         = (1 - s) * u[e.dof_a] + s * u[e.dof_b];
    out[1]         = (1 - s) * u[e.dof_a + 1] + s * u[e.dof_b + 1];
  }

  void
  SurfaceWork::accumulate(const double *u)
  {
    for (std::size_t k = 0; k < entries.size(); ++k)
      {
        const Entry &e = entries[k];
        for (unsigned int q = 0; q < e.n_points; ++q)
          {
            double t[2], x[2];
            e.law->traction_change(e.interface, q, u, t);
            inside_point(e, q, u, x);
            // On the inside cell: the plus side's traction on minus, or its
            // opposite.
            t[0] *= e.sign;
            t[1] *= e.sign;
            work +=
              e.weight[q] *
              core::leapfrog_work(
                &previous[4 * (2 * k + q)], t[0], t[1], x[0], x[1], started);
          }
      }
    started = true;
  }

  double
  SurfaceWork::initial_traction_work(
    const double                   *u,
    const core::InitialStressField &sigma0) const
  {
    const double *coordinates = data->cells.coordinates.data();
    double        sum         = 0;
    for (const Entry &e : entries)
      {
        const double nx = e.sign * data->interfaces.normal[2 * e.interface],
                     ny = e.sign * data->interfaces.normal[2 * e.interface + 1];
        auto t = core::InitialStressField::traction(sigma0.reference(), nx, ny);
        for (unsigned int q = 0; q < e.n_points; ++q)
          {
            double x[2];
            if (!sigma0.uniform())
              {
                inside_point(e, q, coordinates, x);
                t = core::InitialStressField::traction(sigma0.at(x[0], x[1]),
                                                       nx,
                                                       ny);
              }
            inside_point(e, q, u, x);
            sum += e.weight[q] * (t[0] * x[0] + t[1] * x[1]);
          }
      }
    return sum;
  }
} // namespace fracas::energy
