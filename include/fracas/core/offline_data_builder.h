#ifndef fracas_core_offline_data_builder_h
#define fracas_core_offline_data_builder_h

#include <deal.II/distributed/fully_distributed_tria.h>

#include <fracas/core/offline_data.h>

namespace fracas::core
{
  /**
   * Walks the distributed triangulation once and fills the flat arrays. The
   * owned cells are numbered in the order of the triangulation's active cell
   * iterator, which the output (DataOut) relies on.
   */
  OfflineData
  build_offline_data(
    const dealii::parallel::fullydistributed::Triangulation<2> &tria);
} // namespace fracas::core

#endif
