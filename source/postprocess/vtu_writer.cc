#include <fracas/base/atomic_file.h>
#include <fracas/postprocess/vtu_writer.h>

#include <cstring>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>

namespace fracas::postprocess
{
  std::string
  base64_encode(const void *data, const std::size_t n_bytes)
  {
    static const char table[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    const auto *bytes = static_cast<const unsigned char *>(data);
    std::string out;
    out.reserve(4 * ((n_bytes + 2) / 3));
    std::size_t i = 0;
    for (; i + 2 < n_bytes; i += 3)
      {
        const unsigned int v =
          (bytes[i] << 16) | (bytes[i + 1] << 8) | bytes[i + 2];
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += table[(v >> 6) & 63];
        out += table[v & 63];
      }
    if (i < n_bytes)
      {
        const unsigned int v =
          (bytes[i] << 16) | (i + 1 < n_bytes ? bytes[i + 1] << 8 : 0);
        out += table[(v >> 18) & 63];
        out += table[(v >> 12) & 63];
        out += (i + 1 < n_bytes) ? table[(v >> 6) & 63] : '=';
        out += '=';
      }
    return out;
  }

  namespace
  {
    /// VTK's binary inline encoding: a UInt64 byte count, then the data,
    /// together in base64.
    template <typename T>
    std::string
    encode_array(const std::vector<T> &values)
    {
      const std::uint64_t n_bytes = values.size() * sizeof(T);
      std::vector<char>   buffer(sizeof(n_bytes) + n_bytes);
      std::memcpy(buffer.data(), &n_bytes, sizeof(n_bytes));
      if (n_bytes > 0)
        std::memcpy(buffer.data() + sizeof(n_bytes), values.data(), n_bytes);
      return base64_encode(buffer.data(), buffer.size());
    }

    template <typename T>
    void
    write_data_array(std::ostream         &out,
                     const std::string    &type,
                     const std::string    &name,
                     const unsigned int    n_components,
                     const std::vector<T> &values)
    {
      out << "<DataArray type=\"" << type << "\" Name=\"" << name
          << "\" NumberOfComponents=\"" << n_components
          << "\" format=\"binary\">\n"
          << encode_array(values) << "\n</DataArray>\n";
    }

    const char *header_attributes =
      "version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\"";
  } // namespace

  VtuPiece::VtuPiece(const std::vector<double> &coordinates,
                     const std::size_t          n_cells,
                     const unsigned int         nodes_per_cell)
    : n_cells(n_cells)
    , nodes(nodes_per_cell)
    , points(3 * nodes_per_cell * n_cells)
  {
    for (std::size_t p = 0; p < nodes * n_cells; ++p)
      {
        points[3 * p]     = static_cast<float>(coordinates[2 * p]);
        points[3 * p + 1] = static_cast<float>(coordinates[2 * p + 1]);
        points[3 * p + 2] = 0.0f;
      }
  }

  void
  VtuPiece::add_point_vector(const std::string &name, const double *nodal)
  {
    std::vector<float> values(3 * nodes * n_cells);
    for (std::size_t p = 0; p < nodes * n_cells; ++p)
      {
        values[3 * p]     = static_cast<float>(nodal[2 * p]);
        values[3 * p + 1] = static_cast<float>(nodal[2 * p + 1]);
        values[3 * p + 2] = 0.0f;
      }
    point_names.push_back(name);
    point_data.push_back(std::move(values));
  }

  void
  VtuPiece::add_cell_scalar(const std::string        &name,
                            const std::vector<float> &values)
  {
    if (values.size() != n_cells)
      throw std::logic_error("VtuPiece: cell array " + name +
                             " of the wrong size");
    cell_names.push_back(name);
    cell_data.push_back(values);
  }

  void
  VtuPiece::write(const std::string &file_name, const double time) const
  {
    base::AtomicFile          file(file_name, std::ios::binary);
    std::ofstream            &out = file.stream();
    std::vector<std::int64_t> connectivity(nodes * n_cells), offsets(n_cells);
    // VTK_TRIANGLE (5) or VTK_LINE (3)
    std::vector<std::uint8_t> types(n_cells, nodes == 3 ? 5 : 3);
    for (std::size_t k = 0; k < connectivity.size(); ++k)
      connectivity[k] = k;
    for (std::size_t c = 0; c < n_cells; ++c)
      offsets[c] = nodes * (c + 1);

    out
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" "
      << header_attributes << ">\n<UnstructuredGrid>\n<FieldData>\n"
      << "<DataArray type=\"Float64\" Name=\"TIME\" NumberOfTuples=\"1\" format=\"ascii\">"
      << std::setprecision(17) << time << "</DataArray>\n</FieldData>\n"
      << "<Piece NumberOfPoints=\"" << nodes * n_cells << "\" NumberOfCells=\""
      << n_cells << "\">\n"
      << "<Points>\n";
    write_data_array(out, "Float32", "Points", 3, points);
    out << "</Points>\n<Cells>\n";
    write_data_array(out, "Int64", "connectivity", 1, connectivity);
    write_data_array(out, "Int64", "offsets", 1, offsets);
    write_data_array(out, "UInt8", "types", 1, types);
    out << "</Cells>\n<PointData>\n";
    for (std::size_t k = 0; k < point_names.size(); ++k)
      write_data_array(out, "Float32", point_names[k], 3, point_data[k]);
    out << "</PointData>\n<CellData>\n";
    for (std::size_t k = 0; k < cell_names.size(); ++k)
      write_data_array(out, "Float32", cell_names[k], 1, cell_data[k]);
    out << "</CellData>\n</Piece>\n</UnstructuredGrid>\n</VTKFile>\n";
    file.commit();
  }

  void
  write_pvtu(const std::string              &file_name,
             const std::vector<std::string> &pieces,
             const VtuPiece                 &layout)
  {
    base::AtomicFile file(file_name);
    std::ofstream   &out = file.stream();
    out
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"PUnstructuredGrid\" "
      << header_attributes << ">\n<PUnstructuredGrid GhostLevel=\"0\">\n"
      << "<PPoints>\n<PDataArray type=\"Float32\" Name=\"Points\" NumberOfComponents=\"3\"/>\n"
      << "</PPoints>\n<PPointData>\n";
    for (const std::string &name : layout.point_vector_names())
      out << "<PDataArray type=\"Float32\" Name=\"" << name
          << "\" NumberOfComponents=\"3\"/>\n";
    out << "</PPointData>\n<PCellData>\n";
    for (const std::string &name : layout.cell_scalar_names())
      out << "<PDataArray type=\"Float32\" Name=\"" << name
          << "\" NumberOfComponents=\"1\"/>\n";
    out << "</PCellData>\n";
    for (const std::string &piece : pieces)
      out << "<Piece Source=\"" << piece << "\"/>\n";
    out << "</PUnstructuredGrid>\n</VTKFile>\n";
    file.commit();
  }

  void
  write_pvd(const std::string                                 &file_name,
            const std::vector<std::pair<double, std::string>> &records)
  {
    base::AtomicFile file(file_name);
    std::ofstream   &out = file.stream();
    out
      << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\" "
         "byte_order=\"LittleEndian\">\n<Collection>\n";
    out << std::setprecision(12);
    for (const auto &[time, name] : records)
      out << "<DataSet timestep=\"" << time
          << "\" group=\"\" part=\"0\" file=\"" << name << "\"/>\n";
    out << "</Collection>\n</VTKFile>\n";
    file.commit();
  }
} // namespace fracas::postprocess
