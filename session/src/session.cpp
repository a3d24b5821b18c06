#include "tin_session/session.hpp"

#include <algorithm>
#include <bit>
#include <charconv>
#include <chrono>
#include <functional>
#include <map>
#include <unordered_map>

#include "tin_editing/edit_script.hpp"
#include "tin_io/errors.hpp"
#include "tin_session/site_error.hpp"

namespace tin::session {

using editing::EditCommand;

namespace {

Options tin_options(bool journal) {
  Options options;
  // The core's journal serves only the undo and redo lines of a script
  // (undo across versions applies the stored point changes): without it the
  // cold build costs about half (docs/sessions.md).
  options.max_versions = journal ? Options{}.max_versions : 0;
  // The cold build is one batch in spatial order and the edits are single
  // insertions near each other: the walk needs no location history, so a
  // site opens without building a DAG (docs/sessions.md).
  options.locate = LocateMethod::walk;
  return options;
}

std::array<VertexId, 3> canonical(std::array<VertexId, 3> t) {
  const auto smallest = std::min_element(t.begin(), t.end(), [](VertexId a, VertexId b) { return a.value() < b.value(); });
  std::rotate(t.begin(), smallest, t.end());
  return t;
}

// The finite triangles an edit destroyed and made, net: per triangle (its
// corners from the smallest handle) the times it was made less the times it
// was destroyed, so that one made and destroyed again within the edit
// cancels. A flat table with linear probing, sized once for the triangles
// it will meet: a node map allocated a node for each of the 4·10^5 corner
// triples that a long script's edit meets (2.8% of its samples, besides
// their share of malloc and free; the table takes 1.1%).
class NetTriangles {
 public:
  using Corners = std::array<VertexId, 3>;

  // Room for `triangles` distinct ones, the table at most half full.
  explicit NetTriangles(std::size_t triangles)
      : mask_(std::bit_ceil(std::max<std::size_t>(2 * triangles, 16)) - 1), entries_(mask_ + 1) {}

  void add(const Corners& corners, int delta) {
    for (std::size_t at = hash(corners) & mask_;; at = (at + 1) & mask_) {
      Entry& entry = entries_[at];
      if (entry.corners[0].is_none()) {
        entry = {corners, delta};
        return;
      }
      if (entry.corners == corners) {
        entry.count += delta;
        return;
      }
    }
  }
  // Each triangle with a count other than zero, in the table's order (which
  // depends only on the corners met and the order they were met in).
  template <class Visit>
  void each(Visit visit) const {
    for (const Entry& entry : entries_)
      if (!entry.corners[0].is_none() && entry.count != 0) visit(entry.corners, entry.count);
  }

 private:
  struct Entry {
    Corners corners{VertexId::none(), VertexId::none(), VertexId::none()};
    int count = 0;
  };
  static std::size_t hash(const Corners& t) {
    std::uint64_t h = t[0].value();
    h = h * 0x9E3779B97F4A7C15ull ^ t[1].value();
    h = h * 0x9E3779B97F4A7C15ull ^ t[2].value();
    h *= 0x9E3779B97F4A7C15ull;
    return static_cast<std::size_t>(h ^ (h >> 32));
  }
  std::size_t mask_;
  std::vector<Entry> entries_;
};

bool valid_id(const std::string& id) {
  if (id.empty()) return false;
  for (char c : id)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f' || c == '#') return false;
  return true;
}

SiteError bad_edit(const std::string& message) { return SiteError(SiteError::Kind::bad_edit, message); }

std::string number_text(double value) {
  char text[32];
  const auto [end, error] = std::to_chars(text, text + sizeof text, value);
  (void)error;
  return std::string(text, end);
}

// The numbered ids of a table without ids: first, first + 1, ...
std::vector<std::string> numbered_ids(std::size_t count, std::uint64_t first) {
  std::vector<std::string> ids(count);
  for (std::size_t i = 0; i < count; ++i) ids[i] = std::to_string(first + i);
  return ids;
}

}  // namespace

// The TIN of the version the site had when it was read, and what the site
// stores per vertex (by the TIN's vertex handle, kept after removal). Opened
// from the stored slots, the TIN knows no key: it asks this directory, which
// asks the site's points table (its point_id index), one edited key at a time.
struct Session::Memory final : editing::KeyDirectory {
  Memory(Site& site, bool journal) : site(site), tin(tin_options(journal)), journaled(journal) {}
  Site& site;
  io::CoordinateFrame frame;
  editing::EditableTin tin;
  // The slots as the site stores them, what the last commit wrote: the
  // corners of every triangle slot (to know which finite triangles an edit
  // destroyed) and the number of vertex slots; slots_stored is false when
  // the site has none yet (all pages are written at the next edit).
  std::vector<std::array<VertexId, 3>> stored_corners;
  std::size_t stored_vertex_slots = 0;
  bool slots_stored = false;
  std::vector<std::int64_t> fid_of_vertex;   // By handle; 0: none.
  // The live vertices at opening by fid: an array by fid while the fids are
  // dense (they are SQLite's row ids: dense unless the site was rebuilt after
  // many edits), else (fid, vertex) pairs sorted by fid.
  std::vector<std::uint32_t> vertex_of_fid;
  std::vector<std::pair<std::int64_t, std::uint32_t>> sparse_vertex_of_fid;
  std::int64_t largest_fid_at_opening = 0;
  std::vector<std::uint32_t> refidded;       // Stored vertex slots whose fid an edit changed.
  std::vector<TriangleId> written_slots;     // Triangle slots written since the site's were.
  // The points read from the site or made by edits, by handle.
  mutable std::unordered_map<std::uint32_t, PointState> state_cache;
  std::uint64_t generation = 0;
  bool at_current = true;  // False after a look at another version.
  bool journaled = false;

  void grow() {
    const std::size_t slots = tin.triangulation().vertex_slot_count();
    if (fid_of_vertex.size() < slots) fid_of_vertex.resize(slots, 0);
  }
  void set_fid(VertexId v, std::int64_t fid) {
    if (v.value() < stored_vertex_slots && fid_of_vertex[v.value()] != fid) refidded.push_back(v.value());
    fid_of_vertex[v.value()] = fid;
  }
  const PointState& state(VertexId v) const {
    const auto it = state_cache.find(v.value());
    if (it != state_cache.end()) return it->second;
    std::optional<std::pair<std::string, PointState>> stored = site.point_of_fid(fid_of_vertex[v.value()]);
    if (!stored)
      throw SiteError(SiteError::Kind::bad_file, site.name() + ": the file is corrupt (vertex " +
                                                     std::to_string(v.value()) + " names no point)");
    return state_cache.emplace(v.value(), std::move(stored->second)).first->second;
  }
  // Reads the states of those of `vertices` not read yet (none skipped),
  // many rows a query (a vertex whose fid names no point is left for
  // state() to report).
  void read_states(std::span<const VertexId> vertices) const {
    std::vector<std::pair<std::int64_t, std::uint32_t>> wanted;  // By fid.
    for (const VertexId v : vertices)
      if (!v.is_none() && !state_cache.contains(v.value())) wanted.emplace_back(fid_of_vertex[v.value()], v.value());
    std::sort(wanted.begin(), wanted.end());
    wanted.erase(std::unique(wanted.begin(), wanted.end()), wanted.end());
    std::vector<std::int64_t> fids(wanted.size());
    for (std::size_t k = 0; k < wanted.size(); ++k) fids[k] = wanted[k].first;
    site.points_of_fids(fids, [&](std::int64_t fid, PointState&& p) {
      const auto at = std::lower_bound(wanted.begin(), wanted.end(), std::pair(fid, std::uint32_t(0)));
      for (auto it = at; it != wanted.end() && it->first == fid; ++it) state_cache.try_emplace(it->second, p);
    });
  }
  std::optional<PointState> state_of(const std::string& id) const {
    const VertexId v = tin.vertex_of(id);
    if (v.is_none()) return std::nullopt;
    return state(v);
  }

