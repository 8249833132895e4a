#include <deal.II/base/mpi.templates.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/tria.h>
#include <deal.II/grid/tria_description.h>

#include <fracas/base/input_error.h>
#include <fracas/base/parameters.h>
#include <fracas/mesh/discretization.h>

#include <algorithm>
#include <chrono>
#include <iomanip>
#include <map>
#include <ostream>
#include <set>

namespace fracas::mesh
{
  using namespace dealii;

  Discretization::Discretization(MPI_Comm communicator)
    : mpi_communicator(communicator)
    , tria(std::make_unique<parallel::fullydistributed::Triangulation<2>>(
        communicator))
  {}

  void
  Discretization::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    prm.declare_entry(
      "Source",
      "rectangle",
      Patterns::Selection("rectangle|file"),
      "Where the mesh comes from. `rectangle': generated with gmsh from the "
      "subsection Rectangle (fault and S_0 embedded, size field around the "
      "fault). `file': a gmsh .msh file of first-order triangles (see File name).");
    prm.declare_entry(
      "File name",
      "",
      Patterns::FileName(),
      "The gmsh mesh file for Source = file. Curves of the physical group named "
      "`fault' are the main fault, of `S0' the energy surface; every other "
      "physical curve group is outer boundary, its tag the boundary id.");
    prm.declare_entry(
      "Length unit",
      "m",
      Patterns::Selection("m|R_0"),
      "Unit of the lengths in Mesh/Rectangle and of the positions in the "
      "postprocessors (fault receivers, stations): metres, or R_0 of the depth "
      "model (Initial stress/Model = depth), as in the paper's figures.");
    prm.declare_entry(
      "Vertex jitter",
      "0",
      Patterns::Double(0, 0.45),
      "Move every vertex off the fault, S_0 and the boundary by up to this fraction "
      "of its shortest edge, in a random (reproducible) direction, keeping angles "
      "above 20 deg [-]. A frontal-Delaunay mesh of uniform size is nearly a regular "
      "lattice whose straight lines of edges let off-fault fractures run along the "
      "mesh; 0.3 breaks them. Applied to generated and read meshes alike (Save mesh "
      "as writes the mesh before it).");
    prm.declare_entry(
      "Save mesh as",
      "",
      Patterns::FileName(Patterns::FileName::output),
      "For Source = rectangle: also write the generated mesh to this gmsh file "
      "(with the physical groups that Source = file reads back); empty: do not.");
    prm.enter_subsection("Rectangle");
    prm.declare_entry("x min",
                      "-10000",
                      Patterns::Double(),
                      "Left side of the domain [m].");
    prm.declare_entry("x max",
                      "10000",
                      Patterns::Double(),
                      "Right side of the domain [m].");
    prm.declare_entry("y min",
                      "-5000",
                      Patterns::Double(),
                      "Bottom side of the domain [m].");
    prm.declare_entry("y max",
                      "5000",
                      Patterns::Double(),
                      "Top side of the domain [m].");
    prm.declare_entry(
      "Fault length",
      "10000",
      Patterns::Double(0),
      "Length of the main fault, on y = 0 centred at x = 0 [m]; 0: no fault.");
    prm.declare_entry(
      "Fault element size",
      "200",
      Patterns::Double(0),
      "Element size h_fault within the band around the fault [m].");
    prm.declare_entry(
      "Far element size",
      "1000",
      Patterns::Double(0),
      "Element size h_far far from the fault [m]; at least the fault element size.");
    prm.declare_entry(
      "Band half-width",
      "500",
      Patterns::Double(0),
      "Half-width of the band around the fault meshed with h_fault [m].");
    prm.declare_entry(
      "Size growth rate",
      "0.25",
      Patterns::Double(0),
      "Growth of the element size with the distance beyond the band [m/m]: "
      "size = min(h_far, h_fault + rate * (distance - band half-width)).");
    prm.declare_entry(
      "S0 half-length",
      "0",
      Patterns::Double(0),
      "Half-length in x of the energy-budget rectangle S_0, embedded in the mesh "
      "[m]; 0: no S_0.");
    prm.declare_entry(
      "S0 half-width",
      "0",
      Patterns::Double(0),
      "Half-width in y of the energy-budget rectangle S_0 [m].");
    prm.declare_entry(
      "Algorithm",
      "frontal-delaunay",
      Patterns::Selection("frontal-delaunay|delaunay|meshadapt"),
      "gmsh's 2-D algorithm. frontal-delaunay: near-equilateral triangles in "
      "rows, so a uniform band's edges cluster along three lattice directions "
      "(0, 60, 120 degrees); delaunay and meshadapt: patches of other "
      "orientations (see the potential_planes column of "
      "fracture_orientation.csv).");
    prm.leave_subsection();
    prm.leave_subsection();
  }

  void
  Discretization::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Mesh");
    source    = prm.get("Source");
    file_name = prm.get("File name");
    save_as   = prm.get("Save mesh as");
    jitter    = prm.get_double("Vertex jitter");
    unit      = prm.get("Length unit");
    prm.enter_subsection("Rectangle");
    RectangleGeometry &g = rectangle;
    g.x_min              = prm.get_double("x min");
    g.x_max              = prm.get_double("x max");
    g.y_min              = prm.get_double("y min");
    g.y_max              = prm.get_double("y max");
    g.fault_length       = prm.get_double("Fault length");
    g.h_fault            = prm.get_double("Fault element size");
    g.h_far              = prm.get_double("Far element size");
    g.band_half_width    = prm.get_double("Band half-width");
    g.size_growth_rate   = prm.get_double("Size growth rate");
    g.s0_half_length     = prm.get_double("S0 half-length");
    g.s0_half_width      = prm.get_double("S0 half-width");
    g.algorithm          = prm.get("Algorithm");
    prm.leave_subsection();
    prm.leave_subsection();

    if (source == "file")
      {
        require(!file_name.empty(),
                "Mesh/File name: must be given for Mesh/Source = file.");
        return;
      }
    const std::string r = "Mesh/Rectangle/";
    require(
      g.x_min < 0 && g.x_max > 0 && g.y_min < 0 && g.y_max > 0,
      r +
        "x min, x max, y min, y max: the domain must contain the origin strictly "
        "(x min < 0 < x max, y min < 0 < y max).");
    require(0.5 * g.fault_length < std::min(-g.x_min, g.x_max),
            r + "Fault length = " + format_number(g.fault_length) +
              " m: the fault must end inside the domain (half-length < " +
              format_number(std::min(-g.x_min, g.x_max)) + " m).");
    require(g.h_fault > 0, r + "Fault element size: must be > 0 m.");
    require(g.h_far >= g.h_fault,
            r + "Far element size = " + format_number(g.h_far) +
              " m: must be at least the Fault element size (" +
              format_number(g.h_fault) + " m).");
    const double extent = std::max(g.x_max - g.x_min, g.y_max - g.y_min);
    require(
      g.h_fault >= 1e-5 * extent,
      r + "Fault element size = " + format_number(g.h_fault) +
        " m: below 1e-5 of the domain size; refusing to build more than ~1e10 cells.");
    require(
      g.size_growth_rate > 0 || g.h_far == g.h_fault,
      r +
        "Size growth rate: must be > 0 when Far element size > Fault element size.");
    if (g.s0_half_length > 0 || g.s0_half_width > 0)
      {
        require(
          g.s0_half_length > 0 && g.s0_half_width > 0,
          r + "S0 half-length, S0 half-width: both > 0, or both 0 (no S_0).");
        require(
          g.s0_half_length < std::min(-g.x_min, g.x_max) &&
            g.s0_half_width < std::min(-g.y_min, g.y_max),
          r +
            "S0 half-length, S0 half-width: S_0 must lie strictly inside the domain.");
        require(
          std::abs(0.5 * g.fault_length - g.s0_half_length) > 1e-6 * extent,
          r +
            "S0 half-length: must differ from half the Fault length (no fault tip on S_0).");
      }
  }

  MeshData
  Discretization::make_mesh_data() const
  {
    MeshData data = source == "file" ? read_msh_file(file_name) :
                                       generate_rectangle(rectangle, save_as);
    jitter_vertices(data, jitter, 1);
    return data;
  }

  namespace
  {
    /// Wall-clock laps.
    class Stopwatch
    {
    public:
      double
      lap()
      {
        const auto   now = std::chrono::steady_clock::now();
        const double s   = std::chrono::duration<double>(now - last).count();
        last             = now;
        return s;
      }

    private:
      std::chrono::steady_clock::time_point last =
        std::chrono::steady_clock::now();
    };

    /// The serial triangulation of the mesh data, with fault, S_0 and boundary
    /// tags.
    void
    build_triangulation(const MeshData &mesh, Triangulation<2> &tria)
    {
      std::vector<Point<2>> vertices;
      vertices.reserve(mesh.vertices.size());
      for (const auto &v : mesh.vertices)
        vertices.emplace_back(v[0], v[1]);
      std::vector<CellData<2>> cells(mesh.triangles.size(), CellData<2>(3));
      for (std::size_t c = 0; c < cells.size(); ++c)
        for (unsigned int i = 0; i < 3; ++i)
          cells[c].vertices[i] = mesh.triangles[c][i];
      tria.create_triangulation(vertices, cells, SubCellData());

      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          {
            const auto face = cell->face(f);
            const auto tag  = mesh.tagged_edges.find(
              make_edge(face->vertex_index(0), face->vertex_index(1)));
            if (face->at_boundary())
              face->set_boundary_id(tag != mesh.tagged_edges.end() &&
                                        tag->second.tag == EdgeTag::boundary ?
                                      tag->second.boundary_id :
                                      0);
            else if (tag != mesh.tagged_edges.end() &&
                     tag->second.tag == EdgeTag::fault)
              face->set_manifold_id(face_tag::fault);
            else if (tag != mesh.tagged_edges.end() &&
                     tag->second.tag == EdgeTag::energy_surface)
              face->set_manifold_id(face_tag::energy_surface);
          }
    }

    /**
     * Puts every cell with a fault edge on one rank (the one that had most
     * of them): split-node faults tie the node copies of neighbouring fault
     * cells and need the whole force on them.
     */
    void
    keep_fault_cells_together(Triangulation<2> &tria, const bool by_vertex)
    {
      std::map<types::subdomain_id, unsigned long>        count;
      std::vector<Triangulation<2>::active_cell_iterator> fault_cells;
      std::set<unsigned int>                              fault_vertices;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (!cell->at_boundary(f) &&
              cell->face(f)->manifold_id() == face_tag::fault)
            {
              fault_cells.push_back(cell);
              ++count[cell->subdomain_id()];
              fault_vertices.insert(cell->face(f)->vertex_index(0));
              fault_vertices.insert(cell->face(f)->vertex_index(1));
            }
      // With the glue tied, every cell at a fault vertex: the fault's loop
      // ties the whole of each side there (hand_vertex_clusters_to_fault).
      if (by_vertex)
        for (const auto &cell : tria.active_cell_iterators())
          for (const unsigned int v : cell->vertex_indices())
            if (fault_vertices.count(cell->vertex_index(v)))
              {
                fault_cells.push_back(cell);
                break;
              }
      if (count.empty())
        return;
      const auto most = std::max_element(count.begin(),
                                         count.end(),
                                         [](const auto &a, const auto &b) {
                                           return a.second < b.second;
                                         })
                          ->first;
      for (auto &cell : fault_cells)
        cell->set_subdomain_id(most);
    }

    unsigned long
    count_partition_faces(const Triangulation<2> &tria)
    {
      unsigned long count = 0;
      for (const auto &cell : tria.active_cell_iterators())
        for (const unsigned int f : cell->face_indices())
          if (!cell->at_boundary(f) &&
              cell->neighbor(f)->subdomain_id() != cell->subdomain_id() &&
              cell->index() < cell->neighbor(f)->index())
            ++count;
      return count;
    }
  } // namespace

  void
  Discretization::scale_lengths(const double s)
  {
    RectangleGeometry &g = rectangle;
    for (double *length : {&g.x_min,
                           &g.x_max,
                           &g.y_min,
                           &g.y_max,
                           &g.fault_length,
                           &g.s0_half_length,
                           &g.s0_half_width,
                           &g.h_fault,
                           &g.h_far,
                           &g.band_half_width})
      *length *= s;
  }

  void
  Discretization::setup(std::ostream &log)
  {
    const unsigned int n_ranks =
      Utilities::MPI::n_mpi_processes(mpi_communicator);
    const bool root = Utilities::MPI::this_mpi_process(mpi_communicator) == 0;
    // Only rank 0 runs gmsh; its errors (a bad mesh file, say) reach every
    // rank.
    MeshData    data;
    std::string error;
    Stopwatch   clock;
    double      seconds[5] = {
           0, 0, 0, 0, 0}; // gmsh, checks, serial, METIS, distribution
    if (root)
      try
        {
          data        = make_mesh_data();
          seconds[0]  = clock.lap();
          mesh_report = analyse(data);
          seconds[1]  = clock.lap();
        }
      catch (const std::exception &e)
        {
          error = e.what();
        }
    error = Utilities::MPI::broadcast(mpi_communicator, error, 0);
    if (!error.empty())
      throw InputError(error);

    const auto generator = [&](Triangulation<2> &serial) {
      build_triangulation(data, serial);
      seconds[2] = clock.lap();
    };
    const auto partitioner =
      [&](Triangulation<2> &serial, const MPI_Comm, const unsigned int) {
        GridTools::partition_triangulation(n_ranks,
                                           serial,
                                           SparsityTools::Partitioner::metis);
        if (fault_on_one_rank)
          keep_fault_cells_together(serial, fault_vertex_cells_together);
        partition_faces = count_partition_faces(serial);
        seconds[3]      = clock.lap();
      };
    const auto description = TriangulationDescription::Utilities::
      create_description_from_triangulation_in_groups<2, 2>(generator,
                                                            partitioner,
                                                            mpi_communicator,
                                                            n_ranks);

    data        = MeshData();
    mesh_report = Utilities::MPI::broadcast(mpi_communicator, mesh_report, 0);
    partition_faces =
      Utilities::MPI::broadcast(mpi_communicator, partition_faces, 0);

    tria->create_triangulation(description);
    seconds[4]            = clock.lap();
    const double expected = (source == "file") ? 0.0 : rectangle.fault_length;
    if (root)
      log << format_report(mesh_report, expected) << std::setprecision(3)
          << "Mesh setup: gmsh " << seconds[0] << " s, checks " << seconds[1]
          << " s, serial triangulation " << seconds[2] << " s, METIS "
          << seconds[3] << " s, distribution " << seconds[4] << " s\n"
          << std::flush;
  }
} // namespace fracas::mesh
