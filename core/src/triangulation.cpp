// Construction, accessors, and the update bookkeeping of Triangulation.
#include "tin/triangulation.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>

#include "frame_predicates.hpp"
#include "history_dag.hpp"
#include "journal.hpp"
#include "point_buckets.hpp"
#include "removal_scratch.hpp"
#include "slot_events.hpp"
#include "spatial_order.hpp"
#include "walk_starts.hpp"

namespace tin {

Triangulation::Triangulation(Options options)
    : options_(options),
      random_(options.seed),
      journal_(std::make_unique<Journal>(options.max_versions)),
      slot_events_(std::make_unique<SlotEvents>()) {
  if (options_.locate == LocateMethod::bucketing) buckets_ = std::make_unique<PointBuckets>();
  if (options_.locate == LocateMethod::walk) walk_starts_ = std::make_unique<WalkStarts>();
  // The root: the frame's triangle, which contains the whole plane.
  const bool record = options_.record_changes;
  options_.record_changes = false;
  last_triangle_ = make_triangle(FramePredicates::frame_vertex(0), FramePredicates::frame_vertex(1),
                                 FramePredicates::frame_vertex(2));
  options_.record_changes = record;
  if (options_.locate == LocateMethod::history_dag) dag_ = std::make_unique<HistoryDag>(last_triangle_);
  stats_.triangles_created = 0;
}

void Triangulation::clear_mesh() {
  points_.clear();
  elevations_.clear();
  vertex_triangle_.clear();
  triangles_.clear();
  free_triangles_.clear();
  live_vertex_count_ = 0;
  if (walk_starts_) walk_starts_->clear();
  steps_on_coarse_walk_starts_ = 0;
  stats_ = {};
  revertible_insertion_ = VertexId::none();
  last_triangle_ = make_triangle(FramePredicates::frame_vertex(0), FramePredicates::frame_vertex(1),
                                 FramePredicates::frame_vertex(2));
  if (dag_) dag_ = std::make_unique<HistoryDag>(last_triangle_);
}

Triangulation::~Triangulation() = default;
Triangulation::Triangulation(Triangulation&&) noexcept = default;
Triangulation& Triangulation::operator=(Triangulation&&) noexcept = default;

bool Triangulation::is_live(VertexId v) const {
  return !v.is_none() && !is_frame(v) && v.value() < vertex_triangle_.size() &&
         !vertex_triangle_[v.value()].is_none();
}

std::optional<std::uint64_t> Triangulation::user_id(VertexId v) const {
  if (v.value() < has_user_id_.size() && has_user_id_[v.value()]) return user_ids_[v.value()];
  return std::nullopt;
}

bool Triangulation::is_finite(TriangleId t) const {
  const auto& v = triangles_[t.value()].vertices;
  return !v[0].is_none() && !is_frame(v[0]) && !is_frame(v[1]) && !is_frame(v[2]);
}

std::size_t Triangulation::finite_triangle_count() const {
  std::size_t count = 0;
  for (std::size_t t = 0; t < triangles_.size(); ++t) count += is_finite(TriangleId(std::uint32_t(t)));
  return count;
}

std::vector<std::array<VertexId, 3>> Triangulation::finite_triangles() const {
  std::vector<std::array<VertexId, 3>> result;
  result.reserve(2 * live_vertex_count_);
  for (std::size_t t = 0; t < triangles_.size(); ++t)
    if (is_finite(TriangleId(std::uint32_t(t)))) result.push_back(triangles_[t].vertices);
  return result;
}

std::vector<VertexId> Triangulation::convex_hull() const {
  std::vector<VertexId> hull;
  if (live_vertex_count_ == 0) return hull;
  const auto all_on_a_line = [&] {
    // The hull degenerates to the segment (or a point): every vertex is on
    // it, so listing them all along it costs no more than the answer.
    for (std::size_t v = 0; v < vertex_triangle_.size(); ++v)
      if (!vertex_triangle_[v].is_none()) hull.push_back(VertexId(std::uint32_t(v)));
    std::sort(hull.begin(), hull.end(),
              [&](VertexId a, VertexId b) { return lexicographically_less(point(a), point(b)); });
    return hull;
  };
  const auto frames_of = [&](TriangleId t) {
    const auto& v = triangles_[t.value()].vertices;
    return int(is_frame(v[0])) + int(is_frame(v[1])) + int(is_frame(v[2]));
  };
  const auto corner_of = [&](TriangleId t, VertexId v) {
    const auto& c = triangles_[t.value()].vertices;
    return c[0] == v ? 0 : (c[1] == v ? 1 : 2);
  };
  // The next triangle counter-clockwise around the vertex v of t.
  const auto around = [&](TriangleId t, VertexId v) { return triangles_[t.value()].neighbours[(corner_of(t, v) + 1) % 3]; };

  // A walk from the last triangle toward the frame vertex F2 (straight up,
  // far beyond the points) reaches a frame triangle; it crosses an edge
  // only toward F2, so it ends, the TIN being Delaunay. About sqrt(n) steps.
  const FramePredicates predicates(points_);
  const VertexId top = FramePredicates::frame_vertex(2);
  TriangleId t = last_triangle_;
  for (std::size_t steps = 0; frames_of(t) == 0; ++steps) {
    if (steps > triangles_.size()) throw std::logic_error("tin: the walk to the frame does not end");
    const auto& c = triangles_[t.value()].vertices;
    int i = 0;
    while (i < 3 && predicates.orient(c[(i + 1) % 3], c[(i + 2) % 3], top) != Sign::negative) ++i;
    if (i == 3) throw std::logic_error("tin: a finite triangle holds the frame vertex");
    t = triangles_[t.value()].neighbours[i];
  }
  // Around one of its finite corners (on the hull), a triangle (a, b, F)
  // with one frame vertex F: ab is a hull edge, walked from b to a.
  {
    const auto& c = triangles_[t.value()].vertices;
    const VertexId a = !is_frame(c[0]) ? c[0] : (!is_frame(c[1]) ? c[1] : c[2]);
    const TriangleId first = t;
    while (frames_of(t) != 1) {
      t = around(t, a);
      if (t == first) return all_on_a_line();  // A single vertex: its star is the frame's three triangles.
    }
  }
  const auto frame_corner = [&](TriangleId u) {
    const auto& c = triangles_[u.value()].vertices;
    return is_frame(c[0]) ? 0 : (is_frame(c[1]) ? 1 : 2);
  };
  // With every point on one line, the triangle across ab has a frame vertex too.
  if (frames_of(triangles_[t.value()].neighbours[frame_corner(t)]) != 0) return all_on_a_line();
  // Hull vertex b = v[k + 2] of (a, b, F) with F at k is followed by a = v[k + 1];
  // the next edge's frame triangle is in a's star.
  const TriangleId start = t;
  do {
    const auto& c = triangles_[t.value()].vertices;
    const int k = frame_corner(t);
    hull.push_back(c[(k + 2) % 3]);
    const VertexId a = c[(k + 1) % 3];
    if (hull.size() > live_vertex_count_) throw std::logic_error("tin: the hull does not close");
    const TriangleId from = t;
    do {
      t = around(t, a);
    } while (t != from && !(frames_of(t) == 1 && triangles_[t.value()].vertices[(frame_corner(t) + 2) % 3] == a));
    if (t == from) throw std::logic_error("tin: a hull vertex without a next hull edge");
  } while (t != start);
  // Listed from the least handle, whichever triangle the walk reached.
  std::rotate(hull.begin(), std::min_element(hull.begin(), hull.end()), hull.end());
  return hull;
}

MemoryUsage Triangulation::memory_usage() const {
  auto bytes = [](const auto& v) { return v.capacity() * sizeof(typename std::decay_t<decltype(v)>::value_type); };
  MemoryUsage usage;
  usage.mesh_bytes = bytes(points_) + bytes(elevations_) + bytes(vertex_triangle_) + bytes(user_ids_) +
                     has_user_id_.capacity() / 8 + bytes(triangles_) +
                     bytes(free_triangles_);
  if (dag_) usage.history_bytes += dag_->memory_bytes();
  usage.history_bytes += journal_->memory_bytes();
  if (buckets_) usage.history_bytes += buckets_->memory_bytes();
  if (walk_starts_) usage.history_bytes += walk_starts_->memory_bytes();
  return usage;
}

VertexId Triangulation::add_vertex_slot(Point2 p, double z) {
  const VertexId v(static_cast<std::uint32_t>(points_.size()));
  points_.push_back(p);
  elevations_.push_back(z);
  vertex_triangle_.push_back(TriangleId::none());
  return v;
}

void Triangulation::begin_update(bool new_version, bool keeps_dag_checkpoint) {
  if (dag_ && !keeps_dag_checkpoint) dag_->drop_checkpoint();
  revertible_insertion_ = VertexId::none();
  slot_events_->clear();
  changes_in_update_ = 0;
  if (new_version) journal_->begin_version();
}

void Triangulation::end_update(std::size_t requests, bool new_version) {
  if (new_version) journal_->end_version(changes_in_update_ > 0);
  last_update_.removed.clear();
  last_update_.added.clear();
  if (options_.record_changes) {
    // Sorted, so that two ways to the same update give the same lists.
    slot_events_->take(last_update_.removed, last_update_.added, [this](TriangleId t) { return is_finite(t); });
  }
  // Section 4: reorganize when t - t0 > n(t).
  requests_ += requests;
  if (options_.reorganize && dag_ && requests_ - requests_at_reorganization_ > live_vertex_count_) reorganize();
  if (dag_) stats_.dag_nodes = dag_->size();
}

InsertResult Triangulation::insert(Point2 p, double z, std::optional<std::uint64_t> user_id) {
  assert(std::isfinite(p.x) && std::isfinite(p.y));
  begin_update();
  if (dag_ && options_.revert_dag_on_removal) dag_->begin_checkpoint();
  const VertexId v = add_vertex_slot(p, z);
  Location where;
  if (walk_starts_) {
    // The grid is rebuilt, O(n), once it is too coarse and the walks it
    // would have shortened have cost about as much (the steps since it went
    // coarse reach n): amortized O(1) a step, and a few edits after a batch
    // build or an opening (Triangulation::open_slots) walk from the last
    // triangle, O(sqrt n) each, without paying O(n) for a grid first.
    const bool coarse =
        live_vertex_count_ >= WalkStarts::kMinimumPoints && live_vertex_count_ > 2 * walk_starts_->cell_count();
    if (coarse && steps_on_coarse_walk_starts_ >= live_vertex_count_) {
      rebuild_walk_starts();
      steps_on_coarse_walk_starts_ = 0;
    }
    const std::uint64_t moves_before = stats_.point_moves;
    where = walk(p, walk_start(p), &stats_.point_moves);
    if (coarse) steps_on_coarse_walk_starts_ += stats_.point_moves - moves_before;
  } else {
    where = locate_vertex(v);
  }
  const InsertResult result = insert_vertex(v, where);
  if (result.inserted && walk_starts_ && !walk_starts_->empty()) walk_starts_->set(walk_starts_->cell_of(p), v);
  if (dag_ && dag_->has_checkpoint()) {
    if (result.inserted)
      revertible_insertion_ = v;
    else
      dag_->drop_checkpoint();
  }
  if (!result.inserted) {
    // Nothing changed: give the handle back.
    points_.pop_back();
    elevations_.pop_back();
    vertex_triangle_.pop_back();
  } else if (user_id) {
    if (has_user_id_.size() < points_.size()) {
      has_user_id_.resize(points_.size(), false);
      user_ids_.resize(points_.size(), 0);
    }
    has_user_id_[v.value()] = true;
    user_ids_[v.value()] = *user_id;
  }
  end_update(1);
  return result;
}

// The vertex `from` hands its place in the mesh to `to`, a point with the same
// (x, y): used so that of two equal points of a batch the first one is kept
// whatever order they were inserted in.
void Triangulation::relabel_vertex(VertexId from, VertexId to) {
  const TriangleId start = vertex_triangle_[from.value()];
  TriangleId t = start;
  do {
    auto& v = triangles_[t.value()].vertices;
    const int k = v[0] == from ? 0 : (v[1] == from ? 1 : 2);
    v[k] = to;
    if (watch_slots_) written_slots_.push_back(t);
    t = triangles_[t.value()].neighbours[(k + 1) % 3];  // The next triangle counter-clockwise around the vertex.
  } while (t != start);
  vertex_triangle_[to.value()] = start;
  vertex_triangle_[from.value()] = TriangleId::none();
}

std::vector<std::uint32_t> Triangulation::insertion_sequence(std::span<const Point2> points, InsertionOrder order) {
  if (order == InsertionOrder::automatic)
    order = options_.locate == LocateMethod::walk ? InsertionOrder::spatial : InsertionOrder::random;
  std::vector<std::uint32_t> sequence;
  switch (order) {
    case InsertionOrder::random: sequence = random_order(points.size(), random_); break;
    case InsertionOrder::spatial: sequence = brio_order(points, random_); break;
    default:
      sequence.resize(points.size());
      for (std::uint32_t i = 0; i < sequence.size(); ++i) sequence[i] = i;
  }
  return sequence;
}

namespace {

// points[k] and z[k] become the old points[sequence[k]] and z[sequence[k]],
// in place, by one swap per slot. `position` (where each input point lies
// now, as a slot number) and `input_at` (which input point lies at a slot)
// are 4 bytes per point each; the caller lends `position`. Following the
// permutation's cycles instead needs only a bit per point, but it is a chain
// of dependent cache misses: at 10^7 points it cost 5 s against 1 s here,
// where the swaps of successive slots are independent and their misses overlap.
void permute_in_place(std::vector<Point2>& points, std::vector<double>& z, std::span<const std::uint32_t> sequence,
                      std::span<VertexId> position) {
  std::vector<std::uint32_t> input_at(sequence.size());
  for (std::uint32_t i = 0; i < sequence.size(); ++i) position[i] = VertexId(input_at[i] = i);
  for (std::uint32_t k = 0; k < sequence.size(); ++k) {
    const std::uint32_t from = position[sequence[k]].value();  // >= k: that point is not placed yet.
    std::swap(points[k], points[from]);
    std::swap(z[k], z[from]);
    const std::uint32_t moved = input_at[k];  // The point that lay at k now lies at `from`.
    position[moved] = VertexId(from);
    input_at[from] = moved;
  }
}

}  // namespace

BatchResult Triangulation::insert_batch(std::span<const Point2> points, std::span<const double> z,
                                        InsertionOrder order, const BatchProgress& progress) {
  assert(z.empty() || z.size() == points.size());
  begin_update();
  std::size_t left = 0;  // With two halves: the left one's size, its points first.
  const std::vector<std::uint32_t> sequence = builds_in_halves(order, points.size())
                                                  ? sequence_in_halves(points, left)
                                                  : insertion_sequence(points, order);
  if (left > 0) return insert_in_halves(points, z, sequence, left, {}, progress, {});
  // Handles follow the insertion order, so that points inserted one after the
  // other (neighbours, in the spatial order) are neighbours in memory too.
  const std::uint32_t first = static_cast<std::uint32_t>(points_.size());
  points_.reserve(points_.size() + points.size());
  elevations_.reserve(elevations_.size() + points.size());
  vertex_triangle_.reserve(vertex_triangle_.size() + points.size());
  triangles_.reserve(triangles_.size() + 2 * points.size() + 16);
  for (std::uint32_t i : sequence) {
    assert(std::isfinite(points[i].x) && std::isfinite(points[i].y));
    add_vertex_slot(points[i], z.empty() ? 0.0 : z[i]);
  }
  return insert_slots(first, sequence, progress, {});
}

BatchResult Triangulation::insert_batch(std::vector<Point2>&& points, std::vector<double>&& z, InsertionOrder order,
                                        const BatchProgress& progress) {
  assert(z.empty() || z.size() == points.size());
  begin_update();
  std::size_t left = 0;
  const std::vector<std::uint32_t> sequence = builds_in_halves(order, points.size())
                                                  ? sequence_in_halves(points, left)
                                                  : insertion_sequence(points, order);
  if (left > 0) {
    const auto release = [&] {
      // Their memory back (assigning {} would keep it).
      points = std::vector<Point2>();
      z = std::vector<double>();
    };
    return insert_in_halves(points, z, sequence, left, release, progress, {});
  }
  // The same slots as the copying overload, made by permuting the caller's
  // arrays into insertion order where they lie.
  if (z.empty()) z.assign(points.size(), 0.0);
  BatchResult result;
  result.vertex_of_input.resize(points.size());  // Filled by insert_slots(); scratch until then.
  permute_in_place(points, z, sequence, result.vertex_of_input);
  for ([[maybe_unused]] const Point2& p : points) assert(std::isfinite(p.x) && std::isfinite(p.y));
  const std::uint32_t first = static_cast<std::uint32_t>(points_.size());
  if (points_.empty()) {
    points_ = std::move(points);
    elevations_ = std::move(z);
  } else {
    points_.append(points);
    elevations_.insert(elevations_.end(), z.begin(), z.end());
    points = std::vector<Point2>();
    z = std::vector<double>();
  }
  vertex_triangle_.resize(points_.size(), TriangleId::none());
  triangles_.reserve(triangles_.size() + 2 * sequence.size() + 16);
  return insert_slots(first, sequence, progress, std::move(result));
}

BatchResult Triangulation::insert_slots(std::uint32_t first, std::span<const std::uint32_t> sequence,
                                        const BatchProgress& progress, BatchResult result) {
  if (buckets_) {
    // Every point of the batch waits in the bucket of the triangle that holds it.
    std::vector<VertexId> waiting(1);
    for (std::uint32_t k = 0; k < sequence.size(); ++k) {
      waiting[0] = VertexId(first + k);
      const Location where = walk(points_[first + k], last_triangle_, nullptr);
      buckets_->fill(where.triangle, waiting, points_.size());
    }
  }

  result.vertex_of_input.resize(sequence.size());  // Every entry is written by insert_sequence().
  insert_sequence(first, sequence, result.vertex_of_input, result.duplicates, progress);
  if (buckets_) buckets_->clear();
  end_update(sequence.size() - result.duplicates.size());
  if (progress) progress(sequence.size(), sequence.size());
  return result;
}

void Triangulation::insert_sequence(std::uint32_t first, std::span<const std::uint32_t> sequence,
                                    std::span<VertexId> vertex_of_input, std::vector<DuplicatePoint>& duplicates,
                                    const BatchProgress& progress) {
  auto input_of = [&](VertexId v) { return sequence[v.value() - first]; };
  auto in_batch = [&](VertexId v) { return v.value() >= first && v.value() < first + sequence.size(); };
  duplicates.clear();
  std::vector<VertexId> duplicate_slots;  // Per duplicate, a slot holding its (x, y).
  for (std::uint32_t k = 0; k < sequence.size(); ++k) {
    if (progress && (k & 0xFFFFu) == 0) progress(k, sequence.size());
    const VertexId v(first + k);
    const InsertResult inserted = insert_vertex(v, locate_vertex(v));
    vertex_of_input[sequence[k]] = inserted.vertex;
    if (inserted.inserted) continue;
    const VertexId kept = inserted.vertex;
    duplicate_slots.push_back(v);
    if (in_batch(kept) && input_of(kept) > sequence[k]) {
      // The point inserted first came later in the input: the earlier one takes its place.
      relabel_vertex(kept, v);
      duplicates.push_back({input_of(kept), v});
    } else {
      duplicates.push_back({sequence[k], kept});
    }
  }
  // Chains of equal points may have moved the kept vertex more than once.
  for (std::size_t i = 0; i < duplicates.size(); ++i)
    duplicates[i].kept = find_vertex(points_[duplicate_slots[i].value()]);
  std::sort(duplicates.begin(), duplicates.end(),
            [](const DuplicatePoint& a, const DuplicatePoint& b) { return a.input_index < b.input_index; });
  for (const DuplicatePoint& d : duplicates) {
    vertex_of_input[d.input_index] = d.kept;
    if (in_batch(d.kept)) vertex_of_input[input_of(d.kept)] = d.kept;
  }
}

}  // namespace tin
