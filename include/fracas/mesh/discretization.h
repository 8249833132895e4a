#ifndef fracas_mesh_discretization_h
#define fracas_mesh_discretization_h

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/fully_distributed_tria.h>

#include <fracas/mesh/gmsh_mesh.h>
#include <fracas/mesh/mesh_data.h>

#include <memory>
#include <string>

namespace fracas::mesh
{
  /// Manifold ids that tag interior faces (deal.II reserves boundary ids for
  /// the boundary).
  namespace face_tag
  {
    constexpr dealii::types::manifold_id fault          = 1;
    constexpr dealii::types::manifold_id energy_surface = 2;
  } // namespace face_tag

  /**
   * The mesh: built with the gmsh API from the parameters (or read from a
   * .msh file) on rank 0, partitioned with METIS, and distributed as a
   * parallel::fullydistributed::Triangulation. Fault faces carry manifold id
   * face_tag::fault, S_0 faces face_tag::energy_surface, outer boundary sides
   * their boundary id (left 0, right 1, bottom 2, top 3).
   */
  class Discretization
  {
  public:
    explicit Discretization(MPI_Comm communicator);

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    void
    parse_parameters(dealii::ParameterHandler &prm);

    /// Put every cell with a fault edge on one rank (for split-node faults).
    void
    set_fault_on_one_rank(const bool on)
    {
      fault_on_one_rank = on;
    }

    /// With the fault on one rank, also every cell that touches a fault
    /// vertex (Glue law = tie: the fault ties whole sides there).
    void
    set_fault_vertex_cells_together(const bool on)
    {
      fault_vertex_cells_together = on;
    }

    /// Builds and distributes the mesh; prints its figures on rank 0.
    void
    setup(std::ostream &log);

    const dealii::parallel::fullydistributed::Triangulation<2> &
    triangulation() const
    {
      return *tria;
    }

    /// `m' or `R_0' (Mesh/Length unit).
    const std::string &
    length_unit() const
    {
      return unit;
    }

    /// Multiplies every length of the generated rectangle by @p
    /// metres_per_unit.
    void
    scale_lengths(double metres_per_unit);

    /// Faces of the serial mesh between cells of different ranks (before
    /// distribution).
    unsigned long
    n_partition_faces() const
    {
      return partition_faces;
    }

  private:
    MeshData
    make_mesh_data() const;

    MPI_Comm mpi_communicator;
    std::unique_ptr<dealii::parallel::fullydistributed::Triangulation<2>> tria;
    std::string       source;
    std::string       file_name;
    std::string       save_as;
    std::string       unit   = "m";
    double            jitter = 0;
    RectangleGeometry rectangle;
    MeshReport        mesh_report;
    unsigned long     partition_faces             = 0;
    bool              fault_on_one_rank           = false;
    bool              fault_vertex_cells_together = false;
  };
} // namespace fracas::mesh

#endif
