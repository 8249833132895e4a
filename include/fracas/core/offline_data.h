#ifndef fracas_core_offline_data_h
#define fracas_core_offline_data_h

#include <array>
#include <cstdint>
#include <vector>

namespace fracas::core
{
  /// Each triangle owns its three nodes: discontinuous P1, 2 components.
  constexpr unsigned int nodes_per_cell = 3;
  constexpr unsigned int dofs_per_cell  = 6;

  /**
   * Per-cell geometry, computed once (structure of arrays). Cells
   * [0, n_owned) are this rank's: first the n_send that other ranks need,
   * then the rest, each group along a Morton curve for locality;
   * [n_owned, n_owned + n_ghost) are the face neighbours owned by other
   * ranks, ordered by (owner rank, global index).
   * Node i of a cell is deal.II's vertex i; nodal arrays are node-major,
   * (x0, y0, x1, y1, x2, y2).
   */
  struct Cells
  {
    unsigned int n_owned = 0;
    unsigned int n_ghost = 0;
    /// Owned cells [0, n_send) are face neighbours of other ranks' cells.
    unsigned int               n_send = 0;
    std::vector<std::uint64_t> global_index;
    std::vector<double>        area; ///< [m^2]
    std::vector<double>
      gradient; ///< 6 per cell: dN_i/dx (i=0..2), then dN_i/dy [1/m]
    std::vector<double> coordinates; ///< 6 per cell, node-major [m]
    std::vector<double> size;        ///< shortest altitude [m]

    unsigned int
    n_total() const
    {
      return n_owned + n_ghost;
    }
  };

  /**
   * The mechanical class of an interface, decided at set-up from the mesh
   * tags and the .prm (InterfaceSystem::classify): the main fault, a
   * breakable (cohesive) off-fault edge, or glue (an intact interface that
   * never breaks). Interfaces of one class are contiguous (see
   * Interfaces::begin) and one law handles each class.
   */
  enum class InterfaceClass : std::uint8_t
  {
    fault     = 0,
    breakable = 1,
    glue      = 2,
    n_classes = 3
  };

  constexpr unsigned int n_interface_classes =
    static_cast<unsigned>(InterfaceClass::n_classes);

  /// The name of a class, as printed and used in the .prm.
  inline const char *
  class_name(const InterfaceClass c)
  {
    return c == InterfaceClass::fault     ? "fault" :
           c == InterfaceClass::breakable ? "breakable" :
                                            "glue";
  }

  /**
   * Interior edges with at least one cell on this rank, sorted by class.
   * Minus is the cell of lower global index, so both ranks that see a
   * partition-boundary edge orient it alike and compute it alike. End a, end b
   * are the edge's two vertices; nodes[4 i + k] are the local nodes of
   * (a, b) in minus (k = 0, 1) and in plus (k = 2, 3). The tangent of an
   * interface is t = (n_y, -n_x) (along +x on a fault at y = 0).
   */
  struct Interfaces
  {
    std::vector<std::uint32_t> cell_minus, cell_plus;
    std::vector<std::uint8_t>  nodes; ///< 4 per interface
    std::vector<double> normal; ///< 2 per interface, unit, from minus to plus
    std::vector<double> length; ///< [m]
    std::vector<double> size;   ///< smaller of the two cells' sizes [m]
    std::vector<std::uint8_t>
      owned; ///< bit 0: minus is owned here, bit 1: plus is owned here
    /// Interfaces of class k are [begin[k], begin[k+1]).
    std::array<std::uint32_t, n_interface_classes + 1> begin{};
    /// The interfaces on the energy surface S_0 (any class), ascending.
    std::vector<std::uint32_t> energy_surface;
    /// The interfaces tagged as the fault in the mesh (class fault, or glue
    /// when no fault law is chosen), ascending.
    std::vector<std::uint32_t> fault_edges;

    std::size_t
    n() const
    {
      return cell_minus.size();
    }
  };

