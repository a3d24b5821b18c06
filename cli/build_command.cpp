// tin build INPUT -o OUTPUT: a point file to a TIN mesh in one batch.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <string>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "geographic_options.hpp"
#include "json_writer.hpp"
#include "mesh_export.hpp"
#include "tin/triangulation.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/point_reader.hpp"

namespace tin::cli {

const char* const kBuildUsage =
    "usage: tin build INPUT -o OUTPUT [options]\n"
    "  INPUT              text, one point per line: x y [z], blanks or commas, '#' comments\n"
    "  -o, --output FILE  the TIN: .off, .ply or .obj (written to a temporary file, then renamed)\n"
    "  --locate METHOD    dag (history DAG, default), bucket (conflict lists) or walk\n"
    "  --order ORDER      random, given (file order) or spatial (BRIO along a Hilbert curve);\n"
    "                     default: random for dag and bucket, spatial for walk\n"
    "  --seed N           seed of the random orders (default 1)\n"
    "  --duplicates POLICY  keep-first (default: keep the first, report the others) or error\n"
    "  --stats            print statistics as one JSON object on stdout\n";

namespace {

// The usage with the coordinate-frame options.
std::string build_usage() { return std::string(kBuildUsage) + kGeographicUsage; }

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

InsertionOrder parse_order(const std::string& name) {
  if (name == "random") return InsertionOrder::random;
  if (name == "given") return InsertionOrder::given;
  if (name == "spatial") return InsertionOrder::spatial;
  throw UsageError("--order takes random, given or spatial, not '" + name + "'");
}

const char* order_name(InsertionOrder order, LocateMethod method) {
  switch (order) {
    case InsertionOrder::random: return "random";
    case InsertionOrder::given: return "given";
    case InsertionOrder::spatial: return "spatial";
    default: return method == LocateMethod::walk ? "spatial" : "random";
  }
}

}  // namespace

int build_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(build_usage().c_str(), stdout);
    return 0;
  }
  const Arguments args(expand_optional_utm_zone(raw),
                       with_geographic_valued_options({"output", "locate", "order", "seed", "duplicates"}),
                       with_geographic_flags({"stats"}));
  const GeographicOptions geographic = parse_geographic_options(args);
  if (args.positional().size() != 1) throw UsageError("expected one INPUT file\n" + build_usage());
  const std::filesystem::path input = args.positional()[0];
  const auto output_arg = args.value("output");
  if (!output_arg) throw UsageError("missing -o OUTPUT\n" + build_usage());
  const std::filesystem::path output = *output_arg;
  const std::string locate_name = args.value_or("locate", "dag");
  Options options;
  options.locate = parse_locate(locate_name);
  options.seed = args.unsigned_value_or("seed", 1);
  options.record_changes = false;  // Nobody watches a batch build,
  options.max_versions = 0;        // and nobody undoes it.
  const InsertionOrder order = args.value("order") ? parse_order(*args.value("order")) : InsertionOrder::automatic;
  const std::string duplicate_policy = args.value_or("duplicates", "keep-first");
  if (duplicate_policy != "keep-first" && duplicate_policy != "error")
    throw UsageError("--duplicates takes keep-first or error, not '" + duplicate_policy + "'");
  const io::MeshFormat format = output_format(output);  // Fail before any work.

  const auto read_start = Clock::now();
  const std::vector<io::PointRecord> records = io::read_points(input);
  std::vector<Point2> xy(records.size());
  std::vector<double> z(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) xy[i] = {records[i].x, records[i].y}, z[i] = records[i].z;
  const double read_s = seconds_since(read_start);

  // Geographic or normalized input: triangulate the frame's working coordinates.
  const auto project_start = Clock::now();
  const io::PointTable table = geographic.active ? point_table_from_records(records) : io::PointTable{};
  const std::optional<io::FittedFrame> fitted = fit_frame(geographic, table, input.string());
  if (fitted)
    for (std::size_t i = 0; i < xy.size(); ++i) xy[i] = {fitted->working.x[i], fitted->working.y[i]};
  const double project_s = seconds_since(project_start);

  const auto triangulate_start = Clock::now();
  Triangulation tin(options);
  const BatchResult batch = tin.insert_batch(xy, z, order);
  const double triangulate_s = seconds_since(triangulate_start);

  std::vector<std::size_t> line_of_vertex;  // The line of each vertex's first point.
  if (!batch.duplicates.empty()) {
    line_of_vertex.assign(tin.vertex_slot_count(), 0);
    for (std::size_t i = records.size(); i-- > 0;) line_of_vertex[batch.vertex_of_input[i].value()] = records[i].line;
  }
  for (std::size_t k = 0; k < batch.duplicates.size(); ++k) {
    const DuplicatePoint& d = batch.duplicates[k];
    const std::size_t line = records[d.input_index].line;
    const std::size_t kept_line = line_of_vertex[d.kept.value()];
    if (duplicate_policy == "error")
      throw io::ParseError(input.string(), line,
                           "duplicate point: same x and y as line " + std::to_string(kept_line));
    if (k < 10)
      std::fprintf(stderr, "tin build: %s:%zu: duplicate of line %zu ignored (the first is kept)\n",
                   input.string().c_str(), line, kept_line);
  }
  if (batch.duplicates.size() > 10)
    std::fprintf(stderr, "tin build: %zu duplicate points ignored in all\n", batch.duplicates.size());

  const auto write_start = Clock::now();
  // Vertices in input order (the first of equal points), so that vertex i of
  // the mesh is the i-th distinct point of the file.
  std::vector<bool> repeated(records.size(), false);
  for (const DuplicatePoint& d : batch.duplicates) repeated[d.input_index] = true;
  std::vector<VertexId> vertex_order;
  std::vector<std::size_t> input_of_vertex;
  vertex_order.reserve(records.size() - batch.duplicates.size());
  for (std::size_t i = 0; i < records.size(); ++i)
    if (!repeated[i]) vertex_order.push_back(batch.vertex_of_input[i]), input_of_vertex.push_back(i);
  io::Mesh mesh = export_mesh(tin, vertex_order);
  if (fitted) set_output_coordinates(mesh, input_of_vertex, table, geographic, fitted->frame, input.string());
  io::write_mesh(output, mesh.view(), format);
  if (fitted) io::write_frame_file(frame_path_for(output), fitted->frame);
  const double write_s = seconds_since(write_start);

  std::fprintf(stderr, "tin build: wrote %s: %zu vertices, %zu triangles\n", output.string().c_str(),
               mesh.vertices.size(), mesh.triangles.size());
  if (args.flag("stats")) {
    const Statistics& s = tin.statistics();
    JsonWriter json(std::cout, JsonWriter::Layout::one_line);
    json.begin_object()
        .field("input", input.string())
        .field("output", output.string())
        .field("points_read", std::uint64_t(records.size()))
        .field("vertices", std::uint64_t(mesh.vertices.size()))
        .field("triangles", std::uint64_t(mesh.triangles.size()))
        .field("hull_vertices", std::uint64_t(tin.convex_hull().size()))
        .field("duplicates", std::uint64_t(batch.duplicates.size()))
        .field("locate", locate_name)
        .field("order", order_name(order, options.locate))
        .field("seed", options.seed)
        .field("edge_swaps", s.edge_swaps)
        .field("edge_splits", s.edge_splits)
        .field("point_moves", s.point_moves)
        .field("point_moves_per_point", s.insertions ? double(s.point_moves) / double(s.insertions) : 0.0)
        .field("triangles_created", s.triangles_created)
        .field("dag_nodes", s.dag_nodes)
        .field("dag_depth", s.dag_depth)
        .field("read_s", read_s)
        .field("project_s", project_s)
        .field("triangulate_s", triangulate_s)
        .field("write_s", write_s);
    if (fitted) write_frame_json(json.key("frame"), fitted->frame);
    json.end_object();
  }
  return 0;
}

}  // namespace tin::cli
