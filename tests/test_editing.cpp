// The editing layer: keyed edits with undo, the compact triangle mirror, and
// the sync of a replaced point set, each checked after every step against a
// fresh build of the same points (the TIN is unique, so they must be equal).
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>

#include "tin_editing/edit_script.hpp"
#include "tin_editing/editable_tin.hpp"
#include "tin_editing/mesh_mirror.hpp"
#include "tin_editing/point_set_sync.hpp"
#include "tin_editing/terrain_attributes.hpp"

namespace tin::editing {
namespace {

using CoordinateTriangle = std::array<std::pair<double, double>, 3>;

CoordinateTriangle canonical(std::array<Point2, 3> p) {
  CoordinateTriangle t{{{p[0].x, p[0].y}, {p[1].x, p[1].y}, {p[2].x, p[2].y}}};
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());  // Orientation kept.
  return t;
}

std::set<CoordinateTriangle> triangles_of(const Triangulation& tin) {
  std::set<CoordinateTriangle> result;
  for (const auto& t : tin.finite_triangles()) result.insert(canonical({tin.point(t[0]), tin.point(t[1]), tin.point(t[2])}));
  return result;
}

std::set<CoordinateTriangle> triangles_of(const Triangulation& tin, const MeshMirror& mirror) {
  std::set<CoordinateTriangle> result;
  for (std::size_t c = 0; c < mirror.size(); ++c) {
    const auto& t = mirror.cell(c);
    result.insert(canonical({tin.point(t[0]), tin.point(t[1]), tin.point(t[2])}));
  }
  return result;
}

std::set<CoordinateTriangle> fresh_triangles(const std::vector<Point2>& points) {
  Triangulation fresh({.locate = LocateMethod::walk});
  fresh.insert_batch(points);
  return triangles_of(fresh);
}


// A small integer lattice makes cocircular and collinear points common.
Point2 lattice_point(std::mt19937_64& random) {
  std::uniform_int_distribution<int> coordinate(0, 12);
  return {double(coordinate(random)), double(coordinate(random))};
}

TEST(EditableTin, RandomEditsUndoAndRestoreMatchFreshBuilds) {
  for (LocateMethod method : {LocateMethod::history_dag, LocateMethod::walk}) {
    EditableTin tin({.locate = method, .seed = 3});
    MeshMirror mirror;
    tin.set_update_observer(&MeshMirror::follow, &mirror);
    std::mt19937_64 random(11);
    std::map<std::uint64_t, std::map<std::string, Point2>> live_at_version;  // What each version holds.
    std::map<std::string, Point2> live;
    live_at_version[tin.version()] = live;
    int next_key = 0;
    for (int step = 0; step < 400; ++step) {
      const int action = std::uniform_int_distribution<int>(0, 9)(random);
      if (action < 4 || live.size() < 3) {
        const std::string key = "p" + std::to_string(next_key++);
        const Point2 p = lattice_point(random);
        const EditResult r = tin.add({key, p, 1.0, 0});
        bool taken = false;
        for (const auto& [k, q] : live) taken |= q == p;
        ASSERT_EQ(bool(r), !taken);
        if (r) live[key] = p;
        else EXPECT_EQ(r.status, EditStatus::point_exists);
      } else if (action < 6) {
        auto it = std::next(live.begin(), std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(random));
        ASSERT_TRUE(tin.remove(it->first));
        live.erase(it);
      } else if (action < 8) {
        auto it = std::next(live.begin(), std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(random));
        const Point2 p = lattice_point(random);
        bool taken = false;
        for (const auto& [k, q] : live) taken |= k != it->first && q == p;
        const EditResult r = tin.move({it->first, p, 2.0, 0});
        ASSERT_EQ(bool(r), !taken);
        if (r) it->second = p;
      } else {
        const std::uint64_t target =
            std::uniform_int_distribution<std::uint64_t>(tin.oldest_version(), tin.newest_version())(random);
        ASSERT_TRUE(tin.restore(target));
        live = live_at_version.at(target);
      }
      if (tin.version() == tin.newest_version()) {
        // Versions after the current one were dropped by a new edit.
        for (auto it = live_at_version.upper_bound(tin.version()); it != live_at_version.end();)
          it = live_at_version.erase(it);
      }
      live_at_version[tin.version()] = live;
      ASSERT_EQ(tin.size(), live.size());
      for (const auto& [key, p] : live) {
        ASSERT_FALSE(tin.vertex_of(key).is_none()) << key;
        ASSERT_EQ(tin.triangulation().point(tin.vertex_of(key)), p);
      }
      std::vector<Point2> points;
      for (const auto& [key, p] : live) points.push_back(p);
      const auto expected = fresh_triangles(points);
      ASSERT_EQ(triangles_of(tin.triangulation()), expected) << "step " << step;
      ASSERT_EQ(triangles_of(tin.triangulation(), mirror), expected) << "step " << step;
      ASSERT_EQ(mirror.size(), tin.triangulation().finite_triangle_count());
    }
    EXPECT_TRUE(tin.triangulation().validate().ok);
  }
}

// The keys of an adopted TIN as a store would answer them: what they were at adoption.
class MapDirectory : public KeyDirectory {
 public:
  explicit MapDirectory(const EditableTin& tin) {
    const Triangulation& t = tin.triangulation();
    for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
      if (t.is_live(VertexId(v))) {
        vertex_of_key_[tin.key_of(VertexId(v)).str()] = VertexId(v);
        key_of_vertex_[v] = tin.key_of(VertexId(v));
        row_of_vertex_[v] = tin.row_of(VertexId(v));
      }
  }
  VertexId vertex_of(const PointKey& key) const override {
    ++lookups;
    const auto it = vertex_of_key_.find(key.str());
    return it == vertex_of_key_.end() ? VertexId::none() : it->second;
  }
  PointKey key_of(VertexId v) const override { return key_of_vertex_.at(v.value()); }
  std::uint64_t row_of(VertexId v) const override { return row_of_vertex_.at(v.value()); }
  bool each_key(const std::function<void(std::string_view, VertexId)>& visit) const override {
    if (!listable) return false;
    ++listings;
    for (const auto& [key, v] : vertex_of_key_) visit(key, v);
    return true;
  }
  bool listable = false;
  mutable std::size_t lookups = 0, listings = 0;

