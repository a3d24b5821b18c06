// tin build INPUT -o OUTPUT: a point file to a TIN mesh in one batch.
#include <algorithm>
#include <chrono>
#include <set>
#include <cstdio>
#include <iostream>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "geographic_options.hpp"
#include "json_writer.hpp"
#include "line_numbers.hpp"
#include "mesh_export.hpp"
#include "point_input_options.hpp"
#include "progress.hpp"
#include "tin/triangulation.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/point_input.hpp"

namespace tin::cli {

const char* const kBuildUsage =
    "usage: tin build INPUT... -o OUTPUT [options]\n"
    "  INPUT...           point files, merged in the order given; the format by extension or --format\n"
    "                     ('-' reads standard input: xyz unless --format names another)\n"
    "  -o, --output FILE  the TIN: .off, .ply (binary), .obj, .xml (LandXML) or .gpkg\n"
    "                     (written to a temporary file, then renamed)\n"
    "  --output-format NAME  off, ply, ply-ascii, obj, landxml or gpkg, whatever the extension\n"
    "  --ascii, --ply-ascii  write PLY as ASCII (default: binary little-endian)\n"
    "  --quiet            no messages on standard error\n"
    "  --locate METHOD    walk (default: the fastest exact build), dag (history DAG) or bucket\n"
    "                     (conflict lists), the paper's methods\n"
    "  --order ORDER      random, given (file order) or spatial (BRIO along a Hilbert curve);\n"
    "                     default: random for dag and bucket, spatial for walk\n"
    "  --seed N           seed of the random orders (default 1)\n"
    "  --threads N        threads for the walk's spatial build (default 0: every core); with two or\n"
    "                     more, 32768 points or more are built as two halves at once. The output\n"
    "                     is the same file whatever the threads, locate method, order or seed\n"
    "  --duplicates POLICY  points with equal x and y: keep-first (default; the others reported),\n"
    "                     keep-last (the last one's z), average (the mean z of all) or error\n"
    "  --stats            print statistics as one JSON object on stdout\n"
    "input options:\n";

namespace {

// The usage with the coordinate-frame options.
std::string build_usage() { return std::string(kBuildUsage) + kPointInputUsage + kGeographicUsage; }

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

// The merged points of all inputs, and where each input's points start, so
// that a message can name the file and line of any point.
struct MergedInput {
  std::vector<std::filesystem::path> paths;
  std::vector<std::size_t> first_point;  // per input, into table
  io::PointTable table;
  LineNumbers lines;  // The table's source_line, once no reader appends to it.

  std::size_t input_of(std::size_t point) const {
    const auto after = std::upper_bound(first_point.begin(), first_point.end(), point);
    return static_cast<std::size_t>(after - first_point.begin()) - 1;
  }
  std::string path_of(std::size_t point) const { return paths[input_of(point)].string(); }
  std::string where(std::size_t point) const {
    return path_of(point) + ":" + std::to_string(lines[point]);
  }
};

// Gives a column's memory back (clear() keeps it).
template <class T>
void release(std::vector<T>& column) {
  std::vector<T>().swap(column);
}

enum class DuplicatePolicy { keep_first, keep_last, average, error };

DuplicatePolicy parse_duplicates(const std::string& name) {
  if (name == "keep-first") return DuplicatePolicy::keep_first;
  if (name == "keep-last") return DuplicatePolicy::keep_last;
  if (name == "average") return DuplicatePolicy::average;
  if (name == "error") return DuplicatePolicy::error;
  throw UsageError("--duplicates takes keep-first, keep-last, average or error, not '" + name + "'");
}

// The build allocates a few arrays of n entries and frees them as it goes
// (the parsed records, the halves' sequences). glibc raises its mmap
// threshold to the size of each large block freed, up to 32 MiB, so the next
// arrays below that size come from its heaps, where freed memory stays
// resident: at 10^6 points 10 MiB stayed so in the second thread's heap,
// a tenth of the peak. A fixed threshold keeps every large array mapped on
// its own, returned to the system when freed.
void return_large_blocks_when_freed() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 128 * 1024);
#endif
}

// "line 2" when both points are in the same file, else "other.xyz:2".
std::string other_point(const MergedInput& in, std::size_t point, std::size_t other) {
  if (in.input_of(point) == in.input_of(other)) return "line " + std::to_string(in.lines[other]);
  return in.where(other);
}

}  // namespace

