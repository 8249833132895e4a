// The energy module's ledger (see energy/ledger.h).

#include <fracas/energy/ledger.h>

#include <cmath>

namespace fracas::energy
{
  void
  PointLedger::initialize(const core::PointGeometry &geometry,
                          const TermSet             &kept,
                          const Volume              &volume)
  {
    points   = &geometry;
    reported = &geometry.reported;
    terms    = kept;
    terms.set(unsigned(Term::work));
    const std::size_t n = geometry.n();
    for (unsigned int k = 0; k < n_terms; ++k)
      per_point[k].assign(terms.test(k) ? n : 0, 0.0);
    has_dashpot = has(Term::dashpot);
    has_law_terms =
      (terms &
       ~TermSet().set(unsigned(Term::work)).set(unsigned(Term::dashpot)))
        .any();
    previous_jump.assign(2 * n, 0.0);
    previous_dashpot.assign(has_dashpot ? 2 * n : 0, 0.0);
    work_on_cells       = 0;
    quiet_work_on_cells = 0;
    started             = false;
    // Vertex points on S_0 (the fault crossing it): the tie and the fault
    // traction move force between the copies inside and outside V_0, so
    // their work on the inside copies is work through S_0; the point itself
    // counts as outside V_0.
    slots.clear();
    surface_previous.clear();
    surface_points.clear();
    share.clear();
    surface_copy_work = 0;
    surface_started   = false;
    shares            = geometry.at_vertices && !volume.whole_domain;
    if (!shares)
      return;
    std::vector<std::uint32_t> slot(geometry.copy_cell.size(), no_slot);
    std::uint32_t              n_slots = 0;
    share.assign(n, 0.0);
    for (std::size_t p = 0; p < n; ++p)
      {
        share[p] = volume.share(geometry.x[p], geometry.y[p], -1);
        if (share[p] >= 0)
          continue;
        share[p] = inside_share(volume, p);
        surface_points.push_back(p);
        for (std::uint32_t c = geometry.copy_begin[p];
             c < geometry.copy_begin[p + 1];
             ++c)
          if (volume.cell_inside[geometry.copy_cell[c]])
            slot[c] = n_slots++;
      }
    if (n_slots == 0)
      return;
    slots = std::move(slot);
    surface_previous.assign(4 * std::size_t(n_slots), 0.0);
  }

  /// The share of vertex point p's length inside V_0: of the half edges to
  /// its neighbours along the fault (points p - 1 and p + 1, ordered by (x,
  /// y)), those towards a neighbour inside.
  double
  PointLedger::inside_share(const Volume &volume, const std::size_t p) const
  {
    double inside = 0, total = 0;
    for (const std::size_t q : {p - 1, p + 1})
      if (q < points->n())
        {
          const double half = 0.5 * std::hypot(points->x[q] - points->x[p],
                                               points->y[q] - points->y[p]);
          total += half;
          inside += half * volume.share(points->x[q], points->y[q], 0.5);
        }
    return total > 0 ? inside / total : 0.5;
  }

  double
  PointLedger::surface_work(const std::vector<double> &sigma_n0,
                            const std::vector<double> &tau0) const
  {
    double      work = surface_copy_work;
    const auto &W    = per_point[unsigned(Term::work)];
    for (const std::uint32_t p : surface_points)
      {
        const double nx = points->nx[p], ny = points->ny[p];
        const double jx = previous_jump[2 * p], jy = previous_jump[2 * p + 1];
        const double initial =
          sigma_n0[p] * (jx * nx + jy * ny) + tau0[p] * (jx * ny - jy * nx);
        work += share[p] * points->weight[p] * (W[p] - initial);
      }
    return work;
  }

  double
  PointLedger::reported_integral(const Term t) const
  {
    const auto &values = per_point[unsigned(t)];
    double      sum    = 0;
    for (std::size_t p = 0; p < values.size(); ++p)
      if ((*reported)[p])
        sum += points->weight[p] * values[p];
    return sum;
  }

  void
  PointLedger::serialize_state(base::StateArchive &archive)
  {
    const char *names[n_terms] = {"work",
                                  "mode_one",
                                  "mode_two",
                                  "friction",
                                  "heat",
                                  "dashpot",
                                  "normal_slip",
                                  "normal_weakening"};
    for (unsigned int k = 0; k < n_terms; ++k)
      archive.io_fixed(names[k], per_point[k]);
    archive.io_fixed("previous_jump", previous_jump);
    archive.io_fixed("previous_dashpot", previous_dashpot);
    archive.io("work_on_cells", work_on_cells);
    archive.io("started", started);
    archive.io_fixed("surface_previous", surface_previous);
    archive.io("surface_copy_work", surface_copy_work);
    archive.io("surface_started", surface_started);
  }

  double
  Ledger::owned_glue_dissipation() const
  {
    const unsigned int glue = unsigned(core::InterfaceClass::glue);
    const auto        &in   = data->interfaces;
    double             sum  = 0;
    for (std::size_t b = 0; b < glue_ledger.work.size(); ++b)
      if (in.owned[in.begin[glue] + b] & 1)
        sum += glue_ledger.work[b];
    return sum;
  }

  double
  Ledger::work_on_bulk() const
  {
    // In the laws' order (fault, breakable, glue): the point laws' work of
    // the traction change, the glue dashpots' work (minus what they
    // dissipated).
    double sum = 0;
    for (unsigned int k = 0; k < core::n_interface_classes; ++k)
      if (k == unsigned(core::InterfaceClass::glue))
        sum += -owned_glue_dissipation();
      else if (point_ledgers[k].in_use())
        sum += point_ledgers[k].work_on_bulk();
    return sum;
  }

  std::vector<NamedEnergy>
  Ledger::named_terms() const
  {
    std::vector<NamedEnergy>            result;
    const std::pair<Term, const char *> reported_terms[] = {
      {Term::work, "work"},
      {Term::mode_one, "mode_one"},
      {Term::mode_two, "mode_two"},
      {Term::friction, "frictional_work"},
      {Term::heat, "heat"},
      {Term::dashpot, "dashpot"}};
    for (unsigned int k = 0; k < core::n_interface_classes; ++k)
      {
        const std::string prefix =
          core::class_name(core::InterfaceClass(k)) + std::string("_");
        if (k == unsigned(core::InterfaceClass::glue))
          {
            if (!glue_ledger.work.empty())
              result.push_back({prefix + "dashpot", owned_glue_dissipation()});
            continue;
          }
        if (!point_ledgers[k].in_use())
          continue;
        for (const auto &[term, name] : reported_terms)
          if (point_ledgers[k].has(term))
            result.push_back(
              {prefix + name, point_ledgers[k].reported_integral(term)});
      }
    return result;
  }

  void
  Ledger::serialize_state(base::StateArchive &archive)
  {
    base::StateArchive::Scope scope(archive, "energy");
    for (unsigned int k = 0; k < core::n_interface_classes; ++k)
      if (point_ledgers[k].in_use())
        {
          base::StateArchive::Scope law_scope(
            archive, core::class_name(core::InterfaceClass(k)));
          point_ledgers[k].serialize_state(archive);
        }
    archive.io_fixed("glue_rate", glue_ledger.rate);
    archive.io_fixed("glue_work", glue_ledger.work);
    surface_work.serialize_state(archive);
  }
} // namespace fracas::energy
