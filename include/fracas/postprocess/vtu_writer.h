#ifndef fracas_postprocess_vtu_writer_h
#define fracas_postprocess_vtu_writer_h

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace fracas::postprocess
{
  /**
   * A VTK XML unstructured grid of independent triangles (each cell its own
   * three points, as in FDEM) or line segments (fracture traces), with point
   * and cell arrays, written as
   * base64-encoded binary inside well-formed XML. Float32 arrays: enough for
   * viewing; exact values come from the receivers and statistics.
   */
  class VtuPiece
  {
  public:
    /// @p coordinates: 2 nodes_per_cell per cell, node-major (x0, y0, x1,
    /// y1, ...); triangles (3 nodes) or line segments (2 nodes).
    explicit VtuPiece(const std::vector<double> &coordinates,
                      std::size_t                n_cells,
                      unsigned int               nodes_per_cell = 3);

    /// A 2-vector per point, from a nodal array of 2 nodes_per_cell per cell
    /// (written with z = 0).
    void
    add_point_vector(const std::string &name, const double *nodal);

    /// One value per cell.
    void
    add_cell_scalar(const std::string &name, const std::vector<float> &values);

    /// Writes the .vtu file; @p time goes into the file's field data.
    void
    write(const std::string &file_name, double time) const;

    /// The names of the arrays, for the .pvtu record.
    const std::vector<std::string> &
    point_vector_names() const
    {
      return point_names;
    }
    const std::vector<std::string> &
    cell_scalar_names() const
    {
      return cell_names;
    }

  private:
    std::size_t                     n_cells;
    unsigned int                    nodes;
    std::vector<float>              points;
    std::vector<std::string>        point_names, cell_names;
    std::vector<std::vector<float>> point_data, cell_data;
  };

  /// The .pvtu record naming the pieces (file names relative to the .pvtu).
  void
  write_pvtu(const std::string              &file_name,
             const std::vector<std::string> &pieces,
             const VtuPiece                 &layout);

  /// The .pvd index of a time series: (time, file name relative to the .pvd).
  void
  write_pvd(const std::string                                 &file_name,
            const std::vector<std::pair<double, std::string>> &records);

  /// RFC 4648 base64 of raw bytes (exposed for the unit tests).
  std::string
  base64_encode(const void *data, std::size_t n_bytes);
} // namespace fracas::postprocess

#endif