  // Fills the fid index from the opened TIN's live vertices; returns a
  // vertex whose fid is not a point's own (not positive, or another's).
  std::optional<std::uint32_t> index_fids(const Triangulation& t) {
    std::int64_t largest = 0;
    std::size_t live = 0;
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      if (t.is_live(VertexId(v))) {
        if (fid_of_vertex[v] <= 0) return v;
        largest = std::max(largest, fid_of_vertex[v]), ++live;
      }
    largest_fid_at_opening = largest;
    if (std::uint64_t(largest) <= 4 * std::uint64_t(live) + 65536) {
      vertex_of_fid.assign(std::size_t(largest) + 1, 0xFFFFFFFFu);
      for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
        if (t.is_live(VertexId(v))) {
          if (vertex_of_fid[std::size_t(fid_of_vertex[v])] != 0xFFFFFFFFu) return v;
          vertex_of_fid[std::size_t(fid_of_vertex[v])] = v;
        }
      return std::nullopt;
    }
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      if (t.is_live(VertexId(v))) sparse_vertex_of_fid.emplace_back(fid_of_vertex[v], v);
    std::sort(sparse_vertex_of_fid.begin(), sparse_vertex_of_fid.end());
    for (std::size_t k = 1; k < sparse_vertex_of_fid.size(); ++k)
      if (sparse_vertex_of_fid[k].first == sparse_vertex_of_fid[k - 1].first) return sparse_vertex_of_fid[k].second;
    return std::nullopt;
  }
  std::optional<std::uint32_t> vertex_of_stored_fid(std::int64_t fid) const {
    if (!vertex_of_fid.empty() || sparse_vertex_of_fid.empty()) {
      if (fid <= 0 || std::uint64_t(fid) >= vertex_of_fid.size() || vertex_of_fid[std::size_t(fid)] == 0xFFFFFFFFu)
        return std::nullopt;
      return vertex_of_fid[std::size_t(fid)];
    }
    const auto it = std::lower_bound(sparse_vertex_of_fid.begin(), sparse_vertex_of_fid.end(),
                                     std::pair<std::int64_t, std::uint32_t>(fid, 0));
    if (it == sparse_vertex_of_fid.end() || it->first != fid) return std::nullopt;
    return it->second;
  }

  // editing::KeyDirectory, for the vertices at opening: a question is a
  // query of the id index, and the list (which the editor asks for once it
  // has asked about many ids) one pass over it. Edits since opening have
  // written rows of their own, whose ids the editor knows (it asks the
  // directory about no id it has edited): a moved point's row keeps its
  // fid, an added one's lies past every fid at opening and is passed over.
  VertexId vertex_of(const editing::PointKey& key) const override {
    const std::optional<std::int64_t> fid = site.fid_of(std::string(key.view()));
    if (!fid) return VertexId::none();
    return vertex_at_opening(*fid, key.view());
  }
  bool each_key(const std::function<void(std::string_view, VertexId)>& visit) const override {
    site.read_point_ids([&](std::int64_t fid, std::string_view id) {
      if (fid <= largest_fid_at_opening) visit(id, vertex_at_opening(fid, id));
    });
    return true;
  }
  VertexId vertex_at_opening(std::int64_t fid, std::string_view id) const {
    const std::optional<std::uint32_t> v = vertex_of_stored_fid(fid);
    if (!v)
      throw SiteError(SiteError::Kind::bad_file, site.name() + ": the file is corrupt (point '" + std::string(id) +
                                                     "' is not in the stored TIN)");
    return VertexId(*v);
  }
  editing::PointKey key_of(VertexId v) const override {
    std::optional<std::pair<std::string, PointState>> stored = site.point_of_fid(fid_of_vertex[v.value()]);
    if (!stored)
      throw SiteError(SiteError::Kind::bad_file, site.name() + ": the file is corrupt (vertex " +
                                                     std::to_string(v.value()) + " names no point)");
    state_cache.try_emplace(v.value(), stored->second);
    return editing::PointKey(stored->first);
  }
  std::uint64_t row_of(VertexId v) const override { return std::uint64_t(fid_of_vertex[v.value()]); }
};

// One changing (or, when !write, looking) call: the edit commands in the
// TIN's working coordinates, made inside the transaction by `build`.
struct Session::Edit {
  std::string kind;  // The history's kind; empty for undo, redo and restore.
  std::string command;
  std::optional<std::uint64_t> target;        // disable, enable
  std::optional<std::uint64_t> moves_to;      // undo, redo, restore
  std::string source;                         // Names the lines in messages (a script, a point file).
  bool write = true;
  std::function<void(Session&, Edit&, const SiteState&)> build;
  // Called after the commands are applied, inside the transaction.
  std::function<void(Session&)> finish;

  std::vector<EditCommand> commands;
  std::vector<PointState> pending;           // The point each add or move makes, by pending_of_command.
  std::vector<std::uint32_t> pending_of_command;
  // Looking only: the triangles the first `uncounted` commands change are
  // not counted (diff takes the TIN to its first version with them).
  std::size_t uncounted = 0;
  bool needs_journal = false;  // The commands hold undo or redo lines (a script's).

  // A command that gives `id` the state `target` (absent: remove it).
  void set_point(const std::string& id, bool exists, const std::optional<PointState>& target, std::size_t line,
                 std::string text) {
    EditCommand c;
    c.id = id;
    c.line = line;
    c.text = std::move(text);
    if (!target) {
      c.kind = EditCommand::Kind::remove;
    } else {
      c.kind = exists ? EditCommand::Kind::move : EditCommand::Kind::add;
      c.x = target->work_x, c.y = target->work_y, c.z = target->z;
    }
    pending_of_command.push_back(static_cast<std::uint32_t>(pending.size()));
    if (target) pending.push_back(*target);
    commands.push_back(std::move(c));
  }
};

namespace {

// A point the commands touch, as it was before the edit (with its fid) and
// as it is after: what the edit changed of it, net. The id is the commands'
// own and the states are the state cache's (its entries stay where they are
// as it grows): a long script touches 10^6 points, and copies of both cost
// 200 bytes each.
struct TouchedPoint {
  std::string_view id;
  const PointState* before = nullptr;  // Null: no point had the id.
  const PointState* after = nullptr;
  std::int64_t before_fid = 0;
  VertexId after_vertex;
  bool changed() const { return before && after ? !(*before == *after) : before != after; }
};

}  // namespace

Session::Session(const std::filesystem::path& path, bool wait_for_lock) : path_(path), site_(path, wait_for_lock) {}
Session::~Session() = default;

namespace {
using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }
}  // namespace

