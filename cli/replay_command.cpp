// tin replay SCRIPT -o OUTPUT [--base POINTS]: applies an edit script of
// additions, removals, undos and redos, then writes the TIN like tin build.
// The whole script is checked before anything is written: a bad line stops
// the run with its line number and text, and no output appears.
#include <chrono>
#include <cstdio>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "edit_script.hpp"
#include "id_table.hpp"
#include "json_writer.hpp"
#include "mesh_export.hpp"
#include "point_input_options.hpp"
#include "tin/triangulation.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/number_format.hpp"
#include "tin_io/point_input.hpp"

namespace tin::cli {

const char* const kReplayUsage =
    "usage: tin replay SCRIPT -o OUTPUT [options]\n"
    "  SCRIPT             one command a line ('#' comments):\n"
    "                       add ID X Y Z | remove ID | undo [K] | redo [K]\n"
    "  -o, --output FILE  the TIN: .off, .ply or .obj (written to a temporary file, then renamed)\n"
    "  --base POINTS      start from these points, any format tin build reads (input options below);\n"
    "                     their ids are the file's point numbers (PNEZD, layers; a number used\n"
    "                     twice is an error), else line numbers\n"
    "  --locate METHOD    walk (default: each edit walks from a vertex near its point), dag or bucket\n"
    "  --seed N           seed of the random choices (default 1)\n"
    "  --stats            print statistics as one JSON object on stdout\n";

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

// The vertices a user id has named over time; at most one is live at once
// (an id removed and added again gets a new vertex; undo may revive the old).
// One lookup an edit in a flat table (id_table.hpp) that reads one slot for
// a short id and allocates nothing per id: a node-based hash map reads a
// bucket and a node (two cache misses at a million ids, a third of a
// replay's time) and mallocs a node per id; an ordered map costs about twenty
// scattered string comparisons a lookup. The slot holds the name's newest
// vertex too, so that the usual lookup (that vertex is the live one) reads
// no chain of handles.
class IdRegistry {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;
  // A name's newest vertex and its index in handles_ (kNone for both when
  // no vertex had the name yet).
  struct Newest {
    std::uint32_t handle = kNone;
    VertexId vertex = VertexId::none();
  };
  // A name's link to its newest vertex, valid until the next entry(); and
  // the name's entry number.
  struct Name {
    Newest* newest;
    std::uint32_t entry;
  };

  explicit IdRegistry(std::size_t expected_names) : names_(expected_names) { handles_.reserve(expected_names); }
  // The name `id`, made (with no vertex yet) when the id is new.
  Name entry(std::string_view id) {
    const auto [newest, entry] = names_.insert(id, Newest{});
    return {newest, entry};
  }
  // The newest-vertex link of `id`, or null when no vertex ever had it.
  const Newest* find(std::string_view id) const { return names_.find(id); }
  // A hint that `id` will be looked up soon.
  void prefetch(std::string_view id) const { names_.prefetch(id); }
  void name(Name name, VertexId v) {
    handles_.push_back({v, name.newest->handle});
    *name.newest = {static_cast<std::uint32_t>(handles_.size() - 1), v};
    if (entry_of_.size() <= v.value()) entry_of_.resize(v.value() + 1, kNone);
    entry_of_[v.value()] = name.entry;
  }
  // The name's live vertex, if one of its vertices is live.
  std::optional<VertexId> live(const Triangulation& tin, const Newest& newest) const {
    if (newest.handle == kNone) return std::nullopt;
    if (tin.is_live(newest.vertex)) return newest.vertex;
    for (std::uint32_t k = handles_[newest.handle].older; k != kNone; k = handles_[k].older)
      if (tin.is_live(handles_[k].vertex)) return handles_[k].vertex;
    return std::nullopt;
  }
  std::string id_of(VertexId v) const { return std::string(names_.key(entry_of_[v.value()])); }

 private:
  struct Handle {
    VertexId vertex;
    std::uint32_t older;  // The name's previous vertex, or kNone.
  };
  IdTable<Newest> names_;
  std::vector<Handle> handles_;
  std::vector<std::uint32_t> entry_of_;  // Per vertex: its name's entry number.
};

}  // namespace

