#ifndef fracas_mesh_mesh_data_h
#define fracas_mesh_mesh_data_h

#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace fracas::mesh
{
  /// What a tagged mesh edge is. Interior edges without a tag are plain
  /// interfaces.
  enum class EdgeTag : std::uint8_t
  {
    fault,          ///< the main fault (interior)
    energy_surface, ///< S_0, the closed surface of the energy budget (interior)
    boundary        ///< outer boundary; the boundary id says which side
  };

  /// Outer boundary ids of the generated rectangle (deal.II's colorize order).
  namespace boundary_id
  {
    constexpr unsigned int left   = 0;
    constexpr unsigned int right  = 1;
    constexpr unsigned int bottom = 2;
    constexpr unsigned int top    = 3;
  } // namespace boundary_id

  using Edge = std::pair<unsigned int, unsigned int>; ///< sorted vertex pair

  inline Edge
  make_edge(const unsigned int a, const unsigned int b)
  {
    return a < b ? Edge(a, b) : Edge(b, a);
  }

  struct EdgeInfo
  {
    EdgeTag      tag;
    unsigned int boundary_id = 0;
  };

  /**
   * A triangle mesh as plain arrays, straight from gmsh: the input of the
   * Discretization and of the mesh checks. Triangles are counter-clockwise.
   */
  struct MeshData
  {
    std::vector<std::array<double, 2>>       vertices;
    std::vector<std::array<unsigned int, 3>> triangles;
    std::map<Edge, EdgeInfo>                 tagged_edges;
  };

  /// Figures of a mesh, printed at setup and checked by the mesh tests.
  struct MeshReport
  {
    unsigned long n_cells               = 0;
    unsigned long n_vertices            = 0;
    unsigned long n_edges               = 0;
    unsigned long n_interior_edges      = 0;
    unsigned long n_fault_edges         = 0;
    unsigned long n_s0_edges            = 0;
    unsigned long n_boundary_edges      = 0;
    double        h_min                 = 0; ///< shortest edge [m]
    double        h_max                 = 0; ///< longest edge [m]
    double        h_fault_mean          = 0; ///< mean fault edge length [m]
    double        min_angle_deg         = 0; ///< smallest triangle angle [deg]
    double        area                  = 0; ///< total area [m^2]
    double        fault_length          = 0; ///< sum of fault edge lengths [m]
    unsigned long fault_edges_two_sided = 0; ///< fault edges with two cells
    bool          s0_closed             = false;
    unsigned long s0_edges_two_sided    = 0;
    double        s0_length     = 0; ///< perimeter of S_0 from its edges [m]
    std::uint64_t topology_hash = 0; ///< hash of the connectivity
  };

  /// Computes the figures of @p mesh (plain loops over the arrays).
  MeshReport
  analyse(const MeshData &mesh);

  /// The report as the lines the program prints.
  std::string
  format_report(const MeshReport &report, double expected_fault_length);
  /**
   * Moves every vertex that is not on a tagged edge (fault, S_0, boundary) by
   * up to @p fraction of its shortest incident edge in a random direction
   * (deterministic for a @p seed), keeping every triangle's smallest angle
   * above @p min_angle_deg (a move that would not is undone). A frontal
   * Delaunay mesh of uniform size is nearly a regular lattice, whose long
   * straight lines of edges let fractures run along the mesh; the jitter
   * breaks the lines without changing the topology. Returns the number of
   * vertices moved.
   */
  unsigned long
  jitter_vertices(MeshData    &mesh,
                  double       fraction,
                  unsigned int seed,
                  double       min_angle_deg = 20);
} // namespace fracas::mesh

#endif
