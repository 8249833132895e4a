#ifndef fracas_base_statistics_h
#define fracas_base_statistics_h

#include <fracas/base/state_archive.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace fracas
{
  /**
   * The statistics time series: one row per output step, written as CSV.
   * Postprocessors add their columns to each row; the columns of the first
   * row fix the header. Only the writing rank (rank 0) opens the file.
   */
  class Statistics
  {
  public:
    /// @p file_name empty: keep rows in memory only (other ranks).
    void
    open(const std::string &file_name);

    void
    begin_row(double time, unsigned long step);

    void
    add(const std::string &column, double value);

    /// Writes the row (and the header before the first row) and flushes.
    void
    end_row();

    /// Its header, last row and (on the writing rank) the file's text so
    /// far (checkpoints).
    void
    serialize_state(base::StateArchive &archive);

    /// The value of @p column in the last finished row (NaN if absent).
    double
    last(const std::string &column) const;

  private:
    std::string                                 name; ///< the file's
    std::ofstream                               file;
    std::vector<std::string>                    header;
    std::vector<std::pair<std::string, double>> row;
    std::vector<std::pair<std::string, double>> last_row;
  };
} // namespace fracas

#endif