  /**
   * The integration points of one class's interfaces (structure of arrays).
   * Edge points: n_per_interface per interface at the same edge positions s
   * (from end a) with weights w (summing to 1), Gauss points or the edge's
   * end nodes (Lobatto). Vertex points (split nodes): one point per fault
   * vertex, acting on the node copies of the vertex in the class's cells on
   * each side, tied to move together (copy_begin indexes copy_dof, the dof
   * of the copy's x component, copy_cell and copy_plus, 1 on the plus side).
   * interface_point maps (interface k of the class, end or point q) to its
   * point.
   */
  struct PointGeometry
  {
    bool                       at_vertices     = false;
    unsigned int               n_per_interface = 0;
    double                     s[2]            = {0, 0};
    double                     w[2]            = {0, 0};
    std::vector<double>        x, y;     ///< position [m]
    std::vector<double>        weight;   ///< length the point stands for [m]
    std::vector<double>        nx, ny;   ///< unit normal, minus to plus
    std::vector<std::uint8_t>  reported; ///< 1: this rank reports the point
    std::vector<std::uint32_t> interface_point;
    // Vertex points only:
    std::vector<std::uint32_t> copy_begin, copy_cell;
    std::vector<std::size_t>   copy_dof;
    std::vector<std::uint8_t>  copy_plus;

    std::size_t
    n() const
    {
      return weight.size();
    }
  };

  /// Outer boundary edges of owned cells.
  struct BoundaryEdges
  {
    std::vector<std::uint32_t> cell;
    std::vector<std::uint8_t>  nodes;  ///< 2 per edge: local nodes of its ends
    std::vector<double>        normal; ///< 2 per edge, outward unit normal
    std::vector<double>        length; ///< [m]
    std::vector<std::uint8_t>  boundary_id;

    std::size_t
    n() const
    {
      return cell.size();
    }
  };

  /// Which owned cells go to which rank, and where the ghosts of each rank are.
  struct GhostPlan
  {
    struct Neighbour
    {
      int                        rank = 0;
      std::vector<std::uint32_t> send_cells; ///< owned cells, by global index
      std::uint32_t receive_begin = 0;       ///< first ghost cell of this rank
      std::uint32_t receive_count = 0;
    };
    std::vector<Neighbour> neighbours;
  };

  struct OfflineData
  {
    Cells         cells;
    Interfaces    interfaces;
    BoundaryEdges boundary;
    GhostPlan     ghosts;
    /// With vertex ghosts only (Glue law = tie on several ranks): the glue
    /// edges between two ghost cells, as pairs of node copies (3 cell +
    /// node, 2 per end), which no interface carries but a tie's clusters
    /// need.
    std::vector<std::uint32_t> ghost_glue_pairs;
    /// Per pair of ghost_glue_pairs: 1 if its edge is on S_0.
    std::vector<std::uint8_t> ghost_glue_pair_on_surface;
    /// The breakable edges between two ghosts, likewise (vertex ghosts; a
    /// breakable law that ties until failure releases them as their owners
    /// do).
    std::vector<std::uint32_t> ghost_breakable_pairs;
    /// Per pair of ghost_breakable_pairs: 1 if its edge is on S_0.
    std::vector<std::uint8_t> ghost_breakable_pair_on_surface;
    /// Per class, the points of its point law (empty for the glue).
    std::array<PointGeometry, n_interface_classes> points;

    /// Bytes held by the arrays (capacity), for the memory figures.
    std::size_t
    memory_bytes() const
    {
      const auto bytes = [](const auto &v) {
        return v.capacity() * sizeof(v[0]);
      };
      std::size_t point_bytes = 0;
      for (const auto &p : points)
        point_bytes += bytes(p.x) + bytes(p.y) + bytes(p.weight) + bytes(p.nx) +
                       bytes(p.ny) + bytes(p.reported) +
                       bytes(p.interface_point) + bytes(p.copy_begin) +
                       bytes(p.copy_cell) + bytes(p.copy_dof) +
                       bytes(p.copy_plus);
      return bytes(cells.global_index) + bytes(cells.area) +
             bytes(cells.gradient) + bytes(cells.coordinates) +
             bytes(cells.size) + bytes(interfaces.cell_minus) +
             bytes(interfaces.cell_plus) + bytes(interfaces.nodes) +
             bytes(interfaces.normal) + bytes(interfaces.length) +
             bytes(interfaces.size) + bytes(interfaces.owned) +
             bytes(interfaces.energy_surface) + bytes(interfaces.fault_edges) +
             point_bytes + bytes(boundary.cell) + bytes(boundary.nodes) +
             bytes(boundary.normal) + bytes(boundary.length) +
             bytes(boundary.boundary_id);
    }
  };
} // namespace fracas::core

#endif
