// A planar Delaunay triangulation kept exact under insertion, following
// Kao, Mount, Saalfeld, "Dynamic Maintenance of Delaunay Triangulations"
// (insertion and point location after Guibas, Knuth, Sharir).
//
// Representation (see docs/design.md for what it cost and bought):
// - Flat arrays indexed by 32-bit handles. A triangle slot holds its three
//   vertices in counter-clockwise order and its three neighbours;
//   neighbour(t, i) lies across the edge opposite vertex(t, i).
// - The convex hull is closed by three symbolic frame vertices "at infinity"
//   (a limit construction, see core/src/frame_predicates.hpp). Every point of
//   the plane lies in the frame's root triangle, so the history DAG and the
//   buckets always have a real root, and points may be added anywhere. The
//   triangles with a frame vertex are not part of the TIN: finite_triangles()
//   is exactly the Delaunay triangulation D(P) of the points, hull included.
// - Ties (cocircular and collinear points) are broken by a symbolic
//   perturbation keyed on the lexicographic order of (x, y), so D(P) is unique:
//   every insertion order and every point-location method gives the same
//   triangles.
//
// Complexity: with the history DAG or bucketing and random insertion order,
// O(log n) expected per insertion (Guibas-Knuth-Sharir); the spatial order
// with walking is the practical fast path for bulk builds (Amenta-Choi-Rote).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "tin/ids.hpp"
#include "tin/point.hpp"
#include "tin/slot_array.hpp"
#include "tin/change.hpp"
#include "tin/statistics.hpp"

