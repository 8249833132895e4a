#ifndef fracas_base_checkpoint_h
#define fracas_base_checkpoint_h

#include <fracas/base/state_archive.h>

#include <mpi.h>

#include <cstdint>
#include <string>

namespace fracas::base
{
  /// What a checkpoint says about the run that wrote it.
  struct CheckpointInfo
  {
    std::uint64_t step      = 0;
    double        time      = 0; ///< [s]
    std::uint32_t ranks     = 0;
    std::uint64_t mesh_hash = 0; ///< the cells' coordinates, rank by rank
    std::uint64_t cells     = 0; ///< over all ranks
    /// The run's parameters (deal.II's ShortPRM text), to name what differs.
    std::string parameters;
  };

  /**
   * Writes every rank's @p archive into one HDF5 file,
   * DIRECTORY/checkpoint-<step>.h5: rank 0 gathers each entry and writes it
   * (entry k is the group /entries/k: its name and element size as
   * attributes, the ranks' bytes one after the other in `bytes', where each
   * rank's part begins in `offsets'), under a temporary name that is renamed
   * once the file is complete, so that a run killed mid-write leaves the
   * previous checkpoint whole; only the newest @p keep checkpoints are kept.
   * Collective; returns the file's name. Throws InputError if it cannot be
   * written.
   */
  std::string
  write_checkpoint(MPI_Comm              communicator,
                   const std::string    &directory,
                   const CheckpointInfo &info,
                   const StateArchive   &archive,
                   unsigned int          keep);

  /**
   * Reads a checkpoint written by write_checkpoint(): rank 0 reads it and
   * gives every rank its share. Collective. Throws InputError naming the file
   * if it is not a complete fracas checkpoint or was written on another rank
   * count.
   */
  StateArchive
  read_checkpoint(MPI_Comm           communicator,
                  const std::string &file,
                  CheckpointInfo    &info);

  /// FNV-1a hash of @p n bytes, continuing from @p seed.
  std::uint64_t
  hash_bytes(const void   *data,
             std::size_t   n,
             std::uint64_t seed = 1469598103934665603ull);
} // namespace fracas::base

#endif
