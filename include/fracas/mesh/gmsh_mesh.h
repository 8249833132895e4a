#ifndef fracas_mesh_gmsh_mesh_h
#define fracas_mesh_gmsh_mesh_h

#include <fracas/mesh/mesh_data.h>

#include <string>

namespace fracas::mesh
{
  /// The generated geometry: a rectangle with the fault and S_0 embedded [all
  /// m].
  struct RectangleGeometry
  {
    double x_min = -1, x_max = 1, y_min = -1, y_max = 1;
    double fault_length =
      0; ///< centred at the origin along y = 0; 0 = no fault
    double s0_half_length =
      0; ///< S_0 is |x| <= this, |y| <= s0_half_width; 0 = none
    double s0_half_width = 0;
    double h_fault = 0.1; ///< element size within the band around the fault
    double h_far   = 0.5; ///< element size far from the fault
    double band_half_width  = 0;   ///< half-width of the band of size h_fault
    double size_growth_rate = 0.2; ///< d(size)/d(distance) outside the band [-]
    std::string algorithm = "frontal-delaunay"; ///< or delaunay, meshadapt
  };

  /// Meshes the geometry with gmsh (OpenCASCADE kernel) and the chosen 2-D
  /// algorithm.
  MeshData
  generate_rectangle(const RectangleGeometry &geometry,
                     const std::string       &save_as = "");

  /**
   * Reads a gmsh file of first-order triangles. Curves of the physical group
   * named "fault" become the main fault, "S0" the energy surface; every other
   * physical curve group is outer boundary: `left', `right', `bottom', `top'
   * are ids 0-3, any other has its tag as boundary id.
   */
  MeshData
  read_msh_file(const std::string &file_name);

  /// The gmsh size field expression used by generate_rectangle (for the docs
  /// and tests).
  std::string
  size_field_expression(const RectangleGeometry &geometry);
} // namespace fracas::mesh

#endif
