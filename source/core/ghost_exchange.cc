#include <fracas/core/ghost_exchange.h>

#include <algorithm>

namespace fracas::core
{
  GhostExchange::GhostExchange(const GhostPlan   &plan,
                               MPI_Comm           communicator,
                               const unsigned int values_per_cell)
    : plan(plan)
    , communicator(communicator)
    , values_per_cell(values_per_cell)
    , send_buffers(plan.neighbours.size())
  {
    for (std::size_t n = 0; n < plan.neighbours.size(); ++n)
      send_buffers[n].resize(plan.neighbours[n].send_cells.size() *
                             values_per_cell);
  }

  void
  GhostExchange::start(double *values)
  {
    const int tag = 4711;
    requests.clear();
    for (std::size_t n = 0; n < plan.neighbours.size(); ++n)
      {
        const auto &neighbour = plan.neighbours[n];
        requests.emplace_back();
        MPI_Irecv(values +
                    std::size_t(neighbour.receive_begin) * values_per_cell,
                  neighbour.receive_count * values_per_cell,
                  MPI_DOUBLE,
                  neighbour.rank,
                  tag,
                  communicator,
                  &requests.back());
      }
    for (std::size_t n = 0; n < plan.neighbours.size(); ++n)
      {
        const auto &neighbour = plan.neighbours[n];
        double     *buffer    = send_buffers[n].data();
        for (const std::uint32_t cell : neighbour.send_cells)
          buffer = std::copy_n(values + std::size_t(cell) * values_per_cell,
                               values_per_cell,
                               buffer);
        requests.emplace_back();
        MPI_Isend(send_buffers[n].data(),
                  send_buffers[n].size(),
                  MPI_DOUBLE,
                  neighbour.rank,
                  tag,
                  communicator,
                  &requests.back());
      }
  }

  void
  GhostExchange::finish()
  {
    MPI_Waitall(requests.size(), requests.data(), MPI_STATUSES_IGNORE);
    requests.clear();
  }
} // namespace fracas::core