namespace tin {

// How an insertion finds the triangle that contains its point.
enum class LocateMethod : std::uint8_t {
  history_dag,  // Guibas-Knuth-Sharir history graph: online, no advance knowledge.
  bucketing,    // Conflict lists of the points of a batch known in advance.
  walk,         // Visibility walk: in a batch from the last triangle touched (fast with spatial
                // order), online from a vertex near the point (a grid of vertices, walk_starts.hpp).
};

// The order in which insert_batch() inserts its points.
enum class InsertionOrder : std::uint8_t {
  automatic,  // What the locate method is analysed for: random for the DAG and
              // bucketing, spatial for the walk.
  random,     // A uniformly random permutation drawn from Options::seed.
  given,      // The order of the input (the paper's sorted experiments need it).
  spatial,    // Biased randomized insertion order, rounds sorted along a Hilbert curve.
};

// How remove() finds D_Gamma, the Delaunay triangulation of the polygon of a
// removed vertex's neighbours. Both give the same triangles and the same swaps
// (D_Gamma is unique under the perturbation); they differ in cost only.
enum class RemovalMethod : std::uint8_t {
  automatic,           // A star of 5 to 8 finite vertices is decided in place by a tree of in-circle
                       // tests, one of at most 16 (and at most one frame vertex) by cutting ears with
                       // empty circles, otherwise as star_triangulation;
                       // outside the DAG UnSwap's outcome is then written at once, with it the DAG
                       // follows UnSwap flip by flip, as the paper's way (the same nodes).
  star_triangulation,  // Always the paper's way: the star's vertices inserted into a scratch triangulation.
};

struct Options {
  LocateMethod locate = LocateMethod::history_dag;
  std::uint64_t seed = 1;  // Seeds the triangulation's own generator (orders, rounds).
  // Keep last_update() (the triangles each update destroyed and created).
  // A bulk build that nobody watches can switch it off.
  bool record_changes = true;
  // How many versions restore() can go back to (0 switches the journal off).
  // The journal costs about 20 bytes per swap or split kept.
  std::size_t max_versions = 100000;
  // Rebuild the history DAG when the requests since the last rebuild exceed
  // the live points (Section 4), so that its depth stays O(log n) under long
  // sequences of insertions and deletions. Undo survives it.
  bool reorganize = true;
  // With the history DAG: removing the vertex that the previous update
  // inserted puts the DAG back as it was before that insertion (the TIN is
  // the same again, being unique) instead of adding history, so that
  // toggling one point (Section 3's pathological sequence, or undoing and
  // redoing one survey edit) costs O(log n) a request instead of a DAG path
  // that grows with every toggle. Neither request then counts towards the
  // reorganization rule: the DAG holds neither. The paper adds history; the
  // experiments switch this off to measure its way.
  bool revert_dag_on_removal = true;
  RemovalMethod removal = RemovalMethod::automatic;  // Cost only: the TIN and the swaps are the same.
  // Threads a batch may use (0: as many as the hardware has). With two or
  // more, a batch of at least kMinimumBatchInHalves points into an empty
  // triangulation that nothing watches (the walk, InsertionOrder spatial or
  // automatic, no journal, no change recording, no slot watch) is built as
  // two halves at once and merged along their seam (core/src/batch_in_halves.cpp).
  // The TIN is the same; the handles differ (each half is in its own
  // spatial order, the lower one's points first), and so do the triangles'
  // slots and the corner each slot's record starts with.
  unsigned build_threads = 1;
};

// The outcome of inserting one point. When a vertex with the same (x, y)
// exists already, nothing changes: `vertex` is that vertex and `inserted` is false.
struct InsertResult {
  VertexId vertex;
  bool inserted = false;
};

// A point of a batch that repeated the (x, y) of an earlier point of the
// triangulation or of the batch; the first one is kept.
struct DuplicatePoint {
  std::size_t input_index = 0;  // Index in the batch.
  VertexId kept;                // The vertex that holds that (x, y).
};

struct BatchResult {
  std::vector<VertexId> vertex_of_input;  // Per input point: its vertex (the kept one for duplicates).
  std::vector<DuplicatePoint> duplicates;
};

// The triangles of the TIN (finite triangles only) that the last update
// destroyed and created, as slots: `removed` lists the slots whose triangle
// from before the update died, `added` the slots that hold a triangle made by
// the update. A slot can be in both (its old triangle died, the slot was reused).
struct UpdateDelta {
  std::vector<TriangleId> removed;
  std::vector<TriangleId> added;
};

// Where a point lies relative to the current triangulation.
struct Location {
  enum class Kind : std::uint8_t { in_triangle, on_edge, on_vertex };
  Kind kind = Kind::in_triangle;
  TriangleId triangle;  // A live triangle whose closure contains the point.
  int index = -1;       // on_edge: the edge opposite vertex(triangle, index); on_vertex: that vertex.
};

// Heap bytes held, by part: the mesh itself (vertices with their attributes,
// triangles, free lists) and the point-location history (DAG or buckets).
struct MemoryUsage {
  std::size_t mesh_bytes = 0;
  std::size_t history_bytes = 0;
};

struct ValidationReport {
  bool ok = true;
  std::vector<std::string> problems;  // One sentence per broken property, empty when ok.
};

class HistoryDag;
class PointBuckets;
class Journal;
class WalkStarts;
class SlotEvents;
struct RemovalScratch;

class Triangulation {
 public:
  explicit Triangulation(Options options = {});
  ~Triangulation();
  Triangulation(Triangulation&&) noexcept;
  Triangulation& operator=(Triangulation&&) noexcept;
  Triangulation(const Triangulation&) = delete;
  Triangulation& operator=(const Triangulation&) = delete;

  // --- Updates -------------------------------------------------------------

  // Inserts one point online (any locate method; bucketing falls back to the
  // DAG-free walk for a point it was not told about in advance).
  // `p` must be finite (no NaN or infinity): a broken contract.
  InsertResult insert(Point2 p, double z = 0.0, std::optional<std::uint64_t> user_id = std::nullopt);

  // Inserts a batch known in advance, in `order`. Vertex handles are issued
  // in insertion order (for memory locality; built in two halves, each half's
  // own order, Options::build_threads); BatchResult::vertex_of_input maps
  // each input point to its vertex. `z` is empty or as long as `points`. All
  // coordinates must be finite.
  // `progress`, when given, is called now and then with the points inserted
  // so far and the batch's size (every 2^16 points, and at the end), for a
  // progress bar; it must not touch the triangulation.
  using BatchProgress = std::function<void(std::size_t done, std::size_t total)>;
  BatchResult insert_batch(std::span<const Point2> points, std::span<const double> z = {},
                           InsertionOrder order = InsertionOrder::automatic, const BatchProgress& progress = {});
  // The same batch, the same handles and triangles, with the arrays taken
  // over: they are permuted into insertion order where they lie (4 bytes per
  // point aside while permuting) and become the vertex arrays, instead of
  // being copied while the caller keeps them alive. That saves their 24
  // bytes per point at a bulk build's peak when the triangulation has no
  // vertex slots yet; with slots issued already, the permuted arrays are
  // appended (a copy, as with spans) and then freed.
  BatchResult insert_batch(std::vector<Point2>&& points, std::vector<double>&& z,
                           InsertionOrder order = InsertionOrder::automatic, const BatchProgress& progress = {});

