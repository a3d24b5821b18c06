// tin replay SCRIPT -o OUTPUT [--base POINTS]: applies an edit script of
// additions, removals, undos and redos, then writes the TIN like tin build.
// The whole script is checked before anything is written: a bad line stops
// the run with its line number and text, and no output appears.
#include <algorithm>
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
// An id is made a name, a number 0, 1, ... in the order ids first appear,
// in a pass over the whole script before the first edit (name_commands):
// there the lookups in the table of ids (id_table.hpp, 32 MB at a million
// ids) depend on nothing else, so the processor overlaps their misses, and
// the edits then read a name's newest vertex in a dense array of 8 bytes a
// name, which they prefetch. Looked up during the edits, each lookup's miss
// came on top of the edit's own: 10^6 edits of the steady script took
// 1.68-2.18 s so, and 1.26-1.54 s after a pass of 0.09-0.13 s.
// The newest vertex is kept beside the name so that the usual lookup (that
// vertex is the live one) reads no chain of handles.
class IdRegistry {
 public:
  static constexpr std::uint32_t kNone = 0xFFFFFFFFu;

  explicit IdRegistry(std::size_t expected_names) : ids_(expected_names) {
    newest_.reserve(expected_names);
    handles_.reserve(expected_names);
  }
  // The name of `id`, made (with no vertex yet) when the id is new.
  std::uint32_t intern(std::string_view id) {
    const std::uint32_t name = ids_.insert(id, NoValue{}).second;
    if (name == newest_.size()) newest_.push_back({});
    return name;
  }
  // The name of `id`, or kNone when it has none yet.
  std::uint32_t find(std::string_view id) const { return ids_.entry_of(id); }
  // Hints that `id`, and the newest vertex of `name`, will be read soon.
  void prefetch_id(std::string_view id) const { ids_.prefetch(id); }
  void prefetch_name(std::uint32_t name) const { __builtin_prefetch(&newest_[name]); }

  void name(std::uint32_t name, VertexId v) {
    handles_.push_back({v, newest_[name].handle});
    newest_[name] = {static_cast<std::uint32_t>(handles_.size() - 1), v};
    if (name_of_vertex_.size() <= v.value()) name_of_vertex_.resize(v.value() + 1, kNone);
    name_of_vertex_[v.value()] = name;
  }
  // The live vertex among those the name has named, if one is live.
  std::optional<VertexId> live(const Triangulation& tin, std::uint32_t name) const {
    const Newest& newest = newest_[name];
    if (newest.handle == kNone) return std::nullopt;
    if (tin.is_live(newest.vertex)) return newest.vertex;
    for (std::uint32_t k = handles_[newest.handle].older; k != kNone; k = handles_[k].older)
      if (tin.is_live(handles_[k].vertex)) return handles_[k].vertex;
    return std::nullopt;
  }
  // The id whose name named v (a base point's vertex or an added one).
  std::string id_of(VertexId v) const { return std::string(ids_.key(name_of_vertex_[v.value()])); }

 private:
  struct NoValue {};  // The table maps an id to its entry number, the name, alone.
  // A name's newest vertex and its index in handles_ (kNone for both when
  // no vertex had the name yet).
  struct Newest {
    std::uint32_t handle = kNone;
    VertexId vertex = VertexId::none();
  };
  struct Handle {
    VertexId vertex;
    std::uint32_t older;  // The name's previous vertex, or kNone.
  };
  IdTable<NoValue> ids_;
  std::vector<Newest> newest_;                 // Per name.
  std::vector<Handle> handles_;
  std::vector<std::uint32_t> name_of_vertex_;  // Per vertex.
};

