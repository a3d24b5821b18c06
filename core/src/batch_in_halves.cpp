// A batch into an empty triangulation built as two halves at once, on two
// threads, then merged along their seam (Options::build_threads).
//
// The points are split at a lexicographic median m of (x, y): L below it, R
// the rest, so equal points stay together and every x of L is at most every
// x of R. D(L), D(R) and the final D(P) all include the three frame vertices.
// A triangle of D(L) whose circle holds no point of R is in D(P), and
// likewise for R; call those kept. Which are kept is decided conservatively:
// a flood from the frame marks every frame triangle it meets and every
// finite one whose circumcircle does not lie certainly and strictly on its
// own side of the seam (a floating-point test with a wide margin); what it
// does not mark is kept (see mark() for why it misses no triangle whose
// circle holds a point of the other half). Marking a triangle that D(P) has
// costs work, never correctness:
// - Let S be the finite vertices of the marked triangles of both halves. A
//   triangle of D(P) that is not kept has all its finite corners in S: one
//   with corners in L alone is a triangle of D(L) (its circle is empty of P,
//   so of L), hence marked; and a corner a in L of a triangle with corners
//   in both halves has a marked triangle, for if all of a's triangles in
//   D(L) were kept they would all be in D(P), closing a's star there without
//   a corner in R. The same holds with L and R exchanged.
// - So those triangles are triangles of D(S) too (D is unique under the
//   perturbation, and their circles are empty of P, so of S), and they cover
//   exactly what the kept triangles leave. Built in a scratch triangulation,
//   D(S) gives them by a flood from each edge between a kept triangle and a
//   marked one, stopped at every such edge.
// For spread-out points S is the few points along the seam and the hull
// (O(sqrt n) for uniform ones), and the merge costs little beside the halves.
#include <algorithm>
#include <cassert>
#include <cmath>
#include <exception>
#include <latch>
#include <limits>
#include <stdexcept>
#include <thread>
#include <unordered_map>
#include <utility>

#include "frame_predicates.hpp"
#include "spatial_order.hpp"
#include "journal.hpp"
#include "walk_starts.hpp"
#include "tin/triangulation.hpp"

namespace tin {

namespace {

// Whether the circumcircle of the counter-clockwise finite triangle (a, b, c)
// lies certainly and strictly left of the vertical line x = line (or right of
// it, with keep_left false). Floating point with margins of about a million
// times its rounding: the differences and products err by a few units in the
// last place of their magnitudes, and the determinant d, accepted only when
// it exceeds a millionth of its terms' magnitude, by less than 1e-9 of itself.
// A nearly collinear (or overflowing, or underflowing) triangle answers
// false, which only sends it to the seam.
bool circle_clear_of_line(const Point2& a, const Point2& b, const Point2& c, double line, bool keep_left) {
  const double ex = b.x - a.x, ey = b.y - a.y, fx = c.x - a.x, fy = c.y - a.y;
  const double d = ex * fy - ey * fx;
  const double d_size = std::abs(ex * fy) + std::abs(ey * fx);
  if (!(d > 1e-6 * d_size) || !(d_size > 1e-280) || !(d_size < 1e280)) return false;
  const double e2 = ex * ex + ey * ey, f2 = fx * fx + fy * fy;
  const double nx = fy * e2 - ey * f2, ny = ex * f2 - fx * e2;
  const double n_size = (std::abs(fy) + std::abs(fx)) * e2 + (std::abs(ey) + std::abs(ex)) * f2;
  const double ux = nx / (2 * d), uy = ny / (2 * d);  // The centre, from a.
  const double r = std::sqrt(ux * ux + uy * uy);
  const double error = 1e-9 * n_size / (2 * d) + 1e-7 * (std::abs(ux) + std::abs(uy) + r);
  const double gap = keep_left ? line - a.x : a.x - line;  // One rounding: relative 2^-53.
  const double reach = keep_left ? ux + r : r - ux;        // How far past a the circle extends toward the line.
  return std::isfinite(error) && gap * (1 - 1e-12) - reach > 2 * error;
}

}  // namespace

// The merge's steps, with access to the triangulations' slots.
class BatchInHalves {
 public:
  // An edge of a kept triangle (`kept`, across from its corner `index`)
  // whose neighbour is marked, from a to b counter-clockwise in `kept`: all
  // in the half's own handles.
  struct WallEdge {
    TriangleId kept;
    int index;
    VertexId a, b;
  };
  // One half after its build: which of its slots are marked, and its seam
  // vertices (finite corners of marked triangles) in its own handles.
  // The marks are a bit per slot and the handles a map: arrays per slot
  // and per vertex of both halves (5 bytes a point) were alive at the
  // merge, the build's peak, for a seam of O(sqrt n) points.
  struct Seam {
    std::vector<bool> marked;                  // Per slot of the half: live and not kept.
    std::vector<TriangleId> marked_triangles;  // Those slots.
    std::vector<VertexId> vertices;            // Their finite corners, each once.
    std::unordered_map<std::uint32_t, VertexId> seam_vertex;  // Per one of those: its handle in D(S).
    std::vector<WallEdge> wall_edges;          // Between the kept triangles and the marked ones.
  };

