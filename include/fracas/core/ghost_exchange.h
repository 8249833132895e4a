#ifndef fracas_core_ghost_exchange_h
#define fracas_core_ghost_exchange_h

#include <fracas/core/offline_data.h>

#include <mpi.h>

#include <vector>

namespace fracas::core
{
  /**
   * Copies per-cell values (a fixed number of doubles per cell) of owned
   * cells into the ghost cells of the neighbouring ranks. start() posts the
   * messages, finish() waits: interior work fits in between.
   */
  class GhostExchange
  {
  public:
    GhostExchange(const GhostPlan &plan,
                  MPI_Comm         communicator,
                  unsigned int     values_per_cell);

    void
    start(double *values);

    void
    finish();

    void
    exchange(double *values)
    {
      start(values);
      finish();
    }

    MPI_Comm
    get_communicator() const
    {
      return communicator;
    }

  private:
    const GhostPlan                 &plan;
    MPI_Comm                         communicator;
    unsigned int                     values_per_cell;
    std::vector<std::vector<double>> send_buffers;
    std::vector<MPI_Request>         requests;
  };
} // namespace fracas::core

#endif