namespace {

// Little-endian fields of the slot pages (site.hpp), whatever the host.
void put_u32(std::uint8_t* out, std::uint32_t value) {
  for (int k = 0; k < 4; ++k) out[k] = std::uint8_t(value >> (8 * k));
}
void put_u64(std::uint8_t* out, std::uint64_t value) {
  for (int k = 0; k < 8; ++k) out[k] = std::uint8_t(value >> (8 * k));
}
std::uint32_t get_u32(const std::uint8_t* in) {
  std::uint32_t value = 0;
  for (int k = 0; k < 4; ++k) value |= std::uint32_t(in[k]) << (8 * k);
  return value;
}
std::uint64_t get_u64(const std::uint8_t* in) {
  std::uint64_t value = 0;
  for (int k = 0; k < 8; ++k) value |= std::uint64_t(in[k]) << (8 * k);
  return value;
}

std::array<VertexId, 3> corners_of(const Triangulation& t, std::size_t slot) {
  const TriangleId id(static_cast<std::uint32_t>(slot));
  if (!t.is_live(id)) return {VertexId::none(), VertexId::none(), VertexId::none()};
  return {t.vertex(id, 0), t.vertex(id, 1), t.vertex(id, 2)};
}

// The slots in order, each once. A long script writes most slots many times
// over: once the list holds an eighth as many as there are slots, a mark a
// slot puts them in order in one pass, at a cost within a small factor of
// the list's own (the sort took a second of a 10^6-edit script's).
std::vector<TriangleId> distinct_in_order(std::vector<TriangleId> slots, std::size_t slot_count) {
  if (8 * slots.size() < slot_count) {
    std::sort(slots.begin(), slots.end());
    slots.erase(std::unique(slots.begin(), slots.end()), slots.end());
    return slots;
  }
  std::vector<bool> written(slot_count, false);
  for (TriangleId slot : slots) written[slot.value()] = true;
  slots.clear();
  for (std::uint32_t k = 0; k < slot_count; ++k)
    if (written[k]) slots.push_back(TriangleId(k));
  return slots;
}

// The index of the first command that names each id, in order. An open-
// addressing table of command indices, each slot fetched some commands
// before it is probed: a long script names 10^6 ids, and a node-based map
// took a tenth of its apply, most of it waiting for buckets and nodes.
std::vector<std::uint32_t> first_command_of_each_id(const std::vector<EditCommand>& commands) {
  const std::size_t n = commands.size();
  std::vector<std::uint64_t> hash(n);
  for (std::size_t k = 0; k < n; ++k) hash[k] = std::hash<std::string_view>{}(commands[k].id);
  const std::size_t mask = std::bit_ceil(std::max<std::size_t>(2 * n, 16)) - 1;
  std::vector<std::uint32_t> table(mask + 1, 0);  // A command's index + 1; 0: empty.
  std::vector<std::uint32_t> first;
  constexpr std::size_t kAhead = 16;
  for (std::size_t k = 0; k < n; ++k) {
    if (k + kAhead < n) __builtin_prefetch(&table[hash[k + kAhead] & mask]);
    for (std::size_t at = hash[k] & mask;; at = (at + 1) & mask) {
      const std::uint32_t there = table[at];
      if (there == 0) {
        table[at] = static_cast<std::uint32_t>(k + 1);
        first.push_back(static_cast<std::uint32_t>(k));
        break;
      }
      if (hash[there - 1] == hash[k] && commands[there - 1].id == commands[k].id) break;
    }
  }
  return first;
}

bool is_finite(const std::array<VertexId, 3>& c) {
  return !c[0].is_none() && !Triangulation::is_frame(c[0]) && !Triangulation::is_frame(c[1]) &&
         !Triangulation::is_frame(c[2]);
}

}  // namespace

void Session::load(bool journal) {
  memory_.reset();
  const auto read_start = Clock::now();
  auto memory = std::make_unique<Memory>(site_, journal);
  memory->frame = io::CoordinateFrame::from_text(site_.frame_text(), site_.name() + " (tin_frame)");
  const std::optional<SlotCounts> counts = site_.slot_counts();
  if (counts) {
    // The stored slots: every page present and whole, or the file is corrupt.
    auto corrupt = [&](const std::string& why) {
      return SiteError(SiteError::Kind::bad_file, site_.name() + ": the file is corrupt (its stored TIN: " + why + ")");
    };
    const std::size_t vertex_slots = counts->vertex_slots, triangle_slots = counts->triangle_slots;
    if (vertex_slots >= Triangulation::kFirstFrameVertex || triangle_slots >= TriangleId::none().value())
      throw corrupt("more slots than handles");
    std::vector<Point2> points(vertex_slots);
    std::vector<double> elevations(vertex_slots);
    memory->fid_of_vertex.assign(vertex_slots, 0);
    Triangulation::TriangleSlots records(triangle_slots);
    auto read_pages = [&](SlotKind kind, std::size_t slots, std::size_t bytes, auto&& each_slot) {
      std::size_t expected_page = 0;
      site_.read_slot_pages(kind, [&](std::uint32_t page, std::span<const std::uint8_t> data) {
        const std::size_t first = std::size_t(page) * kSlotsPerPage;
        const std::size_t count = first < slots ? std::min<std::size_t>(kSlotsPerPage, slots - first) : 0;
        if (page != expected_page || data.size() != count * bytes)
          throw corrupt("page " + std::to_string(page) + " of the " +
                        (kind == SlotKind::vertices ? "vertex" : "triangle") + " slots is missing or misshapen");
        for (std::size_t k = 0; k < count; ++k) each_slot(first + k, data.data() + k * bytes);
        ++expected_page;
      });
      if (expected_page * kSlotsPerPage < slots)
        throw corrupt(std::string(kind == SlotKind::vertices ? "vertex" : "triangle") + " slot pages are missing");
    };
    read_pages(SlotKind::vertices, vertex_slots, kVertexSlotBytes, [&](std::size_t v, const std::uint8_t* in) {
      points[v] = {std::bit_cast<double>(get_u64(in)), std::bit_cast<double>(get_u64(in + 8))};
      elevations[v] = std::bit_cast<double>(get_u64(in + 16));
      memory->fid_of_vertex[v] = static_cast<std::int64_t>(get_u64(in + 24));
    });
    read_pages(SlotKind::triangles, triangle_slots, kTriangleSlotBytes, [&](std::size_t t, const std::uint8_t* in) {
      records[t] = {{VertexId(get_u32(in)), VertexId(get_u32(in + 4)), VertexId(get_u32(in + 8))},
                    {TriangleId(get_u32(in + 12)), TriangleId(get_u32(in + 16)), TriangleId(get_u32(in + 20))}};
    });
    load_timing_.read_s = seconds_since(read_start);
    const auto build_start = Clock::now();
    memory->stored_corners.resize(triangle_slots);
    for (std::size_t slot = 0; slot < triangle_slots; ++slot) memory->stored_corners[slot] = records[slot].vertices;
    std::string problem;
    std::optional<Triangulation> opened = Triangulation::open_slots(
        tin_options(journal), std::move(points), std::move(elevations), std::move(records), &problem);
    if (!opened) throw corrupt(problem);
    if (const std::optional<std::uint32_t> repeated = memory->index_fids(*opened))
      throw corrupt("vertex " + std::to_string(*repeated) + " has fid " +
                    std::to_string(memory->fid_of_vertex[*repeated]) + ", not a point's own");
    memory->tin.adopt(std::move(*opened), *memory);
    memory->stored_vertex_slots = vertex_slots;
    memory->slots_stored = true;
    load_timing_.build_s = seconds_since(build_start);
  } else {
    // No stored slots yet (a new or an upgraded site): build from the points.
    std::vector<editing::KeyedPoint> keyed;
    std::vector<PointState> states;
    std::vector<std::int64_t> fids;
    const std::size_t count = site_.largest_point_fid();  // >= the count, without a scan.
    keyed.reserve(count), states.reserve(count), fids.reserve(count);
    site_.read_points([&](std::int64_t fid, const std::string& id, const PointState& p) {
      keyed.push_back({id, {p.work_x, p.work_y}, p.z, keyed.size()});
      states.push_back(p);
      fids.push_back(fid);
    });
    load_timing_.read_s = seconds_since(read_start);
    const auto build_start = Clock::now();
    const std::vector<std::size_t> repeated = memory->tin.load(keyed);
    if (!repeated.empty())
      throw SiteError(SiteError::Kind::bad_file, site_.name() + ": the file is corrupt (point '" +
                                                     keyed[repeated[0]].key.str() + "' repeats another point's x and y)");
    memory->grow();
    const Triangulation& t = memory->tin.triangulation();
    memory->state_cache.reserve(t.vertex_count());
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      if (t.is_live(VertexId(v)) && !Triangulation::is_frame(VertexId(v))) {
        const std::uint64_t i = memory->tin.row_of(VertexId(v));
        memory->state_cache.emplace(v, std::move(states[i]));
        memory->fid_of_vertex[v] = fids[i];
      }
    memory->stored_corners.resize(t.triangle_slot_count());
    for (std::size_t slot = 0; slot < t.triangle_slot_count(); ++slot) memory->stored_corners[slot] = corners_of(t, slot);
    memory->stored_vertex_slots = t.vertex_slot_count();
    memory->slots_stored = false;
    load_timing_.build_s = seconds_since(build_start);
  }
  memory->tin.set_slot_watch(true);
  memory->generation = site_.state().generation;
  memory_ = std::move(memory);
}