 private:
  std::map<std::string, VertexId> vertex_of_key_;
  std::map<std::uint32_t, PointKey> key_of_vertex_;
  std::map<std::uint32_t, std::uint64_t> row_of_vertex_;
};

// The stored slots of a triangulation, opened again (what a site file does).
Triangulation reopened(const Triangulation& t, Options options) {
  std::vector<Point2> points;
  std::vector<double> z;
  Triangulation::TriangleSlots records;
  for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v) points.push_back(t.point(VertexId(v))), z.push_back(t.elevation(VertexId(v)));
  for (std::uint32_t s = 0; s < t.triangle_slot_count(); ++s) {
    const TriangleId id(s);
    if (t.is_live(id))
      records.push_back({{t.vertex(id, 0), t.vertex(id, 1), t.vertex(id, 2)}, {t.neighbour(id, 0), t.neighbour(id, 1), t.neighbour(id, 2)}});
    else
      records.push_back({{VertexId::none(), VertexId::none(), VertexId::none()}, {TriangleId::none(), TriangleId::none(), TriangleId::none()}});
  }
  std::string problem;
  std::optional<Triangulation> opened = Triangulation::open_slots(options, points, z, records, &problem);
  EXPECT_TRUE(opened) << problem;
  return std::move(*opened);
}