int replay_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kReplayUsage, stdout);
    std::fputs("input options (--base):\n", stdout);
    std::fputs(kPointInputUsage, stdout);
    return 0;
  }
  std::set<std::string> valued = point_input_option_names();
  valued.insert({"output", "base", "locate", "seed"});
  const Arguments args(raw, valued, {"stats"});
  if (args.positional().size() != 1) throw UsageError(std::string("expected one SCRIPT file\n") + kReplayUsage);
  const std::filesystem::path script = args.positional()[0];
  const auto output_arg = args.value("output");
  if (!output_arg) throw UsageError(std::string("missing -o OUTPUT\n") + kReplayUsage);
  const std::filesystem::path output = *output_arg;
  const io::MeshFormat format = output_format(output);
  Options options;
  // The history DAG only when asked for: online edits are faster walking
  // from a grid of vertices (the TIN is the same either way).
  options.locate = parse_locate(args.value_or("locate", "walk"));
  options.seed = args.unsigned_value_or("seed", 1);
  options.record_changes = false;

  const auto read_start = Clock::now();
  const std::vector<EditCommand> commands = read_edit_script(script);
  io::PointTable base;
  if (const auto base_path = args.value("base")) base = io::read_point_table(*base_path, point_read_options(args));
  if (base.has_ids()) {
    // The script names base points by these ids: two points with one number
    // would make "remove 5" ambiguous.
    std::map<std::string_view, std::size_t> first_with_id;
    for (std::size_t i = 0; i < base.size(); ++i) {
      const auto [it, fresh] = first_with_id.emplace(base.id[i], i);
      if (!fresh)
        throw io::ParseError(*args.value("base"), base.source_line[i],
                             "point number '" + std::string(base.id[i]) + "' repeats line " +
                                 std::to_string(base.source_line[it->second]));
    }
  }
  const double read_s = seconds_since(read_start);

  const auto replay_start = Clock::now();
  Triangulation tin(options);
  // Names come from the base points and the adds (a removal names no new id).
  std::size_t adds_in_script = 0;
  for (const EditCommand& command : commands) adds_in_script += command.kind == EditCommand::Kind::add;
  IdRegistry ids(base.size() + adds_in_script);
  std::vector<VertexId> base_vertices;  // In file order, for the output.
  if (!base.empty()) {
    std::vector<Point2> xy(base.size());
    for (std::size_t i = 0; i < base.size(); ++i) xy[i] = {base.x[i], base.y[i]};
    const BatchResult batch = tin.insert_batch(xy, base.z);
    std::vector<bool> repeated(base.size(), false);
    for (const DuplicatePoint& d : batch.duplicates) {
      repeated[d.input_index] = true;
      std::fprintf(stderr, "tin replay: %s:%zu: duplicate point ignored (the first is kept)\n",
                   args.value("base")->c_str(), static_cast<std::size_t>(base.source_line[d.input_index]));
    }
    for (std::size_t i = 0; i < base.size(); ++i)
      if (!repeated[i]) {
        ids.name(ids.entry(base.has_ids() ? base.id[i] : std::to_string(base.source_line[i])),
                 batch.vertex_of_input[i]);
        base_vertices.push_back(batch.vertex_of_input[i]);
      }
  }
  std::uint64_t adds = 0, removes = 0, undos = 0, redos = 0;
  constexpr std::size_t kIdAhead = 6;
  for (std::size_t at = 0; at < commands.size(); ++at) {
    const EditCommand& command = commands[at];
    if (at + kIdAhead < commands.size() && !commands[at + kIdAhead].id.empty()) ids.prefetch(commands[at + kIdAhead].id);
    auto fail = [&](const std::string& reason) {
      throw io::ParseError(script.string(), command.line, reason + " in '" + command.text + "'");
    };
    switch (command.kind) {
      case EditCommand::Kind::add: {
        const IdRegistry::Name name = ids.entry(command.id);
        if (ids.live(tin, *name.newest)) fail("duplicate id '" + command.id + "'");
        // The insertion itself finds an existing vertex at (x, y) and then
        // changes nothing; asking find_vertex first would cost a second walk.
        const InsertResult r = tin.insert({command.x, command.y}, command.z);
        if (!r.inserted) fail("the point is already in the TIN as id '" + ids.id_of(r.vertex) + "'");
        ids.name(name, r.vertex);
        ++adds;
        break;
      }
      case EditCommand::Kind::remove: {
        const IdRegistry::Newest* newest = ids.find(command.id);
        const auto v = newest ? ids.live(tin, *newest) : std::nullopt;
        if (!v) fail(newest ? "id '" + command.id + "' is not in the TIN (removed or undone)"
                            : "unknown id '" + command.id + "'");
        tin.remove(*v);
        ++removes;
        break;
      }
      case EditCommand::Kind::move:
        // A move is one version in the editing layer (sessions, the VTK
        // filter); replay's versions are the core's, one per insertion or
        // removal, so it cannot make a move one version.
        fail("tin replay takes no 'move' (tin session and the VTK filter do): remove the point and add it");
        break;
      case EditCommand::Kind::undo: {
        const std::uint64_t available = tin.version() - tin.oldest_version();
        if (command.steps > available)
          fail("cannot undo " + std::to_string(command.steps) + " versions, only " + std::to_string(available) +
               " to undo");
        tin.undo(command.steps);
        ++undos;
        break;
      }
      case EditCommand::Kind::redo: {
        const std::uint64_t available = tin.newest_version() - tin.version();
        if (command.steps > available)
          fail("cannot redo " + std::to_string(command.steps) + " versions, only " + std::to_string(available) +
               " to redo");
        tin.redo(command.steps);
        ++redos;
        break;
      }
    }
  }
  const double replay_s = seconds_since(replay_start);

  const auto write_start = Clock::now();
  // The base points in file order, then the added points in the order they were added.
  std::vector<VertexId> vertex_order;
  for (VertexId v : base_vertices)
    if (tin.is_live(v)) vertex_order.push_back(v);
  for (std::uint32_t v = static_cast<std::uint32_t>(base.size()); v < tin.vertex_slot_count(); ++v)
    if (tin.is_live(VertexId(v))) vertex_order.push_back(VertexId(v));
  // The writer takes the triangulation over; what the statistics report is read first.
  const Statistics s = tin.statistics();
  const std::uint64_t version = tin.version(), oldest_version = tin.oldest_version(),
                      newest_version = tin.newest_version();
  const io::Mesh mesh = export_mesh(std::move(tin), vertex_order);
  io::write_mesh(output, mesh.view(), format);
  const double write_s = seconds_since(write_start);

  std::fprintf(stderr, "tin replay: wrote %s: %zu vertices, %zu triangles\n", output.string().c_str(),
               mesh.vertices.size(), mesh.triangles.size());
  if (args.flag("stats")) {
    JsonWriter json(std::cout, JsonWriter::Layout::one_line);
    json.begin_object()
        .field("script", script.string())
        .field("output", output.string())
        .field("base_points", std::uint64_t(base.size()))
        .field("commands", std::uint64_t(commands.size()))
        .field("adds", adds)
        .field("removes", removes)
        .field("undos", undos)
        .field("redos", redos)
        .field("vertices", std::uint64_t(mesh.vertices.size()))
        .field("triangles", std::uint64_t(mesh.triangles.size()))
        .field("version", version)
        .field("oldest_version", oldest_version)
        .field("newest_version", newest_version)
        .field("insertions", s.insertions)
        .field("deletions", s.deletions)
        .field("edge_swaps", s.edge_swaps)
        .field("deletion_swaps", s.deletion_swaps)
        .field("point_moves", s.point_moves)
        .field("replayed_changes", s.replayed_changes)
        .field("reorganizations", s.reorganizations)
        .field("dag_nodes", s.dag_nodes)
        .field("read_s", read_s)
        .field("triangulate_s", replay_s)
        .field("write_s", write_s);
    json.end_object();
  }
  return 0;
}

}  // namespace tin::cli
