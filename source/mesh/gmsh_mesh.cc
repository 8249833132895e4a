#include <fracas/base/input_error.h>
#include <fracas/mesh/gmsh_mesh.h>

#include <gmsh.h>

#include <cmath>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <unordered_map>

namespace fracas::mesh
{
  namespace
  {
    /// Opens and closes a gmsh session; gmsh keeps global state.
    class GmshSession
    {
    public:
      GmshSession()
      {
        gmsh::initialize(0, nullptr, false);
        gmsh::option::setNumber("General.Terminal", 0);
        gmsh::option::setNumber("General.Verbosity", 1);
        gmsh::option::setNumber("General.NumThreads", 1);
      }
      ~GmshSession()
      {
        gmsh::finalize();
      }
      GmshSession(const GmshSession &) = delete;
      GmshSession &
      operator=(const GmshSession &) = delete;
    };

    /// Copies nodes and first-order triangles of the current gmsh model.
    MeshData
    extract_triangles(
      std::unordered_map<std::size_t, unsigned int> &index_of_node)
    {
      std::vector<std::size_t> node_tags, element_tags, element_nodes;
      std::vector<double>      coords, parametric;
      gmsh::model::mesh::getNodes(
        node_tags, coords, parametric, -1, -1, true, false);
      gmsh::model::mesh::getElementsByType(2, element_tags, element_nodes);
      if (element_tags.empty())
        throw InputError(
          "The mesh has no first-order triangles (gmsh element type 2).");

      std::unordered_map<std::size_t, std::size_t> position_of_tag;
      for (std::size_t i = 0; i < node_tags.size(); ++i)
        position_of_tag[node_tags[i]] = i;

      MeshData   mesh;
      const auto vertex_of = [&](std::size_t tag) {
        const auto found = index_of_node.find(tag);
        if (found != index_of_node.end())
          return found->second;
        const std::size_t p = position_of_tag.at(tag);
        mesh.vertices.push_back({coords[3 * p], coords[3 * p + 1]});
        const unsigned int index = mesh.vertices.size() - 1;
        index_of_node[tag]       = index;
        return index;
      };
      mesh.triangles.reserve(element_tags.size());
      for (std::size_t e = 0; e < element_tags.size(); ++e)
        {
          std::array<unsigned int, 3> t = {vertex_of(element_nodes[3 * e]),
                                           vertex_of(element_nodes[3 * e + 1]),
                                           vertex_of(element_nodes[3 * e + 2])};
          const auto &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]],
                     &c = mesh.vertices[t[2]];
          const double twice_area =
            (b[0] - a[0]) * (c[1] - a[1]) - (c[0] - a[0]) * (b[1] - a[1]);
          if (twice_area < 0)
            std::swap(t[1], t[2]);
          mesh.triangles.push_back(t);
        }
      return mesh;
    }

    /// Line elements (vertex pairs) of one curve entity.
    std::vector<Edge>
    curve_edges(
      const int                                            curve,
      const std::unordered_map<std::size_t, unsigned int> &index_of_node)
    {
      std::vector<std::size_t> element_tags, element_nodes;
      gmsh::model::mesh::getElementsByType(1,
                                           element_tags,
                                           element_nodes,
                                           curve);
      std::vector<Edge> edges;
      for (std::size_t e = 0; e < element_tags.size(); ++e)
        {
          const auto a = index_of_node.find(element_nodes[2 * e]);
          const auto b = index_of_node.find(element_nodes[2 * e + 1]);
          if (a != index_of_node.end() && b != index_of_node.end())
            edges.push_back(make_edge(a->second, b->second));
        }
      return edges;
    }

    /// What a straight edge of the generated rectangle is, from its end points.
    std::optional<EdgeInfo>
    classify(const RectangleGeometry     &g,
             const std::array<double, 2> &a,
             const std::array<double, 2> &b)
    {
      const double tol = 1e-9 * std::max(g.x_max - g.x_min, g.y_max - g.y_min);
      const auto   on  = [tol](double value, double target) {
        return std::abs(value - target) <= tol;
      };
      const auto both = [&](int coordinate, double target) {
        return on(a[coordinate], target) && on(b[coordinate], target);
      };
      if (both(0, g.x_min))
        return EdgeInfo{EdgeTag::boundary, boundary_id::left};
      if (both(0, g.x_max))
        return EdgeInfo{EdgeTag::boundary, boundary_id::right};
      if (both(1, g.y_min))
        return EdgeInfo{EdgeTag::boundary, boundary_id::bottom};
      if (both(1, g.y_max))
        return EdgeInfo{EdgeTag::boundary, boundary_id::top};
      const double half = 0.5 * g.fault_length;
      if (g.fault_length > 0 && both(1, 0.0) && std::abs(a[0]) <= half + tol &&
          std::abs(b[0]) <= half + tol)
        return EdgeInfo{EdgeTag::fault, 0};
      if (g.s0_half_length > 0)
        {
          const bool horizontal =
            (both(1, g.s0_half_width) || both(1, -g.s0_half_width)) &&
            std::abs(a[0]) <= g.s0_half_length + tol &&
            std::abs(b[0]) <= g.s0_half_length + tol;
          const bool vertical =
            (both(0, g.s0_half_length) || both(0, -g.s0_half_length)) &&
            std::abs(a[1]) <= g.s0_half_width + tol &&
            std::abs(b[1]) <= g.s0_half_width + tol;
          if (horizontal || vertical)
            return EdgeInfo{EdgeTag::energy_surface, 0};
        }
      return std::nullopt;
    }

    void
    build_geometry(const RectangleGeometry &g)
    {
      gmsh::model::add("fracas");
      const int domain = gmsh::model::occ::addRectangle(
        g.x_min, g.y_min, 0, g.x_max - g.x_min, g.y_max - g.y_min);
      gmsh::vectorpair tools;
      if (g.fault_length > 0)
        {
          const int p1 =
            gmsh::model::occ::addPoint(-0.5 * g.fault_length, 0, 0);
          const int p2 = gmsh::model::occ::addPoint(0.5 * g.fault_length, 0, 0);
          tools.push_back({1, gmsh::model::occ::addLine(p1, p2)});
        }
      if (g.s0_half_length > 0)
        tools.push_back({2,
                         gmsh::model::occ::addRectangle(-g.s0_half_length,
                                                        -g.s0_half_width,
                                                        0,
                                                        2 * g.s0_half_length,
                                                        2 * g.s0_half_width)});
      if (!tools.empty())
        {
          gmsh::vectorpair              out;
          std::vector<gmsh::vectorpair> out_map;
          gmsh::model::occ::fragment({{2, domain}}, tools, out, out_map);
        }
      gmsh::model::occ::synchronize();
    }

    void
    set_size_field(const RectangleGeometry &g)
    {
      const int field = 1;
      gmsh::model::mesh::field::add("MathEval", field);
      gmsh::model::mesh::field::setString(field, "F", size_field_expression(g));
      gmsh::model::mesh::field::setAsBackgroundMesh(field);
      gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
      gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
      gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
      gmsh::option::setNumber("Mesh.Algorithm",
                              g.algorithm == "delaunay"  ? 5 :
                              g.algorithm == "meshadapt" ? 1 :
                                                           6);
      gmsh::option::setNumber("Mesh.RandomSeed", 1);
    }
  } // namespace

  std::string
  size_field_expression(const RectangleGeometry &g)
  {
    // Distance to the fault segment, then h_fault inside the band, growing
    // linearly with the distance beyond it, capped at h_far.
    std::ostringstream expr;
    expr.precision(17);
    const double half = 0.5 * g.fault_length;
    expr << "Min(" << g.h_far << ", " << g.h_fault << " + "
         << g.size_growth_rate << " * Max(0, Sqrt(Max(Fabs(x) - " << half
         << ", 0)^2 + y^2) - " << g.band_half_width << "))";
    return expr.str();
  }

  namespace
  {
    const char *side_name[4] = {"left", "right", "bottom", "top"};

    /**
     * Physical groups named as read_msh_file expects, so that a saved mesh
     * reads back the same: curves by the class of their first edge.
     */
    void
    add_physical_groups(const std::map<int, EdgeInfo> &curve_class)
    {
      std::map<std::string, std::vector<int>> groups;
      for (const auto &[curve, info] : curve_class)
        groups[info.tag == EdgeTag::fault ? "fault" :
               info.tag == EdgeTag::energy_surface ?
                                            "S0" :
                                            side_name[info.boundary_id]]
          .push_back(curve);
      int tag = 1;
      for (const auto &[name, curves] : groups)
        gmsh::model::setPhysicalName(
          1, gmsh::model::addPhysicalGroup(1, curves, tag++), name);
      gmsh::vectorpair surfaces;
      gmsh::model::getEntities(surfaces, 2);
      std::vector<int> surface_tags;
      for (const auto &entry : surfaces)
        surface_tags.push_back(entry.second);
      gmsh::model::setPhysicalName(
        2, gmsh::model::addPhysicalGroup(2, surface_tags), "domain");
    }
  } // namespace

  MeshData
  generate_rectangle(const RectangleGeometry &g, const std::string &save_as)
  {
    GmshSession session;
    build_geometry(g);
    set_size_field(g);
    gmsh::model::mesh::generate(2);

    std::unordered_map<std::size_t, unsigned int> index_of_node;
    MeshData mesh = extract_triangles(index_of_node);

    gmsh::vectorpair        curves;
    std::map<int, EdgeInfo> curve_class;
    gmsh::model::getEntities(curves, 1);
    for (const auto &[dim, curve] : curves)
      for (const Edge &edge : curve_edges(curve, index_of_node))
        if (const auto info = classify(g,
                                       mesh.vertices[edge.first],
                                       mesh.vertices[edge.second]))
          {
            mesh.tagged_edges[edge] = *info;
            curve_class.emplace(curve, *info);
          }
    if (!save_as.empty())
      {
        add_physical_groups(curve_class);
        gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
        gmsh::write(save_as);
      }
    return mesh;
  }

  MeshData
  read_msh_file(const std::string &file_name)
  {
    if (!std::ifstream(file_name))
      throw InputError("Mesh/File name: cannot open <" + file_name + ">.");
    GmshSession session;
    try
      {
        gmsh::open(file_name);
      }
    catch (...)
      {
        throw InputError("Mesh/File name: gmsh could not read <" + file_name +
                         ">.");
      }
    std::unordered_map<std::size_t, unsigned int> index_of_node;
    MeshData mesh = extract_triangles(index_of_node);

    gmsh::vectorpair groups;
    gmsh::model::getPhysicalGroups(groups, 1);
    for (const auto &[dim, group] : groups)
      {
        std::string name;
        gmsh::model::getPhysicalName(dim, group, name);
        EdgeInfo info{EdgeTag::boundary, static_cast<unsigned int>(group)};
        for (unsigned int side = 0; side < 4; ++side)
          if (name == side_name[side])
            info.boundary_id = side;
        if (name == "fault")
          info = EdgeInfo{EdgeTag::fault, 0};
        else if (name == "S0")
          info = EdgeInfo{EdgeTag::energy_surface, 0};
        std::vector<int> entities;
        gmsh::model::getEntitiesForPhysicalGroup(dim, group, entities);
        for (const int curve : entities)
          for (const Edge &edge : curve_edges(curve, index_of_node))
            mesh.tagged_edges[edge] = info;
      }
    return mesh;
  }
} // namespace fracas::mesh