TEST(EditableTin, AnAdoptedTinEditsLikeTheLoadedOne) {
  std::mt19937_64 random(23);
  std::vector<KeyedPoint> start;
  for (int k = 0; k < 60; ++k) start.push_back({"s" + std::to_string(k), lattice_point(random), double(k), std::uint64_t(k)});
  const Options options{.locate = LocateMethod::walk, .seed = 3};
  EditableTin loaded(options);
  loaded.load(start);
  const MapDirectory directory(loaded);
  EditableTin adopted(options);
  MeshMirror mirror;
  adopted.set_update_observer(&MeshMirror::follow, &mirror);
  adopted.adopt(reopened(loaded.triangulation(), options), directory);
  EXPECT_EQ(directory.lookups, 0u);  // Adopting asks for no key.
  std::vector<std::string> keys;
  for (const KeyedPoint& p : start) keys.push_back(p.key.str());
  for (int step = 0; step < 300; ++step) {
    const int action = std::uniform_int_distribution<int>(0, 9)(random);
    const std::string key = keys[std::uniform_int_distribution<std::size_t>(0, keys.size() - 1)(random)];
    if (action < 3) {
      const std::string fresh = "n" + std::to_string(step);
      keys.push_back(fresh);
      const Point2 p = lattice_point(random);
      ASSERT_EQ(loaded.add({fresh, p, 1.0, 100u + step}).status, adopted.add({fresh, p, 1.0, 100u + step}).status);
    } else if (action < 5) {
      ASSERT_EQ(loaded.remove(key).status, adopted.remove(key).status);
    } else if (action < 7) {
      const Point2 p = lattice_point(random);
      const EditResult a = loaded.move({key, p, 2.0, 7}), b = adopted.move({key, p, 2.0, 7});
      ASSERT_EQ(a.status, b.status);
      if (a.status == EditStatus::point_exists) {
        ASSERT_EQ(a.other_key, b.other_key);
      }
    } else if (action < 9) {
      ASSERT_EQ(loaded.undo(), adopted.undo());
    } else {
      ASSERT_EQ(loaded.redo(), adopted.redo());
    }
    ASSERT_EQ(loaded.version(), adopted.version());
    ASSERT_EQ(triangles_of(loaded.triangulation()), triangles_of(adopted.triangulation())) << "step " << step;
    ASSERT_EQ(triangles_of(adopted.triangulation(), mirror), triangles_of(adopted.triangulation()));
    for (const std::string& k : keys) {
      const VertexId a = loaded.vertex_of(k), b = adopted.vertex_of(k);
      ASSERT_EQ(a.is_none(), b.is_none()) << k << " at step " << step;
      if (a.is_none()) continue;
      ASSERT_EQ(loaded.triangulation().point(a), adopted.triangulation().point(b));
      ASSERT_EQ(loaded.triangulation().elevation(a), adopted.triangulation().elevation(b));
      ASSERT_EQ(adopted.key_of(b).str(), k);
      ASSERT_EQ(loaded.row_of(a), adopted.row_of(b));
    }
  }
  EXPECT_TRUE(adopted.triangulation().validate().ok);
}

// Once the editor has asked a directory about many keys it lists them all,
// and asks about no key after that. The keys it had edited or asked about
// before keep their answers (a removed point stays removed, a moved one
// where it went); the others take the list's; a key in neither names none.
TEST(EditableTin, AnAdoptedTinListsItsDirectoryOnceAfterManyQuestions) {
  std::mt19937_64 random(29);
  std::uniform_real_distribution<double> unit(0, 1);
  std::vector<KeyedPoint> start;
  for (int k = 0; k < 400; ++k) start.push_back({"s" + std::to_string(k), {unit(random), unit(random)}, double(k), std::uint64_t(k)});
  const Options options{.locate = LocateMethod::walk, .seed = 5};
  EditableTin loaded(options);
  loaded.load(start);
  MapDirectory directory(loaded);
  directory.listable = true;
  EditableTin adopted(options);
  adopted.adopt(reopened(loaded.triangulation(), options), directory);
  for (EditableTin* tin : {&loaded, &adopted}) {
    ASSERT_TRUE(tin->remove("s1"));
    ASSERT_TRUE(tin->remove("s2"));
    ASSERT_TRUE(tin->move({"s3", {0.125, 0.375}, 9, 9}));
    ASSERT_TRUE(tin->add({"n0", {0.625, 0.875}, 1, 500}));
    ASSERT_TRUE(tin->undo());  // n0 leaves again; s3 stays moved.
    ASSERT_TRUE(tin->move({"s4", {0.375, 0.125}, 8, 8}));
  }
  // Questions about new keys: each one is asked until the list is made.
  std::size_t asked = 0;
  for (int k = 0; k < 600; ++k) {
    const std::string fresh = "f" + std::to_string(k);
    ASSERT_TRUE(adopted.vertex_of(fresh).is_none());
    if (directory.listings == 0) asked = directory.lookups;
  }
  EXPECT_EQ(directory.listings, 1u);
  EXPECT_EQ(directory.lookups, asked);
  EXPECT_LT(asked, 600u);
  std::vector<std::string> keys = {"n0", "f1", "zz"};
  for (const KeyedPoint& p : start) keys.push_back(p.key.str());
  for (const std::string& k : keys) {
    const VertexId a = loaded.vertex_of(k), b = adopted.vertex_of(k);
    ASSERT_EQ(a.is_none(), b.is_none()) << k;
    if (a.is_none()) continue;
    EXPECT_EQ(loaded.triangulation().point(a), adopted.triangulation().point(b)) << k;
    EXPECT_EQ(loaded.row_of(a), adopted.row_of(b)) << k;
  }
  EXPECT_EQ(directory.lookups, asked);
  ASSERT_TRUE(adopted.remove("s7"));
  EXPECT_TRUE(adopted.vertex_of("s7").is_none());
  EXPECT_EQ(adopted.add({"s7", {0.875, 0.625}, 3, 7}).status, EditStatus::done);
  EXPECT_EQ(adopted.add({"s8", {0.875, 0.125}, 3, 7}).status, EditStatus::key_exists);
  EXPECT_EQ(directory.lookups, asked);
  EXPECT_TRUE(adopted.triangulation().validate().ok);
}

