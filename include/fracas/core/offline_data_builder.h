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
   * listed. Point geometry is added by the interface laws' owner.
   */
  OfflineData
  build_offline_data(
    const dealii::parallel::fullydistributed::Triangulation<2> &tria,
    const InterfaceClassifier                                  &classify);

  /// Fills data.points[c] for the interfaces of class @p c: positions and
  /// weights of the points at edge positions s[q] with weights w[q].
  void
  add_point_geometry(OfflineData   &data,
                     InterfaceClass c,
                     unsigned int   n_per_interface,
                     const double  *s,
                     const double  *w);
} // namespace fracas::core

#endif