// Writes the pages of the slots that changed since the site's were written
// (all of them when the site has none yet) and their counts.
void Session::store_slots() {
  Memory& m = *memory_;
  const Triangulation& t = m.tin.triangulation();
  std::vector<std::uint32_t> vertex_pages, triangle_pages;
  auto page_of = [](std::size_t slot) { return static_cast<std::uint32_t>(slot / kSlotsPerPage); };
  auto pages_upto = [&](std::vector<std::uint32_t>& pages, std::size_t from, std::size_t to) {
    for (std::size_t p = from / kSlotsPerPage; p * kSlotsPerPage < to; ++p) pages.push_back(std::uint32_t(p));
  };
  if (!m.slots_stored) {
    site_.delete_slot_pages();  // Pages of an older TIN, if any, would not match the counts.
    pages_upto(vertex_pages, 0, t.vertex_slot_count());
    pages_upto(triangle_pages, 0, t.triangle_slot_count());
  } else {
    pages_upto(vertex_pages, m.stored_vertex_slots, t.vertex_slot_count());
    for (std::uint32_t v : m.refidded) vertex_pages.push_back(page_of(v));
    for (TriangleId slot : m.written_slots) triangle_pages.push_back(page_of(slot.value()));
  }
  for (auto* pages : {&vertex_pages, &triangle_pages}) {
    std::sort(pages->begin(), pages->end());
    pages->erase(std::unique(pages->begin(), pages->end()), pages->end());
  }
  std::vector<std::uint8_t> data;
  for (std::uint32_t page : vertex_pages) {
    const std::size_t first = std::size_t(page) * kSlotsPerPage;
    const std::size_t count = std::min<std::size_t>(kSlotsPerPage, t.vertex_slot_count() - first);
    data.assign(count * kVertexSlotBytes, 0);
    for (std::size_t k = 0; k < count; ++k) {
      const VertexId v(static_cast<std::uint32_t>(first + k));
      std::uint8_t* out = data.data() + k * kVertexSlotBytes;
      put_u64(out, std::bit_cast<std::uint64_t>(t.point(v).x));
      put_u64(out + 8, std::bit_cast<std::uint64_t>(t.point(v).y));
      put_u64(out + 16, std::bit_cast<std::uint64_t>(t.elevation(v)));
      put_u64(out + 24, static_cast<std::uint64_t>(m.fid_of_vertex[v.value()]));
    }
    site_.write_slot_page(SlotKind::vertices, page, data);
  }
  for (std::uint32_t page : triangle_pages) {
    const std::size_t first = std::size_t(page) * kSlotsPerPage;
    const std::size_t count = std::min<std::size_t>(kSlotsPerPage, t.triangle_slot_count() - first);
    data.assign(count * kTriangleSlotBytes, 0);
    for (std::size_t k = 0; k < count; ++k) {
      const TriangleId slot(static_cast<std::uint32_t>(first + k));
      const bool live = t.is_live(slot);
      for (int i = 0; i < 3; ++i) {
        std::uint8_t* out = data.data() + k * kTriangleSlotBytes + 4 * i;
        put_u32(out, live ? t.vertex(slot, i).value() : VertexId::none().value());
        put_u32(out + 12, live ? t.neighbour(slot, i).value() : TriangleId::none().value());
      }
    }
    site_.write_slot_page(SlotKind::triangles, page, data);
  }
  site_.set_slot_counts({t.vertex_slot_count(), t.triangle_slot_count()});
  m.stored_vertex_slots = t.vertex_slot_count();
  m.refidded.clear();
  m.written_slots.clear();
  m.slots_stored = true;
}

void Session::ensure_loaded(bool journal) {
  if (!memory_ || !memory_->at_current || memory_->generation != site_.state().generation ||
      (journal && !memory_->journaled))
    load(journal);
}

// The commands that take the TIN from the current version to `target`
// along the line of versions: the stored point changes, backwards or forwards.
void Session::move_to(std::uint64_t target, Edit& edit) {
  const std::uint64_t current = site_.state().current;
  auto exists = [&](const std::optional<PointState>& state) { return state.has_value(); };
  for (std::uint64_t v = current; v > target; --v) {
    const std::vector<PointChange> changes = site_.changes_of(v);
    for (auto it = changes.rbegin(); it != changes.rend(); ++it)
      edit.set_point(it->id, exists(it->after), it->before, v, "undo of version " + std::to_string(v));
  }
  for (std::uint64_t v = current + 1; v <= target; ++v)
    for (const PointChange& change : site_.changes_of(v))
      edit.set_point(change.id, exists(change.before), change.after, v, "redo of version " + std::to_string(v));
}