  // Removes a live vertex, hull vertices included, by the paper's method:
  // the Delaunay triangulation of its star polygon (found in place for small
  // stars outside the DAG, see RemovalMethod), then edge swaps in the
  // reverse order of an insertion. Returns false (and changes nothing) when
  // v is not live. The handle stays reserved: restoring an earlier version
  // brings the vertex back under the same handle.
  bool remove(VertexId v);
  // Removes each vertex in turn, exactly as remove() on each would (one
  // version each, the same triangles, journal and handles; a victim not live
  // by its turn is passed over), and returns how many were removed. Knowing
  // the next victims, it fetches their vertex links and stars into the cache
  // ahead of their turn, so that a removal no longer starts from a cold
  // chain of dependent loads. `removed`, when given, is called with the
  // index of each victim just removed (last_update() is that removal's); it
  // must not change the triangulation.
  std::size_t remove_each(std::span<const VertexId> victims,
                          const std::function<void(std::size_t index)>& removed = {});

  // A hint for a caller that knows where its next insertion goes a few
  // loads before it can make it (an editor looking up the new point's key):
  // it starts loading what inserting at p reads first, so that those cache
  // misses overlap the caller's own. It changes nothing; any point is
  // allowed.
  void prefetch_insertion(Point2 p) const;

  // --- Versions --------------------------------------------------------------
  // Every update that changes the TIN (an insertion, a removal, a batch) makes
  // a new version. restore() returns to any kept version by replaying the
  // journal of swaps and splits, in time proportional to the changes undone;
  // a new update after an undo drops the versions after the current one.

  std::uint64_t version() const;
  std::uint64_t oldest_version() const;  // The oldest version restore() can reach.
  std::uint64_t newest_version() const;  // The end of the redo line.
  bool restore(std::uint64_t version);   // False (nothing changes) outside [oldest, newest].
  bool undo(std::uint64_t steps = 1);
  bool redo(std::uint64_t steps = 1);
  // The primitive changes that led from `version - 1` to `version`, in order
  // (empty outside the kept versions).
  std::vector<Change> changes_of_version(std::uint64_t version) const;

  // --- The TIN -------------------------------------------------------------

  std::size_t vertex_count() const { return live_vertex_count_; }  // Finite, live vertices.
  std::size_t vertex_slot_count() const { return points_.size(); }  // Handles ever issued.
  bool is_live(VertexId v) const;
  Point2 point(VertexId v) const { return points_[v.value()]; }  // Bit-for-bit as given.
  double elevation(VertexId v) const { return elevations_[v.value()]; }
  std::optional<std::uint64_t> user_id(VertexId v) const;

  // The three frame vertices are not live vertices and have no coordinates.
  static bool is_frame(VertexId v) { return v.value() >= kFirstFrameVertex && !v.is_none(); }

  std::size_t triangle_slot_count() const { return triangles_.size(); }
  bool is_live(TriangleId t) const { return !triangles_[t.value()].vertices[0].is_none(); }
  bool is_finite(TriangleId t) const;  // Live and without a frame vertex.
  VertexId vertex(TriangleId t, int i) const { return triangles_[t.value()].vertices[i]; }
  TriangleId neighbour(TriangleId t, int i) const { return triangles_[t.value()].neighbours[i]; }
  std::size_t finite_triangle_count() const;

  // The finite triangles, counter-clockwise, in slot order.
  std::vector<std::array<VertexId, 3>> finite_triangles() const;
  // The hull vertices in counter-clockwise order (all of them, collinear ones included).
  std::vector<VertexId> convex_hull() const;

  // Locates p (any finite point) without changing anything.
  Location locate(Point2 p) const;
  // The live vertex at exactly (x, y), or none.
  VertexId find_vertex(Point2 p) const;

