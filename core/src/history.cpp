// Versions and reorganization: restore() replays the journal (journal.hpp)
// backwards or forwards through the same primitives the updates used, and
// the point-location DAG is rebuilt for the live points when the requests
// since the last rebuild outnumber them (Section 4: t - t0 > n(t)).
#include <algorithm>
#include <cassert>

#include "history_dag.hpp"
#include "journal.hpp"
#include "point_buckets.hpp"
#include "tin/triangulation.hpp"

namespace tin {

void Triangulation::reset_history(std::size_t max_versions) {
  options_.max_versions = max_versions;
  journal_ = std::make_unique<Journal>(max_versions);
}

std::uint64_t Triangulation::version() const { return journal_->current(); }
std::uint64_t Triangulation::oldest_version() const { return journal_->oldest(); }
std::uint64_t Triangulation::newest_version() const { return journal_->newest(); }

void Triangulation::apply(const Change& change) {
  const auto& v = change.vertices;
  switch (change.kind) {
    case Change::Kind::split_triangle: {
      const auto [t, i] = triangle_with_edge(v[1], v[2]);
      assert(!t.is_none() && vertex(t, i) == v[3]);
      split_triangle(t, v[0]);
      ++live_vertex_count_;
      break;
    }
    case Change::Kind::split_edge: {
      const auto [t, i] = triangle_with_edge(v[1], v[2]);
      assert(!t.is_none());
      split_edge(t, i, v[0]);
      ++live_vertex_count_;
      break;
    }
    case Change::Kind::flip: {
      const auto [t, i] = triangle_with_edge(v[0], v[1]);
      assert(!t.is_none());
      flip_edge(t, i);
      break;
    }
    case Change::Kind::merge_triangle: merge_triangle(v[0]); break;
    case Change::Kind::merge_edge: merge_edge(v[0], v[1], v[2]); break;
  }
  pending_swap_tests_.clear();  // A replay repeats swaps; it does not test for them.
  ++stats_.replayed_changes;
}

bool Triangulation::restore(std::uint64_t target) {
  if (target < journal_->oldest() || target > journal_->newest()) return false;
  if (target == journal_->current()) return true;
  begin_update(/*new_version=*/false);
  while (journal_->current() > target) {
    const auto range = journal_->entries_of(journal_->current());
    for (std::size_t i = range.end; i-- > range.begin;) apply(inverse(journal_->entry(i)));
    journal_->set_current(journal_->current() - 1);
  }
  while (journal_->current() < target) {
    const auto range = journal_->entries_of(journal_->current() + 1);
    for (std::size_t i = range.begin; i < range.end; ++i) apply(journal_->entry(i));
    journal_->set_current(journal_->current() + 1);
  }
  // Replays are not requests: they locate nothing, and counting them would
  // let a restore trigger a rebuild of the DAG, making it cost O(n log n)
  // instead of time proportional to the changes replayed.
  end_update(0, /*new_version=*/false);
  return true;
}

std::vector<Change> Triangulation::changes_of_version(std::uint64_t version) const {
  std::vector<Change> changes;
  if (version <= journal_->oldest() || version > journal_->newest()) return changes;
  const auto range = journal_->entries_of(version);
  for (std::size_t i = range.begin; i < range.end; ++i) {
    changes.push_back(journal_->entry(i));
  }
  return changes;
}

bool Triangulation::undo(std::uint64_t steps) {
  return steps <= journal_->current() - journal_->oldest() && restore(journal_->current() - steps);
}

bool Triangulation::redo(std::uint64_t steps) {
  return steps <= journal_->newest() - journal_->current() && restore(journal_->current() + steps);
}

// Rebuilds the history DAG for the live points inserted in random order. The
// mesh is unique (the perturbation makes D(P) so), so the fresh DAG's leaves
// are exactly the live triangles; they are matched to their slots by edge.
void Triangulation::reorganize() {
  if (!dag_) return;
  std::vector<VertexId> live;
  live.reserve(live_vertex_count_);
  for (std::uint32_t v = 0; v < vertex_triangle_.size(); ++v)
    if (!vertex_triangle_[v].is_none()) live.push_back(VertexId(v));
  std::shuffle(live.begin(), live.end(), random_);

  Options fresh_options;
  fresh_options.locate = LocateMethod::history_dag;
  fresh_options.record_changes = false;
  fresh_options.max_versions = 0;
  fresh_options.reorganize = false;
  Triangulation fresh(fresh_options);
  for (VertexId v : live) fresh.insert(points_[v.value()]);  // Handle k of `fresh` is live[k].

  auto ours = [&](VertexId v) { return is_frame(v) ? v : live[v.value()]; };
  std::vector<std::uint32_t> slot_of(fresh.triangle_slot_count(), 0xFFFFFFFFu);
  for (std::uint32_t s = 0; s < fresh.triangle_slot_count(); ++s) {
    const TriangleId t(s);
    if (!fresh.is_live(t)) continue;
    const auto [mine, i] = triangle_with_edge(ours(fresh.vertex(t, 0)), ours(fresh.vertex(t, 1)));
    assert(!mine.is_none() && vertex(mine, i) == ours(fresh.vertex(t, 2)));
    slot_of[s] = mine.value();
  }
  fresh.dag_->adopt(ours, slot_of, triangles_.size());
  dag_ = std::move(fresh.dag_);
  revertible_insertion_ = VertexId::none();  // The new DAG holds no checkpoint.
  stats_.dag_nodes = dag_->size();
  requests_at_reorganization_ = requests_;
  ++stats_.reorganizations;
}

}  // namespace tin