// The core records an update's changes only while an observer follows them.
TEST(EditableTin, ChangesAreRecordedWhileAnObserverIsSet) {
  EditableTin tin({.locate = LocateMethod::walk});
  std::vector<KeyedPoint> start;
  for (int k = 0; k < 12; ++k) start.push_back({"s" + std::to_string(k), {double(k % 4) + 0.25 * (k / 4), double(k / 4)}, 0, 0});
  tin.load(start);
  ASSERT_TRUE(tin.add({"a", {1.5, 0.5}, 0, 0}));
  EXPECT_TRUE(tin.triangulation().last_update().added.empty());
  MeshMirror mirror;
  tin.set_update_observer(&MeshMirror::follow, &mirror);
  mirror.rebuild(tin.triangulation());
  ASSERT_TRUE(tin.add({"b", {2.5, 1.5}, 0, 0}));
  EXPECT_FALSE(tin.triangulation().last_update().added.empty());
  EXPECT_FALSE(tin.triangulation().last_update().removed.empty());
  EXPECT_EQ(triangles_of(tin.triangulation(), mirror), triangles_of(tin.triangulation()));
  tin.set_update_observer(nullptr, nullptr);
  ASSERT_TRUE(tin.remove("b"));
  EXPECT_TRUE(tin.triangulation().last_update().added.empty());
  EXPECT_TRUE(tin.triangulation().last_update().removed.empty());
}

TEST(EditableTin, MoveIsOneVersionAndUndoBringsTheOldPointBack) {
  EditableTin tin;
  tin.add({"a", {0, 0}, 1, 0});
  tin.add({"b", {1, 0}, 1, 1});
  tin.add({"c", {0, 1}, 1, 2});
  const std::uint64_t before = tin.version();
  ASSERT_TRUE(tin.move({"c", {0, 1}, 5, 7}));  // Only the elevation changes.
  EXPECT_EQ(tin.version(), before + 1);
  EXPECT_EQ(tin.triangulation().elevation(tin.vertex_of("c")), 5);
  EXPECT_EQ(tin.row_of(tin.vertex_of("c")), 7u);
  ASSERT_TRUE(tin.undo());
  EXPECT_EQ(tin.triangulation().elevation(tin.vertex_of("c")), 1);
  EXPECT_EQ(tin.row_of(tin.vertex_of("c")), 2u);
  const EditResult clash = tin.move({"c", {1, 0}, 0, 3});
  EXPECT_EQ(clash.status, EditStatus::point_exists);
  EXPECT_EQ(clash.other_key, "b");
  EXPECT_EQ(tin.version(), before);  // A refused edit makes no version.
  EXPECT_EQ(tin.remove("zz").status, EditStatus::unknown_key);
  EXPECT_EQ(tin.add({"a", {9, 9}, 0, 0}).status, EditStatus::key_exists);
}

TEST(EditableTin, HistoryIsBoundedByTheCoresVersions) {
  EditableTin tin({.max_versions = 5});
  for (int i = 0; i < 20; ++i) tin.add({std::to_string(i), {double(i), double(i * i % 7)}, 0, 0});
  EXPECT_EQ(tin.newest_version(), 20u);
  EXPECT_GE(tin.oldest_version(), 15u);
  EXPECT_TRUE(tin.restore(tin.oldest_version()));
  EXPECT_FALSE(tin.restore(tin.oldest_version() - 1));
}