  const Statistics& statistics() const { return stats_; }
  const UpdateDelta& last_update() const { return last_update_; }
  const Options& options() const { return options_; }
  // Switches change recording (Options::record_changes) between updates, so
  // that a bulk load nobody watches skips it (its consumers start from the
  // whole mesh) and later edits are recorded again. last_update() is cleared.
  void set_record_changes(bool record) {
    options_.record_changes = record;
    last_update_ = {};
  }
  // Starts the history afresh between updates: the current TIN becomes
  // version 0, the only one restore() can reach, and at most `max_versions`
  // are kept from now on (Options::max_versions). A bulk load that nobody
  // will undo is built without a journal and then given one.
  void reset_history(std::size_t max_versions);
  MemoryUsage memory_usage() const;

  // Checks topology (neighbour symmetry, counter-clockwise orientation, the
  // vertex-to-triangle links, Euler's formula) and the empty-circle property of
  // every edge with the exact, perturbed predicates. Costs O(n).
  ValidationReport validate() const;

  static constexpr std::uint32_t kFirstFrameVertex = tin::kFirstFrameVertex;
  // Below this a batch is built on one thread (Options::build_threads): the
  // seam's share of the work is too large for two halves to pay.
  static constexpr std::size_t kMinimumBatchInHalves = std::size_t(1) << 15;

  // A triangle slot: its corners counter-clockwise and the neighbours across
  // the edges opposite them, side by side so that one cache line serves both.
  struct TriangleRecord {
    std::array<VertexId, 3> vertices;
    std::array<TriangleId, 3> neighbours;
  };
  // The triangle slots as a vector: a std::vector whose allocator lets the
  // batch built in halves lend storage it has not written (slot_array.hpp);
  // otherwise the same as with std::allocator.
  using TriangleSlots = std::vector<TriangleRecord, LentSlotAllocator<TriangleRecord>>;

  // --- Handing the arrays over ---------------------------------------------
  // The slots of a triangulation that is no longer needed, taken over instead
  // of copied, for a writer that reorders them where they lie: per vertex
  // slot its point() and elevation(), per triangle slot its record (as
  // vertex() and neighbour() give them; frame triangles and dead slots
  // included, a dead slot holding none throughout). `tin` is left empty,
  // with its options.
  struct Arrays {
    std::vector<Point2> points;
    std::vector<double> elevations;
    TriangleSlots triangles;
  };
  static Arrays into_arrays(Triangulation&& tin);

  // --- Storing and opening again -------------------------------------------
  // A store that keeps a triangulation's slots (a survey site file) opens it
  // again from them without inserting a point: per vertex slot its point()
  // and elevation(), per triangle slot its record (corners and neighbours as
  // vertex() and neighbour() give them, frame triangles included; a dead
  // slot holds none throughout). Each vertex's triangle, the live counts and
  // the free slots are rebuilt in O(n), and every handle stays what it was.
  // The result is version 0 of its own history (Options::max_versions from
  // now on); a history DAG (LocateMethod::history_dag) is built by a
  // reorganization. Returns none, with the reason in `problem`, when the
  // slots are not a triangulation of this kind: a corner or neighbour out of
  // range or dead, a non-finite point, a triangle that is not
  // counter-clockwise (exact, frame rules included), neighbours that do not
  // name each other across the same edge, an edge without a neighbour other
  // than the frame's three, or counts against Euler's formula. The
  // empty-circle property is not checked here (validate() does, in O(n)
  // exact in-circle tests).
  // The arrays are taken over (a caller that keeps its own passes copies).
  static std::optional<Triangulation> open_slots(Options options, std::vector<Point2> points,
                                                 std::vector<double> elevations, TriangleSlots triangles,
                                                 std::string* problem = nullptr);
  // For such a store, while watching: the triangle slots whose records were
  // written (made, reused, released, or given a new neighbour) since the
  // last take_written_slots(), so that it rewrites only those; vertex slots
  // are only ever appended. A slot may be listed more than once.
  void set_slot_watch(bool watch) {
    watch_slots_ = watch;
    written_slots_.clear();
  }
  std::vector<TriangleId> take_written_slots() { return std::exchange(written_slots_, {}); }