  // Marks the half's triangles that may reach across `line`: a flood from a
  // frame triangle (the one holding `outside`, a point of the other half,
  // which lies outside this half's hull) through the triangles it marks.
  // Every triangle whose circle holds a point r of the other half is found:
  // r's conflict zone is connected, holds the frame triangle around r, and
  // is marked throughout (each of its circles holds r, so none is clear of
  // the line). An unmarked triangle the flood never reaches is kept, being
  // in D(P) whatever the test would say. The flood costs the seam, not n.
  static void mark(const Triangulation& half, double line, bool keep_left, const Point2& outside, Seam& seam) {
    const FramePredicates frame(half.points_);
    seam.marked.assign(half.triangles_.size(), false);
    seam.seam_vertex.clear();
    std::vector<bool> seen(half.triangles_.size(), false);
    std::vector<TriangleId> stack = {half.walk(outside, half.last_triangle_, nullptr).triangle};
    seen[stack.front().value()] = true;
    while (!stack.empty()) {
      const TriangleId t = stack.back();
      stack.pop_back();
      const auto& v = half.triangles_[t.value()].vertices;
      const bool frame_triangle = Triangulation::is_frame(v[0]) || Triangulation::is_frame(v[1]) ||
                                  Triangulation::is_frame(v[2]);
      if (!frame_triangle &&
          circle_clear_of_line(frame.point(v[0]), frame.point(v[1]), frame.point(v[2]), line, keep_left))
        continue;
      seam.marked[t.value()] = true;
      seam.marked_triangles.push_back(t);
      for (VertexId corner : v)
        // Listed once; its D(S) handle comes later.
        if (!Triangulation::is_frame(corner) && seam.seam_vertex.try_emplace(corner.value()).second)
          seam.vertices.push_back(corner);
      for (TriangleId u : half.triangles_[t.value()].neighbours)
        if (!u.is_none() && !seen[u.value()]) seen[u.value()] = true, stack.push_back(u);
    }
  }

  // The half's wall edges, found on its own thread while its triangles are
  // still in its own handles.
  static void find_wall_edges(const Triangulation& half, Seam& seam) {
    for (TriangleId t : seam.marked_triangles)
      for (TriangleId k : half.triangles_[t.value()].neighbours) {
        if (k.is_none() || seam.marked[k.value()]) continue;
        const int i = half.index_of_neighbour(k, t);
        const auto& v = half.triangles_[k.value()].vertices;
        seam.wall_edges.push_back({k, i, v[(i + 1) % 3], v[(i + 2) % 3]});
      }
  }

  // A wall edge (its kept triangle in the half's slots) and the triangle of
  // D(S) on its other side (`hole`, across from its corner `hole_index`).
  struct Wall {
    bool right_half;
    TriangleId kept;
    int index;
    TriangleId hole;
    int hole_index;
  };