// A short history (the core keeps 9 versions) with batches of several key
// changes: dropping the oldest versions, and the redo line an edit cuts off,
// must leave every kept version's keys as they were.
TEST(EditableTin, KeysOfEveryKeptVersionWithAShortHistoryAndBatches) {
  EditableTin tin({.locate = LocateMethod::walk, .max_versions = 9});
  std::mt19937_64 random(17);
  std::map<std::uint64_t, std::map<std::string, Point2>> live_at_version;
  std::map<std::string, Point2> live;
  live_at_version[tin.version()] = live;
  int next_key = 0;
  auto pick = [&] {
    return std::next(live.begin(), std::uniform_int_distribution<std::size_t>(0, live.size() - 1)(random));
  };
  for (int step = 0; step < 600; ++step) {
    const int action = std::uniform_int_distribution<int>(0, 9)(random);
    if (action < 7 || live.size() < 4) {
      const int edits = action < 3 ? 1 : std::uniform_int_distribution<int>(1, 3)(random);
      const std::uint64_t before = tin.version();
      if (edits > 1) tin.begin_batch();
      bool changed = false;
      for (int e = 0; e < edits; ++e) {
        const int kind = live.size() < 4 ? 0 : std::uniform_int_distribution<int>(0, 2)(random);
        if (kind == 0) {
          const std::string key = "p" + std::to_string(next_key++);
          const Point2 p = lattice_point(random);
          if (tin.add({key, p, 1.0, 0})) live[key] = p, changed = true;
        } else if (kind == 1) {
          const auto it = pick();
          ASSERT_TRUE(tin.remove(it->first));
          live.erase(it);
          changed = true;
        } else {
          const auto it = pick();
          const Point2 p = lattice_point(random);
          if (tin.move({it->first, p, 2.0, 0})) it->second = p, changed = true;
        }
      }
      if (edits > 1) tin.end_batch();
      ASSERT_EQ(tin.version(), changed ? before + 1 : before);
      if (changed)  // The redo line is gone.
        live_at_version.erase(live_at_version.upper_bound(before), live_at_version.end());
    } else {
      const std::uint64_t target =
          std::uniform_int_distribution<std::uint64_t>(tin.oldest_version(), tin.newest_version())(random);
      ASSERT_TRUE(tin.restore(target)) << target;
      live = live_at_version.at(target);
    }
    live_at_version[tin.version()] = live;
    live_at_version.erase(live_at_version.begin(), live_at_version.lower_bound(tin.oldest_version()));
    ASSERT_EQ(tin.size(), live.size()) << "step " << step;
    for (const auto& [key, p] : live) {
      ASSERT_FALSE(tin.vertex_of(key).is_none()) << key << " at step " << step;
      ASSERT_EQ(tin.triangulation().point(tin.vertex_of(key)), p);
    }
    for (int k = 0; k < next_key; ++k) {
      const std::string key = "p" + std::to_string(k);
      if (!live.count(key)) {
        ASSERT_TRUE(tin.vertex_of(key).is_none()) << key << " at step " << step;
      }
    }
  }
  EXPECT_GT(tin.oldest_version(), 100u);  // The history was cut many times.
  EXPECT_TRUE(tin.triangulation().validate().ok);
}

// remove_each(keys) against remove() on each key inside a batch, on twin
// editors with mesh mirrors: the same count, version, keys, triangles and
// mirrored cells, and undo and restore back through the versions alike.
// The lists mix unknown keys and keys listed twice; one round runs inside
// an outer batch with an add.
TEST(EditableTin, RemoveEachIsRemoveOnEachKeyInABatch) {
  std::mt19937_64 random(23);
  std::vector<KeyedPoint> points;
  std::set<std::pair<double, double>> taken;
  for (int k = 0; points.size() < 300; ++k) {
    const Point2 p = k % 3 ? Point2{double(random() % 1000) / 7.0, double(random() % 1000) / 7.0} : lattice_point(random);
    if (taken.insert({p.x, p.y}).second) points.push_back({"s" + std::to_string(k), p, double(k), std::uint64_t(k)});
  }
  EditableTin at_once({.locate = LocateMethod::walk}), in_turn({.locate = LocateMethod::walk});
  MeshMirror mirror_at_once, mirror_in_turn;
  at_once.set_update_observer(&MeshMirror::follow, &mirror_at_once);
  in_turn.set_update_observer(&MeshMirror::follow, &mirror_in_turn);
  at_once.load(points);
  in_turn.load(points);
  std::vector<std::uint64_t> versions = {at_once.version()};
  for (int round = 0; round < 6; ++round) {
    std::vector<PointKey> keys;
    for (int k = 0; k < 40; ++k) keys.push_back(points[random() % points.size()].key);  // Repeats, gone ones.
    keys.push_back(PointKey("nobody"));
    const bool outer = round == 4;
    const KeyedPoint extra{"x" + std::to_string(round), {1000.5 + round, 3.25}, 1.0, 0};
    if (outer) at_once.begin_batch(), in_turn.begin_batch(), at_once.add(extra), in_turn.add(extra);
    std::size_t removed = 0;
    in_turn.begin_batch();
    for (const PointKey& key : keys) removed += in_turn.remove(key) ? 1 : 0;
    in_turn.end_batch();
    ASSERT_EQ(at_once.remove_each(keys), removed) << "round " << round;
    if (outer) at_once.end_batch(), in_turn.end_batch();
    ASSERT_GT(removed, 0u);
    ASSERT_EQ(at_once.version(), in_turn.version());
    ASSERT_EQ(at_once.version(), versions.back() + 1);
    versions.push_back(at_once.version());
    ASSERT_EQ(at_once.size(), in_turn.size());
    for (const KeyedPoint& p : points) ASSERT_EQ(at_once.vertex_of(p.key), in_turn.vertex_of(p.key)) << p.key.view();
    ASSERT_EQ(at_once.triangulation().finite_triangles(), in_turn.triangulation().finite_triangles());
    ASSERT_EQ(triangles_of(at_once.triangulation(), mirror_at_once), triangles_of(at_once.triangulation()));
  }
  for (const std::uint64_t target : {versions[3], versions[1], versions[5], versions[0]}) {
    ASSERT_TRUE(at_once.restore(target));
    ASSERT_TRUE(in_turn.restore(target));
    ASSERT_EQ(at_once.size(), in_turn.size());
    for (const KeyedPoint& p : points) ASSERT_EQ(at_once.vertex_of(p.key), in_turn.vertex_of(p.key)) << p.key.view();
    ASSERT_EQ(triangles_of(at_once.triangulation()), triangles_of(in_turn.triangulation()));
    ASSERT_EQ(triangles_of(at_once.triangulation(), mirror_at_once), triangles_of(at_once.triangulation()));
  }
  EXPECT_EQ(at_once.size(), points.size());
}