EditSummary Session::run_edit(Edit& edit) {
  if (edit.write)
    site_.begin_edit();
  else
    site_.begin_read();
  try {
    ensure_loaded(edit.needs_journal);
    SiteState state = site_.state();
    edit.build(*this, edit, state);
    Memory& m = *memory_;

    // The points the commands touch, as they are before.
    const std::vector<std::uint32_t> first_commands = first_command_of_each_id(edit.commands);
    std::vector<TouchedPoint> touched(first_commands.size());
    constexpr std::size_t kKeysAhead = editing::EditableTin::kKeysAhead;  // See prefetch_key.
    std::vector<VertexId> before_vertices(first_commands.size());  // Of the touched points, in turn.
    for (std::size_t k = 0; k < first_commands.size(); ++k) {
      if (k + kKeysAhead < first_commands.size()) m.tin.prefetch_key(edit.commands[first_commands[k + kKeysAhead]].id);
      touched[k].id = edit.commands[first_commands[k]].id;  // The commands stay.
      before_vertices[k] = m.tin.vertex_of(touched[k].id);
    }
    m.read_states(before_vertices);
    for (std::size_t k = 0; k < touched.size(); ++k)
      if (const VertexId v = before_vertices[k]; !v.is_none())
        touched[k].before = &m.state(v), touched[k].before_fid = m.fid_of_vertex[v.value()];
    const std::size_t first_new_vertex = m.tin.triangulation().vertex_slot_count();
    // The finite triangles, net, from the slots the edit wrote: a slot's
    // stored corners died, its corners now were made (a triangle made and
    // destroyed again within the edit cancels).
    std::optional<NetTriangles> net;  // Made by the last take_triangles(), which counts.
    auto take_triangles = [&](bool count) {
      const Triangulation& t = m.tin.triangulation();
      const std::vector<TriangleId> written = distinct_in_order(m.tin.take_written_slots(), t.triangle_slot_count());
      if (m.stored_corners.size() < t.triangle_slot_count())
        m.stored_corners.resize(t.triangle_slot_count(), {VertexId::none(), VertexId::none(), VertexId::none()});
      if (count) net.emplace(2 * written.size());  // A stored and a new triangle a slot.
      for (TriangleId slot : written) {
        std::array<VertexId, 3>& stored = m.stored_corners[slot.value()];
        const std::array<VertexId, 3> now = corners_of(t, slot.value());
        if (count && is_finite(stored)) net->add(canonical(stored), -1);
        if (count && is_finite(now)) net->add(canonical(now), +1);
        stored = now;
      }
      m.written_slots.insert(m.written_slots.end(), written.begin(), written.end());
    };
    take_triangles(false);
    try {
      auto apply_part = [&](std::size_t begin, std::size_t end) {
        const std::vector<EditCommand> part(edit.commands.begin() + begin, edit.commands.begin() + end);
        editing::apply_edit_script(m.tin, part, [&](const EditCommand& c) {
          return std::uint64_t(edit.pending_of_command[begin + static_cast<std::size_t>(&c - part.data())]);
        });
      };
      if (edit.uncounted == 0) {
        editing::apply_edit_script(m.tin, edit.commands, [&](const EditCommand& c) {
          return std::uint64_t(edit.pending_of_command[static_cast<std::size_t>(&c - edit.commands.data())]);
        });
      } else {
        apply_part(0, edit.uncounted);
        take_triangles(false);
        apply_part(edit.uncounted, edit.commands.size());
      }
    } catch (const editing::EditScriptError& e) {
      const std::string where = edit.source.empty() ? site_.name() : edit.source + ":" + std::to_string(e.line);
      throw bad_edit(where + ": " + e.reason);
    }
    m.grow();
    take_triangles(true);

    // The points after.
    std::size_t points_written = 0;
    for (std::size_t k = 0; k < touched.size(); ++k) {
      if (k + kKeysAhead < touched.size()) m.tin.prefetch_key(touched[k + kKeysAhead].id);
      TouchedPoint& t = touched[k];
      t.after_vertex = m.tin.vertex_of(t.id);
      if (!t.after_vertex.is_none()) {
        const std::uint32_t v = t.after_vertex.value();
        if (v >= first_new_vertex) m.state_cache[v] = edit.pending[m.tin.row_of(t.after_vertex)];
        t.after = &m.state(t.after_vertex);
      }
      points_written += t.changed();
    }
    std::size_t triangles_removed = 0, triangles_added = 0;
    net->each([&](const std::array<VertexId, 3>&, int count) { triangles_removed += count < 0, triangles_added += count > 0; });
    const std::size_t triangles_written = triangles_removed + triangles_added;
    // A layer the edit rewrites a large part of (a quarter of its rows or
    // more: a day's import, a long script) is written without its R-tree,
    // which is made again from the rows at the end: per row, a trigger and
    // an update of the tree cost several times what one pass over the layer
    // does (docs/sessions.md).
    const std::size_t live_points = m.tin.size();
    const bool reindex_points = edit.write && 4 * points_written >= live_points && site_.unindex_layer("points");
    const bool reindex_triangles =
        edit.write && 4 * triangles_written >= 2 * live_points && site_.unindex_layer("triangles");
    // An edit that removes a quarter of the layer's rows or more (of about
    // 2n) writes the layer afresh instead: an insert many a statement
    // without the corners' index costs far less than a delete found
    // through it and an insert that updates it. An import of 10^5 points
    // into 10^5 (150 044 of 2·10^5 rows removed) took 4.6-5.3 s so,
    // 5.6-7.4 s row by row; of 10^4 (30 000 removed), afresh was no faster.
    const bool rewrite_triangles = edit.write && 2 * triangles_removed >= live_points;

    // Their rows.
    EditSummary summary;
    std::vector<PointChangeView> changes;
    std::vector<Site::PointRow> added_points;
    std::vector<VertexId> added_vertices;
    std::vector<std::int64_t> removed_fids;
    for (TouchedPoint& t : touched) {
      if (!t.changed()) {
        if (t.after) m.set_fid(t.after_vertex, t.before_fid);
        continue;
      }
      if (!t.before) {
        ++summary.added;
        added_points.push_back({t.id, t.after});
        added_vertices.push_back(t.after_vertex);
      } else if (!t.after) {
        ++summary.removed;
        removed_fids.push_back(t.before_fid);
      } else {
        ++summary.moved;
        m.set_fid(t.after_vertex, t.before_fid);
        if (edit.write) site_.update_point(t.before_fid, *t.after);
      }
      changes.push_back({t.id, t.before, t.after});
    }
    if (edit.write) site_.delete_points(removed_fids);
    const std::int64_t first_fid = edit.write ? site_.insert_points(added_points) : 0;
    for (std::size_t k = 0; k < added_vertices.size(); ++k)
      m.set_fid(added_vertices[k], edit.write ? first_fid + std::int64_t(k) : 0);

    auto fids_of = [&](const std::array<VertexId, 3>& t) {
      std::array<std::int64_t, 3> f{m.fid_of_vertex[t[0].value()], m.fid_of_vertex[t[1].value()],
                                    m.fid_of_vertex[t[2].value()]};
      std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
      return f;
    };
    summary.triangles_removed = triangles_removed;
    summary.triangles_added = triangles_added;
    if (rewrite_triangles) {
      site_.delete_all_triangles();
      insert_triangles(m.tin.triangulation().finite_triangles());
      site_.index_triangle_corners();
    } else if (edit.write) {
      std::vector<std::array<VertexId, 3>> added;
      added.reserve(triangles_added);
      net->each([&](const std::array<VertexId, 3>& t, int count) {
        if (count < 0)
          site_.delete_triangle(fids_of(t));
        else
          added.push_back(t);
      });
      insert_triangles(added);
    }
    if (reindex_points) site_.index_layer("points");
    if (reindex_triangles) site_.index_layer("triangles");

    if (edit.finish) edit.finish(*this);
    if (!edit.write) {
      site_.rollback();
      m.at_current = false;
      return summary;
    }
    if (!edit.kind.empty()) {
      if (state.current < state.newest) site_.delete_versions_after(state.current);
      VersionRecord record;
      record.version = state.current + 1;
      record.time = utc_now();
      record.command = edit.command;
      record.kind = edit.kind;
      record.target = edit.target;
      record.added = summary.added, record.removed = summary.removed, record.moved = summary.moved;
      site_.append_version(record, changes);
      state.current = state.newest = record.version;
    } else {
      state.current = *edit.moves_to;
    }
    ++state.generation;
    store_slots();
    site_.set_state(state);
    site_.touch_contents();
    site_.commit();
    m.generation = state.generation;
    summary.version = state.current;
    return summary;
  } catch (const io::ParseError& e) {
    site_.rollback();
    memory_.reset();
    throw bad_edit(e.what());
  } catch (...) {
    site_.rollback();
    memory_.reset();  // The TIN may hold part of the edit: read the site again next time.
    throw;
  }
}