// Per command, the name of its id (IdRegistry::kNone for undo and redo, and
// for a removal of an id that no base point and no earlier add has named:
// that one is an unknown id when its turn comes, so a script stops at its
// first bad line as it would with the lookups made during the edits).
std::vector<std::uint32_t> name_commands(const std::vector<EditCommand>& commands, IdRegistry& ids) {
  constexpr std::size_t kAhead = 32;
  std::vector<std::uint32_t> names(commands.size(), IdRegistry::kNone);
  for (std::size_t at = 0; at < commands.size(); ++at) {
    if (at + kAhead < commands.size()) ids.prefetch_id(commands[at + kAhead].id);
    const EditCommand& command = commands[at];
    if (command.kind == EditCommand::Kind::add)
      names[at] = ids.intern(command.id);
    else if (command.kind == EditCommand::Kind::remove)
      names[at] = ids.find(command.id);
  }
  return names;
}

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
        ids.name(ids.intern(base.has_ids() ? base.id[i] : std::to_string(base.source_line[i])),
                 batch.vertex_of_input[i]);
        base_vertices.push_back(batch.vertex_of_input[i]);
      }
  }
  const double base_s = seconds_since(replay_start);
  const auto names_start = Clock::now();
  const std::vector<std::uint32_t> name_of_command = name_commands(commands, ids);
  const double names_s = seconds_since(names_start);

  const auto edits_start = Clock::now();
  std::uint64_t adds = 0, removes = 0, undos = 0, redos = 0;
  constexpr std::size_t kNameAhead = 6;
  constexpr std::size_t kRemovalRun = 64;  // Removals handed to remove_each at most at once.
  std::vector<VertexId> victims;
  victims.reserve(kRemovalRun);
  for (std::size_t at = 0; at < commands.size(); ++at) {
    const EditCommand& command = commands[at];
    if (at + kNameAhead < commands.size()) {
      // A command is 136 bytes (its text and id kept for messages): the
      // hardware's own prefetch of the stream falls behind one an edit.
      const char* ahead = reinterpret_cast<const char*>(&commands[at + kNameAhead]);
      __builtin_prefetch(ahead);
      __builtin_prefetch(ahead + sizeof(EditCommand) - 1);
      if (name_of_command[at + kNameAhead] != IdRegistry::kNone) ids.prefetch_name(name_of_command[at + kNameAhead]);
    }
    const auto fail_at = [&](const EditCommand& bad, const std::string& reason) {
      throw io::ParseError(script.string(), bad.line, reason + " in '" + bad.text + "'");
    };
    const auto fail = [&](const std::string& reason) { fail_at(command, reason); };
    switch (command.kind) {
      case EditCommand::Kind::add: {
        const std::uint32_t name = name_of_command[at];
        if (ids.live(tin, name)) fail("duplicate id '" + command.id + "'");
        // The insertion itself finds an existing vertex at (x, y) and then
        // changes nothing; asking find_vertex first would cost a second walk.
        const InsertResult r = tin.insert({command.x, command.y}, command.z);
        if (!r.inserted) fail("the point is already in the TIN as id '" + ids.id_of(r.vertex) + "'");
        ids.name(name, r.vertex);
        ++adds;
        break;
      }
      case EditCommand::Kind::remove: {
        // A run of removals goes to the core at once (remove_each), which
        // fetches the next victims' stars while it removes one. The run's
        // ids are all checked first, in order; a bad one fails its own line
        // as before (nothing is written either way), and an id twice in the
        // run is not live by its second turn.
        victims.clear();
        std::size_t end = at;
        for (; end < commands.size() && end - at < kRemovalRun && commands[end].kind == EditCommand::Kind::remove;
             ++end) {
          const EditCommand& removal = commands[end];
          const std::uint32_t name = name_of_command[end];
          if (name == IdRegistry::kNone) fail_at(removal, "unknown id '" + removal.id + "'");
          const auto v = ids.live(tin, name);
          if (!v || std::find(victims.begin(), victims.end(), *v) != victims.end())
            fail_at(removal, "id '" + removal.id + "' is not in the TIN (removed or undone)");
          victims.push_back(*v);
        }
        removes += tin.remove_each(victims);
        at = end - 1;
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
  const double edits_s = seconds_since(edits_start);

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
        .field("triangulate_s", base_s + edits_s)
        .field("base_s", base_s)
        .field("names_s", names_s)
        .field("edits_s", edits_s)
        .field("write_s", write_s);
    json.end_object();
  }
  return 0;
}

}  // namespace tin::cli