// What an adapter keeps of the mirror: a copy written only at the cells
// take_dirty() lists (and every cell after a rebuild), and a multiset of
// triangles kept only from take_changes(). Both must stay equal to the mirror
// and the TIN through edits, batches, undo and restore, on a lattice whose
// edits kill and make different numbers of triangles.
TEST(MeshMirror, DirtyCellsAndChangesAreAllAnAdapterNeeds) {
  EditableTin tin({.locate = LocateMethod::walk, .seed = 5});
  MeshMirror mirror;
  mirror.set_recording(true);
  tin.set_update_observer(&MeshMirror::follow, &mirror);
  std::mt19937_64 random(21);
  std::vector<KeyedPoint> start;
  for (int i = 0; i < 60; ++i) start.push_back({"s" + std::to_string(i), lattice_point(random), 0.0, 0});
  tin.load(start);
  std::vector<std::array<VertexId, 3>> copy;
  std::multiset<std::array<VertexId, 3>> kept;
  auto sorted = [](std::array<VertexId, 3> t) {
    std::sort(t.begin(), t.end());
    return t;
  };
  auto follow = [&] {
    const MeshMirror::Dirty dirty = mirror.take_dirty();
    copy.resize(mirror.size());
    if (dirty.everything) {
      kept.clear();
      for (std::size_t c = 0; c < mirror.size(); ++c) copy[c] = mirror.cell(c), kept.insert(sorted(mirror.cell(c)));
      mirror.take_changes();
    }
    for (std::uint32_t c : dirty.cells)
      if (c < copy.size()) copy[c] = mirror.cell(c);
    // A triangle made and destroyed again since the last take is in both
    // lists: kept + added - removed, counted.
    const MeshMirror::Changes changes = mirror.take_changes();
    std::map<std::array<VertexId, 3>, int> count;
    for (const auto& t : kept) ++count[t];
    for (const auto& t : changes.added) ++count[sorted(t)];
    for (const auto& t : changes.removed) --count[sorted(t)];
    kept.clear();
    for (const auto& [t, c] : count) {
      ASSERT_GE(c, 0);
      ASSERT_LE(c, 1);
      if (c == 1) kept.insert(t);
    }
    std::multiset<std::array<VertexId, 3>> now;
    for (const auto& t : tin.triangulation().finite_triangles()) now.insert(sorted(t));
    ASSERT_EQ(kept, now);
    for (std::size_t c = 0; c < mirror.size(); ++c) ASSERT_EQ(copy[c], mirror.cell(c)) << "cell " << c;
    ASSERT_EQ(triangles_of(tin.triangulation(), mirror), triangles_of(tin.triangulation()));
  };
  follow();
  std::vector<PointKey> keys;
  for (const KeyedPoint& p : start) keys.push_back(p.key);
  for (int step = 0; step < 400; ++step) {
    const int what = static_cast<int>(random() % 6);
    if (what == 0 || what == 1) {
      const PointKey key = "a" + std::to_string(step);
      if (tin.add({key, lattice_point(random), 0.0, 0})) keys.push_back(key);
    } else if (what == 2) {
      tin.remove(keys[random() % keys.size()]);
    } else if (what == 3) {
      tin.begin_batch();
      for (int k = 0; k < 5; ++k) tin.remove(keys[random() % keys.size()]);
      for (int k = 0; k < 3; ++k) {
        const PointKey key = "b" + std::to_string(step) + "_" + std::to_string(k);
        if (tin.add({key, lattice_point(random), 0.0, 0})) keys.push_back(key);
      }
      tin.end_batch();
    } else if (what == 4) {
      tin.undo(1 + random() % 3);
    } else {
      tin.restore(tin.oldest_version() + random() % (tin.newest_version() - tin.oldest_version() + 1));
    }
    follow();
    if (::testing::Test::HasFatalFailure()) return;
  }
}

