// tin verify POINTS TIN: is the TIN the Delaunay triangulation of the points?
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <string>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "delaunay_verification.hpp"
#include "json_writer.hpp"
#include "progress.hpp"
#include "point_input_options.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/point_input.hpp"

namespace tin::cli {

const char* const kVerifyUsage =
    "usage: tin verify POINTS TIN [options]\n"
    "  POINTS                the point file the TIN was built from (any format tin build reads;\n"
    "                        the input options of tin build apply)\n"
    "  TIN                   .off, .ply, .obj, .xml (LandXML), .gpkg\n"
    "  --input-format NAME   the TIN's format whatever its extension\n"
    "  --json, --stats       the report as one JSON object on standard output\n"
    "  --quiet               no report and no progress: the exit status only\n"
    "Compares the TIN with CGAL's Delaunay triangulation of the points (exact predicates):\n"
    "the vertex set (exact x, y and z; repeated points count once, the first z), the hull,\n"
    "the triangle count, the orientation of every triangle and the exact empty-circle test\n"
    "across every interior edge. Cocircular points have several Delaunay triangulations:\n"
    "when the TIN's triangles are CGAL's the report says 'identical to CGAL', otherwise a\n"
    "TIN that passes every check is 'Delaunay (ties broken differently from CGAL)'.\n"
    "exit status: 0 the TIN is a Delaunay triangulation of the points,\n"
    "             3 it is not (the report says what differs),\n"
    "             1 bad input (unreadable file), 2 bad command line\n";

namespace {

void json_report(const verify::VerificationReport& r, bool matched) {
  JsonWriter json(std::cout, JsonWriter::Layout::one_line);
  json.begin_object()
      .field("matched", matched)
      .field("identical_to_cgal", r.identical_to_cgal)
      .field("distinct_points", std::uint64_t(r.distinct_points))
      .field("missing_vertices", std::uint64_t(r.missing_vertices))
      .field("extra_vertices", std::uint64_t(r.extra_vertices))
      .field("repeated_vertices", std::uint64_t(r.repeated_vertices))
      .field("elevation_mismatches", std::uint64_t(r.elevation_mismatches))
      .field("unused_vertices", std::uint64_t(r.unused_vertices))
      .field("clockwise_triangles", std::uint64_t(r.clockwise_triangles))
      .field("degenerate_triangles", std::uint64_t(r.degenerate_triangles))
      .field("repeated_edges", std::uint64_t(r.repeated_edges))
      .field("hull_edges_expected", std::uint64_t(r.hull_edges_expected))
      .field("hull_edges_found", std::uint64_t(r.hull_edges_found))
      .field("hull_edges_differing", std::uint64_t(r.hull_edges_differing))
      .field("triangles_expected", std::uint64_t(r.triangles_expected))
      .field("triangles_found", std::uint64_t(r.triangles_found))
      .field("interior_edges", std::uint64_t(r.interior_edges))
      .field("non_delaunay_edges", std::uint64_t(r.non_delaunay_edges))
      .field("cocircular_edges", std::uint64_t(r.cocircular_edges));
  json.key("differences").begin_array();
  for (const std::string& e : r.examples) json.value(e);
  json.end_array();
  json.end_object();
}

void text_report(const std::string& tin, const verify::VerificationReport& r) {
  const auto line = [](const char* what, bool ok, const std::string& detail) {
    std::cout << "  " << (ok ? "ok       " : "DIFFERS  ") << what << ": " << detail << '\n';
  };
  std::cout << "tin verify: " << tin << '\n';
  line("vertices", r.missing_vertices + r.extra_vertices + r.repeated_vertices + r.elevation_mismatches == 0,
       std::to_string(r.distinct_points) + " distinct points; " + std::to_string(r.missing_vertices) + " missing, " +
           std::to_string(r.extra_vertices) + " extra, " + std::to_string(r.repeated_vertices) + " repeated, " +
           std::to_string(r.elevation_mismatches) + " with another elevation, " + std::to_string(r.unused_vertices) +
           " in no triangle");
  line("triangles", r.clockwise_triangles + r.degenerate_triangles + r.repeated_edges == 0 && r.unused_vertices == 0,
       std::to_string(r.clockwise_triangles) + " clockwise, " + std::to_string(r.degenerate_triangles) +
           " degenerate, " + std::to_string(r.repeated_edges) + " edges repeated");
  line("hull", r.hull_edges_differing == 0,
       std::to_string(r.hull_edges_found) + " boundary edges, " + std::to_string(r.hull_edges_expected) +
           " on the convex hull, " + std::to_string(r.hull_edges_differing) + " differing");
  line("count", r.triangles_found == r.triangles_expected,
       std::to_string(r.triangles_found) + " triangles, " + std::to_string(r.triangles_expected) + " expected");
  line("empty circles", r.non_delaunay_edges == 0,
       std::to_string(r.interior_edges) + " interior edges, " + std::to_string(r.non_delaunay_edges) +
           " not Delaunay, " + std::to_string(r.cocircular_edges) + " cocircular (ties)");
  for (const std::string& e : r.examples) std::cout << "  - " << e << '\n';
  if (!r.matched())
    std::cout << "result: NOT the Delaunay triangulation of the points\n";
  else if (r.identical_to_cgal)
    std::cout << "result: identical to CGAL's Delaunay triangulation\n";
  else
    std::cout << "result: Delaunay (every edge locally Delaunay, same vertices, hull and count as CGAL;\n"
                 "        ties among cocircular points broken differently from CGAL)\n";
}

}  // namespace

int verify_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kVerifyUsage, stdout);
    std::fputs(kPointInputUsage, stdout);
    return 0;
  }
  std::set<std::string> valued = point_input_option_names();
  valued.insert("input-format");
  const Arguments args(raw, valued, {"json", "stats", "quiet"});
  if (args.positional().size() != 2) throw UsageError(std::string("expected POINTS and TIN\n") + kVerifyUsage);
  const std::filesystem::path points_path = args.positional()[0], tin_path = args.positional()[1];
  const io::MeshFormat format = input_mesh_format(tin_path, args.value("input-format"));
  const bool quiet = args.flag("quiet");

  const io::PointTable table = io::read_point_table(points_path, point_read_options(args));
  std::vector<std::array<double, 3>> points(table.size());
  for (std::size_t i = 0; i < table.size(); ++i) points[i] = {table.x[i], table.y[i], table.z[i]};
  const io::Mesh mesh = io::read_mesh(tin_path, format);

  Progress progress("verify", quiet);
  const verify::VerificationReport report =
      verify::verify_delaunay(points, mesh.view(), [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();

  const bool matched = report.matched();
  if (args.flag("json") || args.flag("stats")) json_report(report, matched);
  else if (!quiet) text_report(tin_path.string(), report);
  return matched ? 0 : 3;
}

}  // namespace tin::cli