// Writes the finite triangles (vertex handles, counter-clockwise) to the
// triangles layer, each one's corners rotated so that the smallest fid
// leads; a few thousand rows at a time.
void Session::insert_triangles(std::span<const std::array<VertexId, 3>> triangles) {
  const Memory& m = *memory_;
  constexpr std::size_t kRowsAtATime = 4096;
  std::vector<Site::TriangleRow> rows;
  rows.reserve(std::min(triangles.size(), kRowsAtATime));
  for (const std::array<VertexId, 3>& t : triangles) {
    int lead = 0;
    for (int k = 1; k < 3; ++k)
      if (m.fid_of_vertex[t[k].value()] < m.fid_of_vertex[t[lead].value()]) lead = k;
    Site::TriangleRow& row = rows.emplace_back();
    for (int k = 0; k < 3; ++k) {
      const VertexId v = t[(lead + k) % 3];
      const PointState& p = m.state(v);
      row.corners[k] = {p.x, p.y, p.z};
      row.fids[k] = m.fid_of_vertex[v.value()];
    }
    if (rows.size() == kRowsAtATime) site_.insert_triangles(rows), rows.clear();
  }
  site_.insert_triangles(rows);
}

// --- Creating ----------------------------------------------------------------

EditSummary Session::create(const std::filesystem::path& path, const CreateRequest& request) {
  if (std::filesystem::exists(path))
    throw SiteError(SiteError::Kind::bad_file, path.string() + ": the site exists already");
  const io::PointTable empty;
  const io::PointTable& points = request.points ? *request.points : empty;
  if (request.frame && points.empty())
    throw bad_edit(path.string() + ": a coordinate frame (--lonlat, --utm, --local) is fitted to points: give --from POINTS");
  io::CoordinateFrame frame;
  io::FrameCoordinates working;
  if (request.frame) {
    io::FittedFrame fitted = io::CoordinateFrame::fit(*request.frame, points, request.points_name);
    frame = fitted.frame;
    working = std::move(fitted.working);
  } else {
    working.x = points.x, working.y = points.y, working.z = points.z;
  }
  SiteCrs crs;
  if (frame.geographic()) {
    crs.srs_id = 4326;
  } else if (!points.crs_wkt.empty()) {
    crs.srs_id = 100000;
    crs.name = "the survey's CRS";
    crs.wkt = points.crs_wkt;
  }
  const std::vector<std::string> ids = points.has_ids() ? points.id.strings() : numbered_ids(points.size(), 1);
  EditSummary summary;
  {
    std::unordered_map<std::string, std::size_t> first_of_id;
    for (std::size_t i = 0; i < ids.size(); ++i) {
      const std::string where = request.points_name + ":" + std::to_string(points.source_line[i]);
      if (!valid_id(ids[i])) throw bad_edit(where + ": id '" + ids[i] + "' is not a valid point id (empty, or with a blank or '#')");
      const auto [it, fresh] = first_of_id.emplace(ids[i], i);
      if (!fresh)
        throw bad_edit(where + ": id '" + ids[i] + "' is given twice (first at line " +
                       std::to_string(points.source_line[it->second]) + ")");
    }
  }
  // Written beside the target and renamed when complete: a failed or killed
  // create leaves no half-made site.
  const std::filesystem::path temporary = path.string() + ".creating";
  // A -wal or -shm file without its database is what a deleted site leaves
  // behind; SQLite cannot tell it belongs to no database and would replay
  // it into the new one, so it goes (the temporary's likewise). A rollback
  // journal (the temporary is written with one) SQLite drops itself when
  // its database is empty, as a new one is.
  for (const std::filesystem::path& stale : {temporary, path})
    for (const char* suffix : {"-wal", "-shm"}) std::filesystem::remove(stale.string() + suffix);
  std::filesystem::remove(temporary);
  try {
    Site::create(temporary, crs, frame.to_text());
    {
      Site site(temporary);
      site.begin_edit();
      // Points with the (x, y) of an earlier one are left out (keep-first).
      struct Bits {
        std::size_t operator()(const std::pair<double, double>& p) const {
          return std::hash<double>()(p.first) * 31 + std::hash<double>()(p.second);
        }
      };
      std::unordered_map<std::pair<double, double>, std::size_t, Bits> first_at;
      first_at.reserve(points.size());
      // Written a few thousand at a time.
      constexpr std::size_t kRowsAtATime = 4096;
      std::vector<PointState> states;
      std::vector<Site::PointRow> rows;
      states.reserve(kRowsAtATime);
      rows.reserve(kRowsAtATime);
      auto write_rows = [&] {
        site.insert_points(rows);
        states.clear(), rows.clear();
      };
      for (std::size_t i = 0; i < points.size(); ++i) {
        const auto [it, fresh] = first_at.emplace(std::pair(working.x[i], working.y[i]), i);
        if (!fresh) {
          summary.warnings.push_back(request.points_name + ":" + std::to_string(points.source_line[i]) + ": point '" +
                                     ids[i] + "' has the x and y of point '" + ids[it->second] + "' (line " +
                                     std::to_string(points.source_line[it->second]) + "): left out");
          continue;
        }
        states.push_back({points.x[i], points.y[i], points.z[i], working.x[i], working.y[i],
                          points.has_descriptions() ? std::string(points.description[i]) : std::string()});
        rows.push_back({ids[i], &states.back()});
        if (rows.size() == kRowsAtATime) write_rows();
      }
      write_rows();
      summary.added = points.size() - summary.warnings.size();
      VersionRecord record;
      record.version = 0;
      record.time = utc_now();
      record.command = request.command;
      record.kind = "create";
      record.added = summary.added;
      site.append_version(record, {});
      site.commit();
    }
    {
      // The triangles and the slots: the TIN as a fresh session builds it.
      Session session(temporary);
      session.site_.begin_edit();
      session.load(false);
      const Triangulation& t = session.memory_->tin.triangulation();
      session.site_.delete_all_triangles();  // None yet: the index is made after them.
      const std::vector<std::array<VertexId, 3>> triangles = t.finite_triangles();
      session.insert_triangles(triangles);
      summary.triangles_added = triangles.size();
      session.site_.index_triangle_corners();
      session.store_slots();
      session.site_.index_layers();
      session.site_.set_state({0, 0, 1});
      session.site_.commit();
      session.site_.log_ahead();
    }
    std::filesystem::rename(temporary, path);
  } catch (...) {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    for (const char* suffix : {"-wal", "-shm"}) std::filesystem::remove(temporary.string() + suffix, ignored);
    throw;
  }
  return summary;
}

// --- Edits -------------------------------------------------------------------

namespace {

PointState state_in_frame(const io::CoordinateFrame& frame, double x, double y, double z, std::string description,
                          const std::string& source, std::uint64_t line) {
  const io::FramePoint w = frame.forward({x, y, z}, frame.working_space(), {source, line});
  return {x, y, z, w.x, w.y, std::move(description)};
}

std::string point_text(const char* verb, const SurveyPoint& p) {
  return std::string(verb) + " " + p.id + " " + number_text(p.x) + " " + number_text(p.y) + " " + number_text(p.z);
}

}  // namespace

