#ifndef fracas_core_offline_data_builder_h
#define fracas_core_offline_data_builder_h

#include <deal.II/distributed/fully_distributed_tria.h>

#include <fracas/core/offline_data.h>

#include <functional>

namespace fracas::core
{
  /// The class of an interior edge: is it tagged as the fault, and where is
  /// its midpoint (x, y) [m].
  using InterfaceClassifier =
    std::function<InterfaceClass(bool on_fault, double x, double y)>;

  /**
   * Walks the distributed triangulation once and fills the flat arrays; the
   * interfaces sorted by the class @p classify gives them, the S_0 edges
   * listed. Point geometry is added by the interface laws' owner. With
   * @p vertex_ghosts the ghosts are every cell of another rank that shares a
   * vertex with an owned cell (else those that share an edge), and the glue
   * edges between two ghosts are listed (OfflineData::ghost_glue_pairs).
   */
  OfflineData
  build_offline_data(
    const dealii::parallel::fullydistributed::Triangulation<2> &tria,
    const InterfaceClassifier                                  &classify,
    bool vertex_ghosts = false);

  /// Fills data.points[c] for the interfaces of class @p c: positions and
  /// weights of the points at edge positions s[q] with weights w[q].
  void
  add_point_geometry(OfflineData   &data,
                     InterfaceClass c,
                     unsigned int   n_per_interface,
                     const double  *s,
                     const double  *w);

  /**
   * Fills data.points[c] with one point per vertex of the class's interfaces
   * (split nodes): its node copies in the minus and plus cells of the class's
   * interfaces that meet there, weight half the length of each, the normal
   * averaged; points ordered by (x, y). Throws if a cell of the class is not
   * owned here (the discretization keeps them on one rank).
   */
  void
  add_vertex_point_geometry(OfflineData &data, InterfaceClass c);
} // namespace fracas::core

#endif
