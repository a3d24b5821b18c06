// tin info TIN: the size, extent and shape measures of a TIN file.
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "json_writer.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/mesh_statistics.hpp"
#include "tin_io/number_format.hpp"

namespace tin::cli {

const char* const kInfoUsage =
    "usage: tin info TIN [options]\n"
    "  TIN                   .off, .ply, .obj, .xml (LandXML), .gpkg\n"
    "  --input-format NAME   the format whatever the extension\n"
    "  --json, --stats       one JSON object instead of text\n"
    "Prints on standard output: points, triangles, extent, elevation range, planimetric\n"
    "and surface area, minimum angle (degrees, in the plane), hull length (boundary edges).\n"
    "exit status: 0 done, 1 bad input, 2 bad command line\n";

int info_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kInfoUsage, stdout);
    return 0;
  }
  const Arguments args(raw, {"input-format"}, {"json", "stats"});
  if (args.positional().size() != 1) throw UsageError(std::string("expected one TIN\n") + kInfoUsage);
  const std::filesystem::path input = args.positional()[0];
  const io::Mesh mesh = io::read_mesh(input, input_mesh_format(input, args.value("input-format")));
  const io::MeshStatistics s = io::mesh_statistics(mesh.view());

  if (args.flag("json") || args.flag("stats")) {
    JsonWriter json(std::cout, JsonWriter::Layout::one_line);
    json.begin_object()
        .field("file", input.string())
        .field("points", std::uint64_t(s.vertices))
        .field("triangles", std::uint64_t(s.triangles))
        .field("min_x", s.min_xy[0])
        .field("min_y", s.min_xy[1])
        .field("max_x", s.max_xy[0])
        .field("max_y", s.max_xy[1])
        .field("min_z", s.min_z)
        .field("max_z", s.max_z)
        .field("planimetric_area", s.planimetric_area)
        .field("surface_area", s.surface_area)
        .field("minimum_angle_degrees", s.minimum_angle_degrees)
        .field("hull_edges", std::uint64_t(s.boundary_edges))
        .field("hull_length", s.hull_length)
        .field("has_ids", !mesh.vertex_ids.empty())
        .field("has_descriptions", !mesh.vertex_descriptions.empty())
        .field("crs", mesh.crs_wkt);
    json.end_object();
    return 0;
  }
  const auto d = [](double v) { return io::format_double(v); };
  std::cout << "file:              " << input.string() << '\n'
            << "points:            " << s.vertices << '\n'
            << "triangles:         " << s.triangles << '\n'
            << "extent x:          " << d(s.min_xy[0]) << " .. " << d(s.max_xy[0]) << '\n'
            << "extent y:          " << d(s.min_xy[1]) << " .. " << d(s.max_xy[1]) << '\n'
            << "elevation:         " << d(s.min_z) << " .. " << d(s.max_z) << '\n'
            << "planimetric area:  " << d(s.planimetric_area) << '\n'
            << "surface area:      " << d(s.surface_area) << '\n'
            << "minimum angle:     " << d(s.minimum_angle_degrees) << " degrees\n"
            << "hull length:       " << d(s.hull_length) << " (" << s.boundary_edges << " edges)\n"
            << "ids:               " << (mesh.vertex_ids.empty() ? "no" : "yes") << '\n'
            << "descriptions:      " << (mesh.vertex_descriptions.empty() ? "no" : "yes") << '\n'
            << "crs:               " << (mesh.crs_wkt.empty() ? "unknown" : mesh.crs_wkt) << '\n';
  return 0;
}

}  // namespace tin::cli