 private:
  // Algorithms, in core/src: triangulation.cpp (bookkeeping, batches),
  // insertion.cpp (split, flip, SwapTest), point_location.cpp (walk, buckets),
  // validation.cpp.
  VertexId add_vertex_slot(Point2 p, double z);
  std::vector<std::uint32_t> insertion_sequence(std::span<const Point2> points, InsertionOrder order);
  // A batch's second half: its points are in slots first, first + 1, ... in
  // the order `sequence` (input index per slot). `result` lends its memory
  // (vertex_of_input may hold anything of the batch's size).
  BatchResult insert_slots(std::uint32_t first, std::span<const std::uint32_t> sequence,
                           const BatchProgress& progress, BatchResult result);
  // insert_slots() without its bookkeeping (the buckets, end_update): the
  // points of slots first, first + 1, ... inserted and their duplicates
  // resolved. Input indices (the values of `sequence`) index
  // vertex_of_input, which gets an entry for each of them and no other (the
  // two halves of a batch fill one array); `duplicates` gets this
  // sequence's, sorted by input index.
  void insert_sequence(std::uint32_t first, std::span<const std::uint32_t> sequence,
                       std::span<VertexId> vertex_of_input, std::vector<DuplicatePoint>& duplicates,
                       const BatchProgress& progress);
  // Building a batch as two halves (Options::build_threads, core/src/batch_in_halves.cpp).
  // Whether a batch of `count` points in `order` qualifies.
  bool builds_in_halves(InsertionOrder order, std::size_t count) const;
  // The insertion sequence of such a batch: the points below a median first,
  // `left` of them, then the others, each half in its own spatial order (the
  // two sorted at once). `left` is 0, and the sequence the usual one, when
  // no median balances the halves.
  std::vector<std::uint32_t> sequence_in_halves(std::span<const Point2> points, std::size_t& left);
  // The batch of that sequence into the empty triangulation (its slots made
  // here, each half's by its own thread); release_input, when given, is
  // called once `points` and `z` are read.
  BatchResult insert_in_halves(std::span<const Point2> points, std::span<const double> z,
                               std::span<const std::uint32_t> sequence, std::size_t left,
                               const std::function<void()>& release_input, const BatchProgress& progress,
                               BatchResult result);
  friend class BatchInHalves;
  InsertResult insert_vertex(VertexId v, const Location& where);
  Location locate_vertex(VertexId v);
  Location walk(const Point2& p, TriangleId start, std::uint64_t* moves) const;
  TriangleId walk_start(const Point2& p) const;  // Near p from walk_starts_, else the last triangle.
  void rebuild_walk_starts();
  Location classify(TriangleId t, const Point2& p) const;
  // Whether a split or a flip writes its first triangle into the slot it
  // replaces (release_triangle() then make_triangle() taking that slot back)
  // instead of taking slots off the free list: not for the history DAG and
  // the buckets, which map old slots to new ones while both are alive.
  bool rewrites_in_place() const { return !dag_ && !buckets_; }
  TriangleId make_triangle(VertexId a, VertexId b, VertexId c);
  void remake_triangle(TriangleId t, VertexId a, VertexId b, VertexId c);  // In place: see rewrites_in_place().
  void release_triangle(TriangleId t);
  // Defined here so that the insertion's loop inlines them (from
  // insertion.cpp GCC called relink out of line); with relink's index found
  // without a loop, a bulk build at 10^5 ran 4.6% fewer instructions.
  int index_of_neighbour(TriangleId t, TriangleId u) const {  // u: one of t's neighbours.
    const auto& n = triangles_[t.value()].neighbours;
    return n[0] == u ? 0 : (n[1] == u ? 1 : 2);
  }
  // Points the neighbour `outer` (if any) that faced `old` at `replacement`
  // (old must be one of outer's neighbours).
  void relink(TriangleId outer, TriangleId old, TriangleId replacement) {
    if (outer.is_none()) return;
    if (watch_slots_) written_slots_.push_back(outer);
    triangles_[outer.value()].neighbours[index_of_neighbour(outer, old)] = replacement;
  }
  int index_of_vertex(TriangleId t, VertexId v) const;
  std::pair<TriangleId, int> triangle_with_edge(VertexId a, VertexId b) const;
  void split_triangle(TriangleId t, VertexId p);
  void split_edge(TriangleId t, int i, VertexId p);
  std::array<TriangleId, 2> flip_edge(TriangleId t, int i);
  void merge_triangle(VertexId p);
  void merge_edge(VertexId p, VertexId a, VertexId b);
  void swap_test(VertexId p);  // SwapTest on the triangles queued in pending_swap_tests_.
  void remove_vertex(VertexId p, bool dag_follows);  // dag_follows: the DAG sees every step.
  // remove_each()'s step `depth` down the chain of p's star: 0 fetches p's
  // first triangle, d > 0 the ring d triangles away from it both ways.
  void fetch_star_ahead(VertexId p, int depth) const;
  TriangleId slot_of_triangle(const std::array<VertexId, 3>& corners) const;  // The live slot with those corners.
  void gather_star(VertexId p);           // Gamma, the star triangles and their outer neighbours.
  bool star_delaunay_by_ears(VertexId p); // D_Gamma of removal_scratch_->gamma, in place; false: not found.
  void star_delaunay_of_quad();           // D_Gamma of a star of four finite vertices: one in-circle test.
  bool star_delaunay_by_tree();           // D_Gamma of 5 to 8 finite vertices by a decision tree; false: undecided.
  void star_delaunay_by_insertion();      // D_Gamma by the paper's scratch triangulation.
  void plan_unswap(VertexId p);           // UnSwap's order of swaps along D_Gamma, and the final merge.
  void unswap_star(VertexId p);           // The plan by flips and a merge (the DAG sees each step).
  void rewrite_star(VertexId p);          // The plan's outcome written directly, slot for slot.
  void redistribute(std::span<const TriangleId> old, std::span<const TriangleId> created, VertexId inserted);
  void relabel_vertex(VertexId from, VertexId to);
  void apply(const Change& change);
  void clear_mesh();  // Back to the empty TIN, keeping the arrays' memory (scratch triangulations).
  void reorganize();
  // An update: begin, change, end. `requests` counts the paper's requests for
  // the reorganization rule; `new_version` is false for restore().
  // `keeps_dag_checkpoint`: the update is the removal that reverts the DAG.
  void begin_update(bool new_version = true, bool keeps_dag_checkpoint = false);
  void end_update(std::size_t requests, bool new_version = true);