TEST(PointSetSync, ReplacedPointSetsGiveWhatAFreshBuildGives) {
  EditableTin tin({.locate = LocateMethod::history_dag});
  MeshMirror mirror;
  tin.set_update_observer(&MeshMirror::follow, &mirror);
  PointSetSync sync(tin, /*rebuild_fraction=*/0.5);
  std::mt19937_64 random(5);
  std::vector<KeyedPoint> set;
  for (int i = 0; i < 60; ++i) set.push_back({"k" + std::to_string(i), lattice_point(random), 0.0, 0});
  int next_key = 60;
  std::size_t incremental = 0;
  for (int round = 0; round < 150; ++round) {
    for (std::size_t i = 0; i < set.size(); ++i) set[i].row = i;
    ASSERT_EQ(PointSetSync::find_problem(set), "");
    const SyncReport report = sync.sync(set);
    incremental += !report.rebuilt;
    // Keep-first: the points that are not the first at their (x, y) wait.
    std::vector<Point2> distinct;
    std::set<std::pair<double, double>> seen;
    for (const KeyedPoint& p : set)
      if (seen.insert({p.xy.x, p.xy.y}).second) {
        distinct.push_back(p.xy);
        ASSERT_FALSE(tin.vertex_of(p.key).is_none()) << "round " << round << " " << p.key;
      }
    ASSERT_EQ(tin.size(), distinct.size());
    ASSERT_EQ(sync.waiting_count(), set.size() - distinct.size());
    ASSERT_EQ(triangles_of(tin.triangulation(), mirror), fresh_triangles(distinct)) << "round " << round;
    // The next set: a few points removed, moved (some onto others) and added.
    const int edits = std::uniform_int_distribution<int>(1, 4)(random);
    for (int e = 0; e < edits; ++e) {
      const int kind = std::uniform_int_distribution<int>(0, 2)(random);
      const std::size_t at = std::uniform_int_distribution<std::size_t>(0, set.size() - 1)(random);
      if (kind == 0 && set.size() > 10) set.erase(set.begin() + at);
      else if (kind == 1) set[at].xy = lattice_point(random), set[at].z += 1;
      else set.insert(set.begin() + at, {"k" + std::to_string(next_key++), lattice_point(random), 0.0, 0});
    }
  }
  EXPECT_GT(incremental, 140u);  // Small edits are applied, not rebuilt.
  EXPECT_TRUE(tin.triangulation().validate().ok);
}

TEST(PointSetSync, FindsDuplicateIdsAndNonFinitePoints) {
  std::vector<KeyedPoint> set{{"a", {0, 0}, 0, 0}, {"b", {1, 0}, 0, 1}, {"a", {0, 1}, 0, 2}};
  EXPECT_EQ(PointSetSync::find_problem(set), "id 'a' is used by points 0 and 2");
  set[2].key = "c";
  set[1].z = std::nan("");
  EXPECT_EQ(PointSetSync::find_problem(set), "point 1 has a non-finite coordinate or elevation");
}