int build_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(build_usage().c_str(), stdout);
    return 0;
  }
  return_large_blocks_when_freed();
  std::set<std::string> valued = point_input_option_names();
  valued.insert({"output", "locate", "order", "seed", "threads", "duplicates", "output-format"});
  const Arguments args(expand_optional_utm_zone(raw), with_geographic_valued_options(valued),
                       with_geographic_flags({"stats", "ascii", "ply-ascii", "quiet"}));
  const bool quiet = args.flag("quiet");
  const GeographicOptions geographic = parse_geographic_options(args);
  if (args.positional().empty()) throw UsageError("expected an INPUT file\n" + build_usage());
  const auto output_arg = args.value("output");
  if (!output_arg) throw UsageError("missing -o OUTPUT\n" + build_usage());
  const std::filesystem::path output = *output_arg;
  const std::string locate_name = args.value_or("locate", "walk");
  Options options;
  options.locate = parse_locate(locate_name);
  options.seed = args.unsigned_value_or("seed", 1);
  const std::uint64_t threads = args.unsigned_value_or("threads", 0);
  if (threads > 1024) throw UsageError("option --threads takes 0 (every core) to 1024, not " + std::to_string(threads));
  options.build_threads = static_cast<unsigned>(threads);
  options.record_changes = false;  // Nobody watches a batch build,
  options.max_versions = 0;        // and nobody undoes it.
  const InsertionOrder order = args.value("order") ? parse_order(*args.value("order")) : InsertionOrder::automatic;
  const DuplicatePolicy duplicate_policy = parse_duplicates(args.value_or("duplicates", "keep-first"));
  // Fail before any work.
  const io::MeshFormat format = output_mesh_format(output, args.value("output-format"), ascii_requested(args));
  io::PointReadOptions read_options = point_read_options(args);
  // Ids and descriptions only for the formats that keep them.
  if (!io::holds_point_attributes(format)) read_options.attributes = io::PointAttributes::skip;
  for (const std::string& input : args.positional())
    if (input != "-") io::resolve_point_format(input, read_options);  // An unknown extension fails before any work too.

  const auto read_start = Clock::now();
  MergedInput in;
  for (const std::string& input : args.positional()) {
    in.paths.push_back(input);
    in.first_point.push_back(in.table.size());
    io::PointTable table = input == "-" ? io::read_point_stream(std::cin, "standard input", read_options)
                                        : io::read_point_table(input, read_options);
    if (in.paths.size() == 1)
      in.table = std::move(table);
    else
      io::append_points(in.table, std::move(table));
  }
  io::PointTable& points = in.table;
  const std::size_t point_count = points.size();  // The columns are released one by one below.
  std::vector<Point2> xy(point_count);
  if (!geographic.active) {
    for (std::size_t i = 0; i < point_count; ++i) xy[i] = {points.x[i], points.y[i]};
    // The triangulation keeps the coordinates bit for bit, and the output
    // takes them from there: the columns' memory can go.
    release(points.x);
    release(points.y);
  }
  const double read_s = seconds_since(read_start);

  // Geographic or normalized input: triangulate the frame's working coordinates.
  const auto project_start = Clock::now();
  const std::optional<io::FittedFrame> fitted = fit_frame(geographic, points, in.paths.front());
  if (fitted)
    for (std::size_t i = 0; i < point_count; ++i) xy[i] = {fitted->working.x[i], fitted->working.y[i]};
  in.lines = LineNumbers(std::move(points.source_line));
  const double project_s = seconds_since(project_start);

  const auto triangulate_start = Clock::now();
  Triangulation tin(options);
  Progress progress("triangulate", quiet);
  // The core takes the arrays over and permutes them into its own, instead of
  // copying them while they stay alive (24 bytes per point at the peak). The
  // z column goes with them unless merging duplicates or the frame's output
  // still reads the input's z.
  const bool z_read_later = fitted || duplicate_policy == DuplicatePolicy::keep_last ||
                            duplicate_policy == DuplicatePolicy::average;
  std::vector<double> z = z_read_later ? points.z : std::exchange(points.z, {});
  BatchResult batch = tin.insert_batch(std::move(xy), std::move(z), order, [&](std::size_t done, std::size_t total) {
    progress.update(done, total);
  });
  progress.finish();
  const double triangulate_s = seconds_since(triangulate_start);

  // The first point of each vertex; for keep-last and average, the z that
  // the vertex gets in the output.
  std::vector<std::size_t> first_of_vertex;
  std::vector<double> z_of_vertex;
  std::vector<std::uint32_t> points_of_vertex;
  if (!batch.duplicates.empty()) {
    first_of_vertex.assign(tin.vertex_slot_count(), 0);
    for (std::size_t i = point_count; i-- > 0;) first_of_vertex[batch.vertex_of_input[i].value()] = i;
    if (duplicate_policy == DuplicatePolicy::keep_last || duplicate_policy == DuplicatePolicy::average) {
      z_of_vertex.assign(tin.vertex_slot_count(), 0.0);
      points_of_vertex.assign(tin.vertex_slot_count(), 0);
      for (std::size_t i = 0; i < point_count; ++i) {
        const std::uint32_t v = batch.vertex_of_input[i].value();
        z_of_vertex[v] = duplicate_policy == DuplicatePolicy::keep_last ? points.z[i] : z_of_vertex[v] + points.z[i];
        ++points_of_vertex[v];
      }
      if (duplicate_policy == DuplicatePolicy::average)
        for (std::size_t v = 0; v < z_of_vertex.size(); ++v)
          if (points_of_vertex[v] > 1) z_of_vertex[v] /= points_of_vertex[v];
    }
  }
  const char* const fate = duplicate_policy == DuplicatePolicy::keep_first  ? "ignored (the first is kept)"
                           : duplicate_policy == DuplicatePolicy::keep_last ? "replaces it (the last is kept)"
                                                                             : "averaged with it (mean z)";
  for (std::size_t k = 0; k < batch.duplicates.size(); ++k) {
    const DuplicatePoint& d = batch.duplicates[k];
    const std::size_t first = first_of_vertex[d.kept.value()];
    if (duplicate_policy == DuplicatePolicy::error)
      throw io::ParseError(in.path_of(d.input_index), in.lines[d.input_index],
                           "duplicate point: same x and y as " + other_point(in, d.input_index, first));
    if (k < 10 && !quiet)
      std::fprintf(stderr, "tin build: %s: duplicate of %s %s\n", in.where(d.input_index).c_str(),
                   other_point(in, d.input_index, first).c_str(), fate);
  }
  if (batch.duplicates.size() > 10 && !quiet)
    std::fprintf(stderr, "tin build: %zu duplicate points in all\n", batch.duplicates.size());

  if (!fitted) release(points.z);  // The vertices have their z, and z_of_vertex the merged ones.

  // The writers take the triangulation over; the statistics are read first.
  const Statistics stats = tin.statistics();
  const std::size_t hull_vertices = args.flag("stats") ? tin.convex_hull().size() : 0;

  const auto write_start = Clock::now();
  // Vertices in input order (the first of equal points), so that vertex i of
  // the mesh is the i-th distinct point of the file.
  std::vector<bool> repeated(point_count, false);
  for (const DuplicatePoint& d : batch.duplicates) repeated[d.input_index] = true;
  std::vector<VertexId> vertex_order;
  std::vector<std::size_t> input_of_vertex;  // Only the frame and the points' attributes read it.
  const bool mesh_copy = fitted || io::holds_point_attributes(format);
  vertex_order.reserve(point_count - batch.duplicates.size());
  if (mesh_copy) input_of_vertex.reserve(vertex_order.capacity());
  for (std::size_t i = 0; i < point_count; ++i) {
    if (repeated[i]) continue;
    vertex_order.push_back(batch.vertex_of_input[i]);
    if (mesh_copy) input_of_vertex.push_back(i);
  }
  std::size_t vertex_count = 0, triangle_count = 0;
  if (mesh_copy) {
    io::Mesh mesh = export_mesh(std::move(tin), vertex_order);
    if (fitted)
      set_output_coordinates(mesh, input_of_vertex, points, in.lines, geographic, fitted->frame, in.paths.front());
    if (!z_of_vertex.empty())
      for (std::size_t k = 0; k < vertex_order.size(); ++k) mesh.vertices[k][2] = z_of_vertex[vertex_order[k].value()];
    // The input's point ids, descriptions and CRS, for the formats that hold them.
    if (io::holds_point_attributes(format))
      attach_point_attributes(mesh, input_of_vertex, points.id, points.description, points.crs_wkt);
    io::write_mesh(output, mesh.view(), format);
    vertex_count = mesh.vertices.size(), triangle_count = mesh.triangles.size();
  } else {
    // OFF, PLY and OBJ straight from the triangulation, without a copy. The
    // line numbers served the messages above: the write needs the vertices only.
    release(batch.vertex_of_input);
    const TriangulationMesh mesh(std::move(tin), vertex_order, z_of_vertex);
    io::write_mesh(output, mesh, format);
    vertex_count = mesh.vertex_count(), triangle_count = mesh.triangle_count();
  }
  if (fitted) io::write_frame_file(frame_path_for(output), fitted->frame);
  const double write_s = seconds_since(write_start);

  if (!quiet)
    std::fprintf(stderr, "tin build: wrote %s: %zu vertices, %zu triangles\n", output.string().c_str(),
                 vertex_count, triangle_count);
  if (args.flag("stats")) {
    const Statistics& s = stats;
    JsonWriter json(std::cout, JsonWriter::Layout::one_line);
    json.begin_object()
        .field("input", args.positional().front())
        .field("inputs", std::uint64_t(args.positional().size()))
        .field("output", output.string())
        .field("points_read", std::uint64_t(point_count))
        .field("vertices", std::uint64_t(vertex_count))
        .field("triangles", std::uint64_t(triangle_count))
        .field("hull_vertices", std::uint64_t(hull_vertices))
        .field("duplicates", std::uint64_t(batch.duplicates.size()))
        .field("locate", locate_name)
        .field("order", order_name(order, options.locate))
        .field("seed", options.seed)
        .field("seam_points", s.seam_points)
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