  // The batch into the empty `whole`, in `sequence`: the left half's points
  // first, `left` of them, built in `whole`, then the rest. release_input,
  // when given, is called once the points and z are no longer read.
  static BatchResult run(Triangulation& whole, std::span<const Point2> points, std::span<const double> z,
                         std::span<const std::uint32_t> sequence, std::size_t left,
                         const std::function<void()>& release_input, const Triangulation::BatchProgress& progress,
                         BatchResult result);
};

bool Triangulation::builds_in_halves(InsertionOrder order, std::size_t count) const {
  const unsigned threads = options_.build_threads == 0 ? std::thread::hardware_concurrency() : options_.build_threads;
  const bool spatial = order == InsertionOrder::spatial || order == InsertionOrder::automatic;  // For the walk.
  return threads >= 2 && spatial && options_.locate == LocateMethod::walk && count >= kMinimumBatchInHalves &&
         count < kFirstFrameVertex && points_.empty() && !journal_->enabled() && !options_.record_changes &&
         !watch_slots_;
}

std::vector<std::uint32_t> Triangulation::sequence_in_halves(std::span<const Point2> points, std::size_t& left) {
  const std::size_t n = points.size();
  // The median of a stride through the input. It needs only to balance the
  // halves: a sorted input gives its quantiles, a shuffled one a sample,
  // whose median misses by about 0.5/sqrt(size) of n (with 1023 points, the
  // halves of 10^7 uniform ones were 4.79 and 5.21 million, and the larger
  // took up to 0.3 s longer to build: now 0.2% of n).
  const std::size_t size = std::min<std::size_t>(n, 65535);
  std::vector<Point2> sample(size);
  for (std::size_t k = 0; k < size; ++k) sample[k] = points[k * n / size];
  std::nth_element(sample.begin(), sample.begin() + size / 2, sample.end(), lexicographically_less);
  const Point2 median = sample[size / 2];
  // Each thread splits half the input; the lists are joined in input order,
  // as one pass would give them.
  const auto split = [&](std::uint32_t begin, std::uint32_t end, std::size_t room, std::vector<std::uint32_t>& low,
                         std::vector<std::uint32_t>& high) {
    low.reserve(room);
    high.reserve(room);
    for (std::uint32_t i = begin; i < end; ++i) (lexicographically_less(points[i], median) ? low : high).push_back(i);
  };
  std::vector<std::uint32_t> below, above, below_second, above_second;
  {
    const auto middle = static_cast<std::uint32_t>(n / 2);
    std::jthread worker(
        [&] { split(middle, static_cast<std::uint32_t>(n), n / 4 + n / 16, below_second, above_second); });
    split(0, middle, n / 2 + n / 8, below, above);  // Room for the other half's too.
  }
  below.insert(below.end(), below_second.begin(), below_second.end());
  above.insert(above.end(), above_second.begin(), above_second.end());
  below_second = above_second = std::vector<std::uint32_t>();
  left = 0;
  if (below.size() < n / 4 || above.size() < n / 4) return insertion_sequence(points, InsertionOrder::spatial);
  // Each half in its own spatial order, on its own thread, each with a
  // generator of its own drawn from the triangulation's, so that the result
  // depends on the seed alone.
  std::mt19937_64 below_random(random_()), above_random(random_());
  std::vector<std::uint32_t> above_order;
  {
    std::jthread worker([&] { above_order = brio_order(points, std::move(above), above_random); });
    below = brio_order(points, std::move(below), below_random);
  }
  left = below.size();
  below.insert(below.end(), above_order.begin(), above_order.end());
  return below;
}

BatchResult Triangulation::insert_in_halves(std::span<const Point2> points, std::span<const double> z,
                                            std::span<const std::uint32_t> sequence, std::size_t left,
                                            const std::function<void()>& release_input, const BatchProgress& progress,
                                            BatchResult result) {
  const std::size_t n = sequence.size();
  result = BatchInHalves::run(*this, points, z, sequence, left, release_input, progress, std::move(result));
  end_update(n - result.duplicates.size());
  if (progress) progress(n, n);
  return result;
}

BatchResult BatchInHalves::run(Triangulation& whole, std::span<const Point2> points, std::span<const double> z,
                               std::span<const std::uint32_t> sequence, std::size_t left,
                               const std::function<void()>& release_input,
                               const Triangulation::BatchProgress& progress, BatchResult result) {
  const std::size_t n = sequence.size();
  const std::size_t right_count = n - left;

  // The right half in a triangulation of its own that works in stretches of
  // the whole's arrays: its vertex k is the whole's slot left + k, and its
  // triangle slot s the whole's base + s. Beside its root, the left half
  // fills two slots per point it inserts (the split's three less the one
  // it replaces; a swap reuses what it frees), and briefly three more at
  // most off the free list, so it stays below base: the slots' own limit
  // makes sure of it.
  Options half_options = whole.options_;
  half_options.build_threads = 1;
  half_options.max_versions = 0;
  half_options.record_changes = false;
  Triangulation right(half_options);
  constexpr std::size_t kSlack = 64;
  const std::size_t base = 2 * left + kSlack, right_slots = 2 * right_count + kSlack;

  // The slots in insertion order, each half's gathered by its own thread.
  whole.points_.resize(n);
  whole.elevations_.resize(n);
  whole.vertex_triangle_.assign(n, TriangleId::none());
  // Gathers slots [begin, end); returns the least and the greatest x among them.
  auto gather = [&](std::size_t begin, std::size_t end) {
    double min_x = std::numeric_limits<double>::infinity(), max_x = -min_x;
    for (std::size_t k = begin; k < end; ++k) {
      const std::uint32_t i = sequence[k];
      assert(std::isfinite(points[i].x) && std::isfinite(points[i].y));
      whole.points_[k] = points[i];
      whole.elevations_[k] = z.empty() ? 0.0 : z[i];
      min_x = std::min(min_x, points[i].x);
      max_x = std::max(max_x, points[i].x);
    }
    return std::pair(min_x, max_x);
  };
  double left_max_x = 0, right_min_x = 0;
  {
    std::jthread worker([&] { right_min_x = gather(left, n).first; });
    left_max_x = gather(0, left).second;
  }
  if (release_input) release_input();
  right.points_ = whole.points_.lend(left, right_count);
  right.vertex_triangle_ = whole.vertex_triangle_.lend(left, right_count);
  // This allocates the whole's triangle storage up to the right half's end
  // (after the input is gone: the peak), left unbuilt (LentSlotAllocator):
  // each half's first writes touch its own pages, on its own thread.
  const Triangulation::TriangleRecord root = right.triangles_[0];
  right.triangles_ = whole.triangles_.lend(base, right_slots);
  right.triangles_.push_back(root);

  Seam left_seam, right_seam;
  // Each half writes its own inputs' entries, the right half in its own
  // handles until it has marked its seam.
  result.vertex_of_input.resize(n);
  std::vector<DuplicatePoint> right_duplicates;
  std::vector<TriangleId> right_freed;  // The right half's dead and marked slots, in the whole's handles.
  std::exception_ptr right_failure;
  auto whole_vertex = [&](VertexId v) {
    return Triangulation::is_frame(v) || v.is_none() ? v : VertexId(std::uint32_t(left + v.value()));
  };
  const auto whole_triangle = [&](TriangleId t) { return TriangleId(std::uint32_t(base + t.value())); };
  // The right half's records, links, inputs and duplicates in the whole's
  // handles, on its own thread once it has marked its seam and listed its
  // walls: O(n) work that would otherwise wait for the merge. Its marked
  // triangles are freed (the hole replaces them), and the kept ones lose
  // their links to them.
  auto right_into_whole_handles = [&] {
    const std::size_t right_end = right.triangles_.size();
    for (std::size_t s = 0; s < right_end; ++s) {
      Triangulation::TriangleRecord& record = right.triangles_[s];
      if (record.vertices[0].is_none() || right_seam.marked[s]) {
        record.vertices[0] = VertexId::none();
        right_freed.push_back(whole_triangle(TriangleId(std::uint32_t(s))));
      } else {
        for (VertexId& v : record.vertices) v = whole_vertex(v);
        for (TriangleId& u : record.neighbours)
          u = u.is_none() || right_seam.marked[u.value()] ? TriangleId::none() : whole_triangle(u);
      }
    }
    for (std::size_t k = 0; k < right_count; ++k) {
      TriangleId& t = right.vertex_triangle_[k];
      if (!t.is_none()) t = whole_triangle(t);
    }
    for (std::size_t k = left; k < n; ++k) {
      VertexId& vertex = result.vertex_of_input[sequence[k]];
      vertex = whole_vertex(vertex);
    }
    for (DuplicatePoint& d : right_duplicates) d.kept = whole_vertex(d.kept);
  };
  // The right half's thread says when its seam is ready; D(S) and the walls
  // are then built on this one while it renames its records.
  std::latch right_seam_ready(1);
  std::exception_ptr renaming_failure;
  std::jthread worker([&] {
    try {
      right.insert_sequence(0, sequence.subspan(left), result.vertex_of_input, right_duplicates, {});
      mark(right, left_max_x, /*keep_left=*/false, whole.points_[0], right_seam);
      find_wall_edges(right, right_seam);
    } catch (...) {
      right_failure = std::current_exception();
      right_seam_ready.count_down();
      return;
    }
    right_seam_ready.count_down();
    try {
      right_into_whole_handles();
    } catch (...) {
      renaming_failure = std::current_exception();
    }
  });
  {
    // This thread reports progress for both, the halves being about equal.
    Triangulation::BatchProgress left_progress;
    if (progress)
      left_progress = [&](std::size_t done, std::size_t total) { progress(std::min(n, done * n / total), n); };
    whole.insert_sequence(0, sequence.first(left), result.vertex_of_input, result.duplicates, left_progress);
    mark(whole, right_min_x, /*keep_left=*/true, right.points_[0], left_seam);
    find_wall_edges(whole, left_seam);
  }
  right_seam_ready.wait();
  if (right_failure) std::rethrow_exception(right_failure);  // The worker has stopped.

  // D(S) in a scratch triangulation.
  std::vector<Point2> seam_points;
  std::vector<VertexId> whole_of_seam;  // Per D(S) vertex: its handle in the whole.
  seam_points.reserve(left_seam.vertices.size() + right_seam.vertices.size());
  for (VertexId v : left_seam.vertices) seam_points.push_back(whole.points_[v.value()]);
  for (VertexId v : right_seam.vertices) seam_points.push_back(right.points_[v.value()]);
  Triangulation seam(half_options);
  const BatchResult seam_batch = seam.insert_batch(seam_points, {}, InsertionOrder::spatial);
  whole_of_seam.resize(seam_points.size());
  {
    std::size_t s = 0;
    for (VertexId v : left_seam.vertices) {
      const VertexId in_seam = seam_batch.vertex_of_input[s++];
      left_seam.seam_vertex[v.value()] = in_seam;
      whole_of_seam[in_seam.value()] = v;
    }
    for (VertexId v : right_seam.vertices) {
      const VertexId in_seam = seam_batch.vertex_of_input[s++];
      right_seam.seam_vertex[v.value()] = in_seam;
      whole_of_seam[in_seam.value()] = VertexId(std::uint32_t(left + v.value()));
    }
  }
  auto seam_handle = [](const Seam& side, VertexId v) {
    return Triangulation::is_frame(v) ? v : side.seam_vertex.at(v.value());
  };

  // The walls between kept and marked triangles, and the triangles of D(S)
  // behind them.
  std::vector<Wall> walls;
  std::vector<std::uint8_t> wall_edges(seam.triangles_.size(), 0);  // Per D(S) slot: a bit per wall edge.
  auto find_walls = [&](const Seam& side, bool right_half) {
    for (const WallEdge& edge : side.wall_edges) {
      const VertexId a = seam_handle(side, edge.a), b = seam_handle(side, edge.b);
      const auto [hole, j] = seam.triangle_with_edge(b, a);
      if (hole.is_none()) throw std::logic_error("tin: a seam edge of a batch built in halves is missing from D(S)");
      wall_edges[hole.value()] |= std::uint8_t(1u << j);
      walls.push_back({right_half, edge.kept, edge.index, hole, j});
    }
  };
  find_walls(left_seam, false);
  find_walls(right_seam, true);

  // The hole: D(S)'s triangles reached from the walls without crossing one.
  std::vector<std::uint8_t> in_hole(seam.triangles_.size(), 0);
  std::vector<TriangleId> hole, stack;
  for (const Wall& w : walls)
    if (!in_hole[w.hole.value()]) in_hole[w.hole.value()] = 1, stack.push_back(w.hole);
  if (walls.empty()) {
    // Nothing kept (collinear halves have only frame triangles): S is every
    // point, and D(S) is the whole TIN.
    for (std::size_t t = 0; t < seam.triangles_.size(); ++t)
      if (!seam.triangles_[t].vertices[0].is_none()) in_hole[t] = 1, hole.push_back(TriangleId(std::uint32_t(t)));
  }
  while (!stack.empty()) {
    const TriangleId t = stack.back();
    stack.pop_back();
    hole.push_back(t);
    for (int j = 0; j < 3; ++j) {
      const TriangleId u = seam.triangles_[t.value()].neighbours[j];
      if ((wall_edges[t.value()] >> j & 1u) || u.is_none() || in_hole[u.value()]) continue;
      in_hole[u.value()] = 1;
      stack.push_back(u);
    }
  }
  std::sort(hole.begin(), hole.end());  // Slots in a fixed order whatever the flood's.
  worker.join();
  if (renaming_failure) std::rethrow_exception(renaming_failure);

  // The whole's slots: its own kept ones where they are, the marked ones
  // freed, then those below base that the left half left unused, then the
  // right half's where it built them, its kept ones in the whole's handles
  // and its marked ones freed; the hole's go in the freed slots.
  auto& slots = whole.triangles_;
  for (TriangleId t : left_seam.marked_triangles) {
    slots[t.value()].vertices[0] = VertexId::none();
    whole.free_triangles_.push_back(t);
  }
  for (std::size_t s = slots.size(); s < base; ++s) whole.free_triangles_.push_back(TriangleId(std::uint32_t(s)));
  whole.free_triangles_.insert(whole.free_triangles_.end(), right_freed.begin(), right_freed.end());
  slots.take_back(std::move(right.triangles_));
  whole.points_.take_back(std::move(right.points_));
  whole.vertex_triangle_.take_back(std::move(right.vertex_triangle_));
  std::vector<TriangleId> slot_of_hole(seam.triangles_.size(), TriangleId::none());
  // Freed slots from the back of the list: the right half's, then the left's.
  for (TriangleId t : hole) {
    if (whole.free_triangles_.empty()) {
      slot_of_hole[t.value()] = TriangleId(std::uint32_t(slots.size()));
      slots.push_back({});
    } else {
      slot_of_hole[t.value()] = whole.free_triangles_.back();
      whole.free_triangles_.pop_back();
    }
  }
  for (TriangleId t : hole) {
    const auto& record = seam.triangles_[t.value()];
    auto& into = slots[slot_of_hole[t.value()].value()];
    for (int j = 0; j < 3; ++j) {
      const VertexId v = record.vertices[j];
      into.vertices[j] = Triangulation::is_frame(v) ? v : whole_of_seam[v.value()];
      const TriangleId u = record.neighbours[j];
      into.neighbours[j] = (wall_edges[t.value()] >> j & 1u) || u.is_none() ? TriangleId::none()
                                                                              : slot_of_hole[u.value()];
      if (!Triangulation::is_frame(into.vertices[j]))
        whole.vertex_triangle_[into.vertices[j].value()] = slot_of_hole[t.value()];
    }
  }
  for (const Wall& w : walls) {
    const TriangleId kept = w.right_half ? whole_triangle(w.kept) : w.kept;
    const TriangleId behind = slot_of_hole[w.hole.value()];
    slots[kept.value()].neighbours[w.index] = behind;
    slots[behind.value()].neighbours[w.hole_index] = kept;
  }
  whole.last_triangle_ = slot_of_hole[hole.front().value()];
  whole.live_vertex_count_ += right.live_vertex_count_;
  Statistics& stats = whole.stats_;
  const Statistics& other = right.stats_;
  stats.insertions += other.insertions;
  stats.duplicates += other.duplicates;
  stats.edge_swaps += other.edge_swaps + seam.stats_.edge_swaps;
  stats.point_moves += other.point_moves + seam.stats_.point_moves;
  stats.triangles_created += other.triangles_created + seam.stats_.triangles_created;
  stats.edge_splits += other.edge_splits;
  stats.seam_points += seam_points.size();

  // Each half's duplicates are sorted by input index already.
  const auto left_duplicates = std::ptrdiff_t(result.duplicates.size());
  result.duplicates.insert(result.duplicates.end(), right_duplicates.begin(), right_duplicates.end());
  std::inplace_merge(result.duplicates.begin(), result.duplicates.begin() + left_duplicates, result.duplicates.end(),
                     [](const DuplicatePoint& a, const DuplicatePoint& b) { return a.input_index < b.input_index; });
  return result;
}

}  // namespace tin