  Options options_;
  std::mt19937_64 random_;

  // Vertices, indexed by VertexId.
  SlotArray<Point2> points_;
  std::vector<double> elevations_;
  SlotArray<TriangleId> vertex_triangle_;  // A live triangle at the vertex; none when not live.
  std::vector<std::uint64_t> user_ids_;      // Allocated on the first user id.
  std::vector<bool> has_user_id_;
  std::size_t live_vertex_count_ = 0;

  // Triangles, indexed by TriangleId.
  SlotArray<TriangleRecord, LentSlotAllocator<TriangleRecord>> triangles_;
  std::vector<TriangleId> free_triangles_;     // Dead slots, reused first (they are warm in cache).
  TriangleId last_triangle_;                   // Start of the next walk.

  std::unique_ptr<HistoryDag> dag_;
  // The vertex the previous update inserted, while the DAG holds a checkpoint
  // from before that insertion (Options::revert_dag_on_removal).
  VertexId revertible_insertion_;
  std::unique_ptr<PointBuckets> buckets_;
  std::unique_ptr<WalkStarts> walk_starts_;  // LocateMethod::walk: where online insertions start walking.
  std::uint64_t steps_on_coarse_walk_starts_ = 0;  // Walk steps since the grid became too coarse.
  std::unique_ptr<Journal> journal_;
  std::uint64_t requests_ = 0;                    // t: insertions and deletions requested so far.
  std::uint64_t requests_at_reorganization_ = 0;  // t0.
  std::uint64_t changes_in_update_ = 0;
  std::unique_ptr<RemovalScratch> removal_scratch_;  // remove()'s buffers, reused.

  Statistics stats_;
  UpdateDelta last_update_;
  // Change recording (Options::record_changes): what the current update did
  // to the slots, which end_update() turns into last_update().
  std::unique_ptr<SlotEvents> slot_events_;
  std::vector<TriangleId> pending_swap_tests_;   // SwapTest's explicit stack.
  bool watch_slots_ = false;
  std::vector<TriangleId> written_slots_;  // set_slot_watch(): slots whose corners changed.
};

}  // namespace tin