EditSummary Session::add(const SurveyPoint& point, const std::string& command) {
  Edit edit;
  edit.kind = "add";
  edit.command = command;
  edit.build = [&](Session& s, Edit& e, const SiteState&) {
    if (!valid_id(point.id))
      throw bad_edit(s.site_.name() + ": id '" + point.id + "' is not a valid point id (empty, or with a blank or '#')");
    if (s.memory_->state_of(point.id)) throw bad_edit(s.site_.name() + ": id '" + point.id + "' is in the site already");
    e.set_point(point.id, false,
                state_in_frame(s.memory_->frame, point.x, point.y, point.z, point.description.value_or(""),
                               s.site_.name(), 0),
                1, point_text("add", point));
  };
  return run_edit(edit);
}

EditSummary Session::remove(const std::string& id, const std::string& command) {
  Edit edit;
  edit.kind = "remove";
  edit.command = command;
  edit.build = [&](Session& s, Edit& e, const SiteState&) {
    if (!s.memory_->state_of(id)) throw bad_edit(s.site_.name() + ": unknown id '" + id + "'");
    e.set_point(id, true, std::nullopt, 1, "remove " + id);
  };
  return run_edit(edit);
}

EditSummary Session::move(const SurveyPoint& point, const std::string& command) {
  Edit edit;
  edit.kind = "move";
  edit.command = command;
  edit.build = [&](Session& s, Edit& e, const SiteState&) {
    const std::optional<PointState> old = s.memory_->state_of(point.id);
    if (!old) throw bad_edit(s.site_.name() + ": unknown id '" + point.id + "'");
    e.set_point(point.id, true,
                state_in_frame(s.memory_->frame, point.x, point.y, point.z,
                               point.description.value_or(old->description), s.site_.name(), 0),
                1, point_text("move", point));
  };
  return run_edit(edit);
}

EditSummary Session::apply(std::string_view script, const std::string& script_name, const std::string& command) {
  std::vector<EditCommand> parsed;
  try {
    parsed = editing::parse_edit_script(script);
  } catch (const editing::EditScriptError& e) {
    throw bad_edit(script_name + ":" + std::to_string(e.line) + ": " + e.reason);
  }
  Edit edit;
  edit.kind = "apply";
  for (const EditCommand& c : parsed)
    edit.needs_journal |= c.kind == EditCommand::Kind::undo || c.kind == EditCommand::Kind::redo;
  edit.command = command;
  edit.source = script_name;
  edit.build = [&](Session& s, Edit& e, const SiteState&) {
    e.commands = std::move(parsed);  // The build runs once.
    e.pending_of_command.assign(e.commands.size(), 0);
    constexpr std::size_t kKeysAhead = editing::EditableTin::kKeysAhead;  // See prefetch_key.
    for (std::size_t k = 0; k < e.commands.size(); ++k) {
      if (k + kKeysAhead < e.commands.size()) s.memory_->tin.prefetch_key(e.commands[k + kKeysAhead].id);
      EditCommand& c = e.commands[k];
      if (c.kind != EditCommand::Kind::add && c.kind != EditCommand::Kind::move) continue;
      if (!valid_id(c.id))
        throw bad_edit(script_name + ":" + std::to_string(c.line) + ": id '" + c.id + "' is not a valid point id");
      // A moved point keeps the description it had before the script.
      const std::optional<PointState> old = s.memory_->state_of(c.id);
      const PointState p = state_in_frame(s.memory_->frame, c.x, c.y, c.z, old ? old->description : "", script_name, c.line);
      c.x = p.work_x, c.y = p.work_y;
      e.pending_of_command[k] = static_cast<std::uint32_t>(e.pending.size());
      e.pending.push_back(p);
    }
  };
  return run_edit(edit);
}

EditSummary Session::import(const io::PointTable& points, const std::string& points_name, bool update,
                            const std::string& command) {
  Edit edit;
  edit.kind = "import";
  edit.command = command;
  edit.source = points_name;
  edit.build = [&](Session& s, Edit& e, const SiteState&) {
    std::vector<std::string> ids;
    if (points.has_ids()) {
      ids = points.id.strings();
    } else {
      // Numbered after the largest numeric id of the site.
      std::uint64_t largest = 0;
      for (const auto& [id, state] : s.points()) {
        std::uint64_t n = 0;
        const auto [end, error] = std::from_chars(id.data(), id.data() + id.size(), n);
        if (error == std::errc() && end == id.data() + id.size()) largest = std::max(largest, n);
      }
      ids = numbered_ids(points.size(), largest + 1);
    }
    std::unordered_map<std::string, std::size_t> first_of_id;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const std::string where = points_name + ":" + std::to_string(points.source_line[i]);
      if (!valid_id(ids[i])) throw bad_edit(where + ": id '" + ids[i] + "' is not a valid point id (empty, or with a blank or '#')");
      const auto [it, fresh] = first_of_id.emplace(ids[i], i);
      if (!fresh)
        throw bad_edit(where + ": id '" + ids[i] + "' is given twice (first at line " +
                       std::to_string(points.source_line[it->second]) + ")");
      const std::optional<PointState> old = s.memory_->state_of(ids[i]);
      if (old && !update) throw bad_edit(where + ": id '" + ids[i] + "' is in the site already (use --update to move it)");
      std::string description = points.has_descriptions() ? std::string(points.description[i]) : old ? old->description : "";
      const PointState p =
          state_in_frame(s.memory_->frame, points.x[i], points.y[i], points.z[i], std::move(description), points_name,
                         points.source_line[i]);
      e.set_point(ids[i], old.has_value(), p, points.source_line[i],
                  ids[i] + " " + number_text(points.x[i]) + " " + number_text(points.y[i]) + " " +
                      number_text(points.z[i]));
    }
  };
  return run_edit(edit);
}

namespace {

// Whether `version` is switched off at `current`: the last switch of it at
// or before `current` is a disable.
bool is_disabled(const std::vector<VersionRecord>& versions, std::uint64_t version, std::uint64_t current) {
  bool disabled = false;
  for (const VersionRecord& r : versions)
    if (r.version <= current && r.target == version) disabled = r.kind == "disable";
  return disabled;
}

}  // namespace

EditSummary Session::disable(std::uint64_t version, const std::string& command) {
  Edit edit;
  edit.kind = "disable";
  edit.command = command;
  edit.target = version;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    if (version == 0 || version > state.current)
      throw bad_edit(s.site_.name() + ": no version " + std::to_string(version) + " to disable (versions 1 to " +
                     std::to_string(state.current) + ")");
    if (is_disabled(s.site_.versions(), version, state.current))
      throw bad_edit(s.site_.name() + ": version " + std::to_string(version) + " is disabled already");
    const std::vector<PointChange> changes = s.site_.changes_of(version);
    for (auto it = changes.rbegin(); it != changes.rend(); ++it) {
      if (s.memory_->state_of(it->id) != it->after)
        throw bad_edit(s.site_.name() + ": cannot disable version " + std::to_string(version) + ": point '" + it->id +
                       "' was changed by a later version");
      e.set_point(it->id, it->after.has_value(), it->before, version, "disable of version " + std::to_string(version));
    }
  };
  return run_edit(edit);
}

EditSummary Session::enable(std::uint64_t version, const std::string& command) {
  Edit edit;
  edit.kind = "enable";
  edit.command = command;
  edit.target = version;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    if (version == 0 || version > state.current || !is_disabled(s.site_.versions(), version, state.current))
      throw bad_edit(s.site_.name() + ": version " + std::to_string(version) + " is not disabled");
    for (const PointChange& change : s.site_.changes_of(version)) {
      if (s.memory_->state_of(change.id) != change.before)
        throw bad_edit(s.site_.name() + ": cannot enable version " + std::to_string(version) + ": point '" +
                       change.id + "' was changed by a later version");
      e.set_point(change.id, change.before.has_value(), change.after, version,
                  "enable of version " + std::to_string(version));
    }
  };
  return run_edit(edit);
}