TEST(EditScript, ParsesAndReportsLinesExactly) {
  const auto commands = parse_edit_script("add 7 1 2 3\n# a comment\n  remove 7  \nmove 8 1 1 1\nundo\nredo 2\n");
  ASSERT_EQ(commands.size(), 5u);
  EXPECT_EQ(commands[1].line, 3u);
  EXPECT_EQ(commands[1].text, "remove 7");
  EXPECT_EQ(commands[4].steps, 2u);
  auto message = [](const std::string& text) {
    try {
      parse_edit_script(text);
    } catch (const EditScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("add 1 2 3\n"), "1: expected 'add ID X Y Z' in 'add 1 2 3'");
  EXPECT_EQ(message("\nadd 1 x 3 4"), "2: x 'x' is not a number in 'add 1 x 3 4'");
  EXPECT_EQ(message("move 1 1 nan 4"), "1: y 'nan' is not finite in 'move 1 1 nan 4'");
  EXPECT_EQ(message("undo 0"), "1: the step count '0' is not a positive whole number in 'undo 0'");
  EXPECT_EQ(message("drop 3"), "1: unknown command 'drop' (add, remove, move, undo, redo) in 'drop 3'");
  // Words past the most a command has (five) still make a line malformed.
  EXPECT_EQ(message("add 1 2 3 4 5"), "1: expected 'add ID X Y Z' in 'add 1 2 3 4 5'");
  EXPECT_EQ(message("move 1 2 3 4 5 6 7"), "1: expected 'move ID X Y Z' in 'move 1 2 3 4 5 6 7'");
  EXPECT_EQ(message("remove 1 2"), "1: expected 'remove ID' in 'remove 1 2'");
  EXPECT_EQ(message("undo 1 2 3 4 5 6"), "1: expected 'undo [K]' in 'undo 1 2 3 4 5 6'");
  EXPECT_EQ(parse_edit_script("add\t9 \t1\t2 3  ")[0].z, 3.0);
}

TEST(EditScript, AppliesAndStopsAtTheFirstBadLine) {
  EditableTin tin;
  apply_edit_script(tin, parse_edit_script("add a 0 0 1\nadd b 1 0 1\nadd c 0 1 1\nmove c 1 1 2\nundo\n"));
  EXPECT_EQ(tin.version(), 3u);
  auto message = [&](const std::string& text) {
    try {
      apply_edit_script(tin, parse_edit_script(text));
    } catch (const EditScriptError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("add a 5 5 5"), "1: duplicate id 'a' in 'add a 5 5 5'");
  EXPECT_EQ(message("add d 0 0 5"), "1: the point is already in the TIN as id 'a' in 'add d 0 0 5'");
  EXPECT_EQ(message("remove zz"), "1: unknown id 'zz' in 'remove zz'");
  EXPECT_EQ(message("redo 2"), "1: cannot redo 2 versions, only 1 to redo in 'redo 2'");
  EXPECT_EQ(message("undo 9"), "1: cannot undo 9 versions, only 3 to undo in 'undo 9'");
}

TEST(TerrainAttributes, SlopeAndAspectOfKnownPlanes) {
  // z = x: rises to the east, so it faces west; 45 degrees.
  const auto east = slope_aspect({Point2{0, 0}, Point2{1, 0}, Point2{0, 1}}, {0, 1, 0});
  EXPECT_DOUBLE_EQ(east.slope_degrees, 45.0);
  EXPECT_DOUBLE_EQ(east.aspect_degrees, 270.0);
  // z = -2y: falls to the north.
  const auto north = slope_aspect({Point2{0, 0}, Point2{1, 0}, Point2{0, 1}}, {0, 0, -2});
  EXPECT_NEAR(north.aspect_degrees, 0.0, 1e-12);
  EXPECT_NEAR(north.slope_degrees, std::atan(2.0) * 180 / std::acos(-1.0), 1e-12);
  const auto flat = slope_aspect({Point2{0, 0}, Point2{1, 0}, Point2{0, 1}}, {3, 3, 3});
  EXPECT_EQ(flat.slope_degrees, 0.0);
  EXPECT_TRUE(std::isnan(flat.aspect_degrees));
}

}  // namespace
}  // namespace tin::editing

namespace tin {
namespace {

// Caught by the editing layer: a refused insertion (a duplicate point) after
// an undo used to drop the redo line although it changed nothing.
TEST(Journal, ARefusedInsertionKeepsTheRedoLine) {
  Triangulation tin;
  tin.insert({0, 0});
  tin.insert({1, 0});
  tin.insert({0, 1});
  ASSERT_TRUE(tin.undo());
  EXPECT_FALSE(tin.insert({0, 0}).inserted);
  EXPECT_EQ(tin.newest_version(), 3u);
  ASSERT_TRUE(tin.redo());
  EXPECT_EQ(tin.vertex_count(), 3u);
  EXPECT_TRUE(tin.insert({2, 2}).inserted);  // A real change does drop it.
  ASSERT_TRUE(tin.undo(2));
  EXPECT_EQ(tin.newest_version(), 4u);
  EXPECT_TRUE(tin.insert({5, 5}).inserted);
  EXPECT_EQ(tin.newest_version(), 3u);
}

}  // namespace
}  // namespace tin
