#ifndef fracas_base_mpi_tools_h
#define fracas_base_mpi_tools_h

#include <mpi.h>

#include <cstdint>

namespace fracas
{
  /// The smallest value over all ranks.
  inline std::uint64_t
  min_over_ranks(const std::uint64_t value, MPI_Comm communicator)
  {
    std::uint64_t result = value;
    MPI_Allreduce(&value, &result, 1, MPI_UINT64_T, MPI_MIN, communicator);
    return result;
  }
} // namespace fracas

#endif