// --- Versions ----------------------------------------------------------------

EditSummary Session::undo(std::uint64_t steps) {
  Edit edit;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    if (steps > state.current)
      throw bad_edit(s.site_.name() + ": cannot undo " + std::to_string(steps) + " versions, only " +
                     std::to_string(state.current) + " to undo");
    e.moves_to = state.current - steps;
    s.move_to(*e.moves_to, e);
  };
  return run_edit(edit);
}

EditSummary Session::redo(std::uint64_t steps) {
  Edit edit;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    if (steps > state.newest - state.current)
      throw bad_edit(s.site_.name() + ": cannot redo " + std::to_string(steps) + " versions, only " +
                     std::to_string(state.newest - state.current) + " to redo");
    e.moves_to = state.current + steps;
    s.move_to(*e.moves_to, e);
  };
  return run_edit(edit);
}

EditSummary Session::restore(std::uint64_t version) {
  Edit edit;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    if (version > state.newest)
      throw bad_edit(s.site_.name() + ": no version " + std::to_string(version) + " (versions 0 to " +
                     std::to_string(state.newest) + ")");
    e.moves_to = version;
    s.move_to(version, e);
  };
  return run_edit(edit);
}

// --- Looking -----------------------------------------------------------------

std::vector<VersionRecord> Session::log() {
  site_.begin_read();
  std::vector<VersionRecord> versions;
  try {
    versions = site_.versions();
  } catch (...) {
    site_.rollback();
    throw;
  }
  site_.rollback();
  return versions;
}

SiteState Session::state() {
  site_.begin_read();
  const SiteState state = site_.state();
  site_.rollback();
  return state;
}

VersionDiff Session::diff(std::uint64_t from, std::uint64_t to) {
  // The points: the stored changes between the two versions composed, going
  // up from the lower: an id's first `before` is its state there, its last
  // `after` its state at the higher.
  std::map<std::string, std::pair<std::optional<PointState>, std::optional<PointState>>> net;
  Edit edit;
  edit.write = false;
  edit.build = [&](Session& s, Edit& e, const SiteState& state) {
    for (std::uint64_t v : {from, to})
      if (v > state.newest)
        throw bad_edit(s.site_.name() + ": no version " + std::to_string(v) + " (versions 0 to " +
                       std::to_string(state.newest) + ")");
    for (std::uint64_t v = std::min(from, to) + 1; v <= std::max(from, to); ++v)
      for (const PointChange& c : s.site_.changes_of(v)) {
        auto [it, fresh] = net.try_emplace(c.id, c.before, c.after);
        if (!fresh) it->second.second = c.after;
      }
    // The triangles: the TIN taken to `from` uncounted, then on to `to`.
    s.move_to(from, e);
    e.uncounted = e.commands.size();
    const bool forward = from <= to;
    for (std::uint64_t v = from; v != to; forward ? ++v : --v) {
      const std::uint64_t version = forward ? v + 1 : v;
      std::vector<PointChange> changes = s.site_.changes_of(version);
      if (!forward) std::reverse(changes.begin(), changes.end());
      for (const PointChange& c : changes)
        e.set_point(c.id, (forward ? c.before : c.after).has_value(), forward ? c.after : c.before, version,
                    "version " + std::to_string(version));
    }
  };
  const EditSummary counted = run_edit(edit);
  VersionDiff diff;
  diff.triangles_removed = counted.triangles_removed;
  diff.triangles_added = counted.triangles_added;
  for (const auto& [id, states] : net) {
    const auto& old_state = from <= to ? states.first : states.second;
    const auto& new_state = from <= to ? states.second : states.first;
    if (old_state == new_state) continue;
    (!old_state ? diff.added : !new_state ? diff.removed : diff.moved).push_back(id);
  }
  return diff;
}

io::Mesh Session::mesh(std::optional<std::uint64_t> version) {
  io::Mesh mesh;
  Edit there;
  there.write = false;
  there.build = [&](Session& s, Edit& e, const SiteState& state) {
    const std::uint64_t target = version.value_or(state.current);
    if (target > state.newest)
      throw bad_edit(s.site_.name() + ": no version " + std::to_string(target) + " (versions 0 to " +
                     std::to_string(state.newest) + ")");
    s.move_to(target, e);
  };
  // In the same transaction: the stored points (the vertices at opening)
  // in one pass, the ones the look made from memory.
  there.finish = [&](Session& s) {
    const Memory& m = *s.memory_;
    const Triangulation& t = m.tin.triangulation();
    std::unordered_map<std::int64_t, std::pair<std::string, PointState>> stored;
    stored.reserve(t.vertex_count());
    s.site_.read_points([&](std::int64_t fid, const std::string& id, const PointState& p) { stored.try_emplace(fid, id, p); });
    struct Named {
      std::string id;
      PointState point;
      VertexId vertex;
    };
    std::vector<Named> live;
    live.reserve(t.vertex_count());
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v) {
      const VertexId vertex(v);
      if (!t.is_live(vertex)) continue;
      const auto cached = m.state_cache.find(v);
      const auto it = stored.find(m.fid_of_vertex[v]);
      if (cached != m.state_cache.end() && (it == stored.end() || v >= m.stored_vertex_slots))
        live.push_back({m.tin.key_of(vertex).str(), cached->second, vertex});
      else if (it != stored.end())
        live.push_back({it->second.first, it->second.second, vertex});
      else
        throw SiteError(SiteError::Kind::bad_file, s.site_.name() + ": the file is corrupt (vertex " +
                                                       std::to_string(v) + " names no point)");
    }
    std::sort(live.begin(), live.end(), [](const Named& a, const Named& b) { return a.id < b.id; });
    std::vector<std::uint32_t> index(t.vertex_slot_count(), 0);
    mesh.vertices.reserve(live.size());
    for (const Named& n : live) {
      index[n.vertex.value()] = static_cast<std::uint32_t>(mesh.vertices.size());
      mesh.vertices.push_back({n.point.x, n.point.y, n.point.z});
    }
    mesh.triangles.reserve(2 * live.size());
    for (std::size_t slot = 0; slot < t.triangle_slot_count(); ++slot) {
      const std::array<VertexId, 3> c = corners_of(t, slot);
      if (is_finite(c)) mesh.triangles.push_back({index[c[0].value()], index[c[1].value()], index[c[2].value()]});
    }
  };
  run_edit(there);
  return mesh;
}

SiteInfo Session::info() {
  site_.begin_read();
  SiteInfo info;
  try {
    const SiteState state = site_.state();
    info.current = state.current, info.newest = state.newest;
    info.points = site_.point_count();
    info.triangles = site_.triangle_count();
    info.frame = io::CoordinateFrame::from_text(site_.frame_text(), site_.name() + " (tin_frame)").description();
    info.crs = site_.crs();
  } catch (...) {
    site_.rollback();
    throw;
  }
  site_.rollback();
  return info;
}

std::vector<std::pair<std::string, PointState>> Session::points() {
  std::vector<std::pair<std::string, PointState>> out;
  site_.read_points([&](std::int64_t, const std::string& id, const PointState& p) { out.emplace_back(id, p); });
  std::sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  return out;
}

}  // namespace tin::session
