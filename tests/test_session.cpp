// Survey sessions through the library: long random runs whose every step is
// checked against a fresh build of the model's points (the stored triangles
// layer, not only the TIN in memory), sessions reopened as another process
// would, edits that fail leaving the site as it was, the files that must be
// refused, the write lock, and the GeoPackage geometry blobs.
#include <gtest/gtest.h>

#include <sqlite3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <set>

#include "tin/triangulation.hpp"
#include "tin_session/geopackage_geometry.hpp"
#include "tin_session/rtree_bulk_load.hpp"
#include "tin_session/sqlite_database.hpp"
#include "tin_session/session.hpp"
#include "tin_session/site_error.hpp"

namespace tin::session {
namespace {

namespace fs = std::filesystem;

struct ModelPoint {
  double x, y, z;
  friend bool operator==(const ModelPoint&, const ModelPoint&) = default;
};
using Model = std::map<std::string, ModelPoint>;
using CoordinateTriangle = std::array<std::pair<double, double>, 3>;

CoordinateTriangle canonical(CoordinateTriangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::set<CoordinateTriangle> fresh_triangles(const Model& model) {
  std::vector<Point2> xy;
  for (const auto& [id, p] : model) xy.push_back({p.x, p.y});
  Triangulation fresh({.locate = LocateMethod::walk});
  fresh.insert_batch(xy);
  std::set<CoordinateTriangle> out;
  for (const auto& t : fresh.finite_triangles()) {
    CoordinateTriangle c;
    for (int k = 0; k < 3; ++k) c[k] = {fresh.point(t[k]).x, fresh.point(t[k]).y};
    out.insert(canonical(c));
  }
  return out;
}

// The site's layers as stored, read with SQLite directly.
struct Stored {
  Model points;
  std::set<CoordinateTriangle> triangles;
  std::size_t triangle_rows = 0;
  // By fid: min x, max x, min y, max y; as the R-trees hold them, and the rows' own.
  std::map<std::int64_t, std::array<double, 4>> points_indexed, triangles_indexed, points_boxes, triangles_boxes;
  std::vector<std::string> index_checks;  // SQLite's rtreecheck() of each R-tree: "ok" when sound.
  std::string corners_index;  // The triangles' unique index: its columns, "a,b,c" when whole.
};

Stored read_stored(const fs::path& path) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  Stored stored;
  std::map<std::int64_t, std::pair<double, double>> xy_of_fid;
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, "SELECT fid, point_id, geom, elevation FROM points", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW) {
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(s, 2));
    const std::optional<Point3> p = read_point_blob({blob, static_cast<std::size_t>(sqlite3_column_bytes(s, 2))});
    EXPECT_TRUE(p.has_value());
    EXPECT_EQ(p->z, sqlite3_column_double(s, 3));
    stored.points[reinterpret_cast<const char*>(sqlite3_column_text(s, 1))] = {p->x, p->y, p->z};
    xy_of_fid[sqlite3_column_int64(s, 0)] = {p->x, p->y};
  }
  sqlite3_finalize(s);
  sqlite3_prepare_v2(db, "SELECT a, b, c FROM triangles", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW) {
    CoordinateTriangle t;
    for (int k = 0; k < 3; ++k) {
      const auto it = xy_of_fid.find(sqlite3_column_int64(s, k));
      EXPECT_NE(it, xy_of_fid.end()) << "a triangle names a point that is not there";
      if (it != xy_of_fid.end()) t[k] = it->second;
    }
    stored.triangles.insert(canonical(t));
    ++stored.triangle_rows;
  }
  sqlite3_finalize(s);
  // Each layer's R-tree (the GeoPackage spatial index) holds every row once,
  // with the row's box rounded outwards to floats.
  auto boxes = [&](const char* sql) {
    std::map<std::int64_t, std::array<double, 4>> out;
    sqlite3_prepare_v2(db, sql, -1, &s, nullptr);
    while (sqlite3_step(s) == SQLITE_ROW)
      out[sqlite3_column_int64(s, 0)] = {sqlite3_column_double(s, 1), sqlite3_column_double(s, 2),
                                         sqlite3_column_double(s, 3), sqlite3_column_double(s, 4)};
    sqlite3_finalize(s);
    return out;
  };
  std::map<std::int64_t, std::array<double, 4>> expected_points, expected_triangles;
  for (const auto& [fid, xy] : xy_of_fid) expected_points[fid] = {xy.first, xy.first, xy.second, xy.second};
  sqlite3_prepare_v2(db, "SELECT fid, a, b, c FROM triangles", -1, &s, nullptr);
  while (sqlite3_step(s) == SQLITE_ROW) {
    std::array<double, 4> box{HUGE_VAL, -HUGE_VAL, HUGE_VAL, -HUGE_VAL};
    for (int k = 1; k <= 3; ++k) {
      const auto [x, y] = xy_of_fid[sqlite3_column_int64(s, k)];
      box = {std::min(box[0], x), std::max(box[1], x), std::min(box[2], y), std::max(box[3], y)};
    }
    expected_triangles[sqlite3_column_int64(s, 0)] = box;
  }
  sqlite3_finalize(s);
  for (const char* check : {"SELECT rtreecheck('rtree_points_geom')", "SELECT rtreecheck('rtree_triangles_geom')"}) {
    sqlite3_prepare_v2(db, check, -1, &s, nullptr);
    EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
    stored.index_checks.push_back(reinterpret_cast<const char*>(sqlite3_column_text(s, 0)));
    sqlite3_finalize(s);
  }
  sqlite3_prepare_v2(db,
                     "SELECT group_concat(i.name) FROM pragma_index_list('triangles') AS l, "
                     "pragma_index_info(l.name) AS i WHERE l.name = 'triangles_corners' AND l.\"unique\"",
                     -1, &s, nullptr);
  EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
  if (const unsigned char* columns = sqlite3_column_text(s, 0))
    stored.corners_index = reinterpret_cast<const char*>(columns);
  sqlite3_finalize(s);
  stored.points_indexed = boxes("SELECT id, minx, maxx, miny, maxy FROM rtree_points_geom");
  stored.triangles_indexed = boxes("SELECT id, minx, maxx, miny, maxy FROM rtree_triangles_geom");
  stored.points_boxes = std::move(expected_points);
  stored.triangles_boxes = std::move(expected_triangles);
  sqlite3_close(db);
  return stored;
}

// The R-tree's boxes against the rows' own: the same fids, each box the
// row's rounded outwards by less than a float's step.
void expect_indexed(const std::map<std::int64_t, std::array<double, 4>>& indexed,
                    const std::map<std::int64_t, std::array<double, 4>>& rows, const std::string& what) {
  ASSERT_EQ(indexed.size(), rows.size()) << what << ": the R-tree and the layer differ in rows";
  for (const auto& [fid, box] : rows) {
    const auto it = indexed.find(fid);
    ASSERT_NE(it, indexed.end()) << what << ": row " << fid << " is not in the R-tree";
    for (int k = 0; k < 4; ++k) {
      const double held = it->second[k], own = box[k];
      EXPECT_TRUE(k % 2 == 0 ? held <= own : held >= own) << what << ": row " << fid << "'s box is not covered";
      EXPECT_LE(std::abs(held - own), 1e-6 * (1 + std::abs(own))) << what << ": row " << fid << "'s box is not its own";
    }
  }
}

void expect_site_holds(const fs::path& path, const Model& model, const std::string& step) {
  const Stored stored = read_stored(path);
  ASSERT_EQ(stored.points, model) << step;
  const std::set<CoordinateTriangle> fresh = fresh_triangles(model);
  EXPECT_EQ(stored.triangle_rows, stored.triangles.size()) << step << ": a triangle stored twice";
  ASSERT_EQ(stored.triangles, fresh) << step;
  EXPECT_EQ(stored.index_checks, (std::vector<std::string>{"ok", "ok"})) << step;
  EXPECT_EQ(stored.corners_index, "a,b,c") << step;
  expect_indexed(stored.points_indexed, stored.points_boxes, step + ", points");
  expect_indexed(stored.triangles_indexed, stored.triangles_boxes, step + ", triangles");
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& name) : path(fs::temp_directory_path() / ("tin_session_" + name)) {
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() { fs::remove_all(path); }
};

io::PointTable table_of(const Model& model) {
  io::PointTable t;
  std::uint64_t line = 0;
  for (const auto& [id, p] : model) {
    t.x.push_back(p.x), t.y.push_back(p.y), t.z.push_back(p.z);
    t.id.push_back(id);
    t.source_line.push_back(++line);
  }
  return t;
}

TEST(Session, RandomEditsUndoRedoRestoreAndReopenMatchFreshBuilds) {
  TempDir dir("random");
  const fs::path site = dir.path / "site.gpkg";
  std::mt19937_64 random(7);
  // A small lattice: cocircular and collinear points everywhere.
  std::uniform_int_distribution<int> coordinate(0, 14);
  auto free_point = [&](const Model& m) {
    for (;;) {
      const ModelPoint p{double(coordinate(random)), double(coordinate(random)), double(coordinate(random))};
      bool taken = false;
      for (const auto& [id, q] : m) taken |= q.x == p.x && q.y == p.y;
      if (!taken) return p;
    }
  };
  Model model;
  for (int i = 0; i < 30; ++i) model["S" + std::to_string(i)] = free_point(model);
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  std::vector<Model> versions{model};  // The line of versions.
  std::size_t current = 0;
  int next_id = 0;
  auto session = std::make_unique<Session>(site);
  for (int step = 0; step < 160; ++step) {
    if (step % 5 == 0) session = std::make_unique<Session>(site);  // As a new process opens it (the stored slots).
    const int what = std::uniform_int_distribution<int>(0, 9)(random);
    Model next = versions[current];
    std::string label;
    bool edit = true;
    if (what <= 2 || next.size() < 5) {
      const std::string id = "N" + std::to_string(next_id++);
      const ModelPoint p = free_point(next);
      session->add({id, p.x, p.y, p.z, std::nullopt}, "add");
      next[id] = p;
      label = "add " + id;
    } else if (what <= 4) {
      auto it = next.begin();
      std::advance(it, std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(random));
      session->remove(it->first, "remove");
      label = "remove " + it->first;
      next.erase(it);
    } else if (what == 5) {
      auto it = next.begin();
      std::advance(it, std::uniform_int_distribution<std::size_t>(0, next.size() - 1)(random));
      const ModelPoint p = random() % 2 ? free_point(next) : ModelPoint{it->second.x, it->second.y, it->second.z + 1};
      session->move({it->first, p.x, p.y, p.z, std::nullopt}, "move");
      it->second = p;
      label = "move " + it->first;
    } else if (what == 6) {
      // A script: several edits and an undo inside it, one version.
      const std::string a = "N" + std::to_string(next_id++), b = "N" + std::to_string(next_id++);
      const ModelPoint pa = free_point(next);
      next[a] = pa;
      const ModelPoint pb = free_point(next);
      next.erase(a);
      std::string script = "add " + a + " " + std::to_string(pa.x) + " " + std::to_string(pa.y) + " 1\n" +
                           "add " + b + " " + std::to_string(pb.x) + " " + std::to_string(pb.y) + " 2\n" +
                           "undo\n" + "remove " + a + "\n";
      session->apply(script, "script.txt", "apply");
      label = "apply";
    } else if (what == 7 && current > 0) {
      const std::uint64_t k = std::uniform_int_distribution<std::uint64_t>(1, current)(random);
      session->undo(k);
      current -= k;
      edit = false;
      label = "undo " + std::to_string(k);
    } else if (what == 8 && current + 1 < versions.size()) {
      const std::uint64_t k = std::uniform_int_distribution<std::uint64_t>(1, versions.size() - 1 - current)(random);
      session->redo(k);
      current += k;
      edit = false;
      label = "redo " + std::to_string(k);
    } else {
      const std::uint64_t v = std::uniform_int_distribution<std::uint64_t>(0, versions.size() - 1)(random);
      session->restore(v);
      current = v;
      edit = false;
      label = "restore " + std::to_string(v);
    }
    if (edit) {
      versions.resize(current + 1);
      versions.push_back(next);
      ++current;
    }
    ASSERT_EQ(session->state().current, current) << label;
    expect_site_holds(site, versions[current], "step " + std::to_string(step) + ": " + label);
  }
  // Every version, exported after a restore, is what a fresh build gives.
  for (std::uint64_t v = 0; v < versions.size(); v += 7) {
    const io::Mesh mesh = Session(site).mesh(v);
    std::set<CoordinateTriangle> exported;
    for (const auto& t : mesh.triangles) {
      CoordinateTriangle c;
      for (int k = 0; k < 3; ++k) c[k] = {mesh.vertices[t[k]][0], mesh.vertices[t[k]][1]};
      exported.insert(canonical(c));
    }
    EXPECT_EQ(exported, fresh_triangles(versions[v])) << "export of version " << v;
  }
}

TEST(Session, DisableAndEnableSwitchOneVersion) {
  TempDir dir("switch");
  const fs::path site = dir.path / "site.gpkg";
  Model model{{"1", {0, 0, 1}}, {"2", {10, 0, 2}}, {"3", {0, 10, 3}}, {"4", {10, 10, 4}}};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  Session s(site);
  s.add({"5", 5, 5, 9, std::string("spot")}, "add 5");  // version 1
  s.add({"6", 2, 7, 8, std::nullopt}, "add 6");         // version 2
  EXPECT_EQ(s.disable(1, "disable 1").version, 3u);
  Model expected = model;
  expected["6"] = {2, 7, 8};
  expect_site_holds(site, expected, "after disable 1");
  EXPECT_THROW(s.disable(1, "again"), SiteError);
  EXPECT_EQ(s.enable(1, "enable 1").version, 4u);
  expected["5"] = {5, 5, 9};
  expect_site_holds(site, expected, "after enable 1");
  try {
    s.enable(1, "again");
    FAIL();
  } catch (const SiteError& e) {
    EXPECT_EQ(std::string(e.what()), site.string() + ": version 1 is not disabled");
  }
  s.move({"6", 3, 7, 8, std::nullopt}, "move 6");
  try {
    s.disable(2, "disable 2");
    FAIL();
  } catch (const SiteError& e) {
    EXPECT_EQ(std::string(e.what()), site.string() + ": cannot disable version 2: point '6' was changed by a later version");
  }
  const VersionDiff d = s.diff(0, 5);
  EXPECT_EQ(d.added, (std::vector<std::string>{"5", "6"}));
  EXPECT_TRUE(d.removed.empty() && d.moved.empty());
  EXPECT_GT(d.triangles_added, 0u);
}

TEST(Session, AFailedEditChangesNothing) {
  TempDir dir("failed");
  const fs::path site = dir.path / "site.gpkg";
  Model model{{"1", {0, 0, 1}}, {"2", {10, 0, 2}}, {"3", {0, 10, 3}}};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  Session s(site);
  s.add({"4", 4, 4, 4, std::nullopt}, "add 4");
  model["4"] = {4, 4, 4};
  auto expect_error = [&](auto&& call, const std::string& message) {
    try {
      call();
      ADD_FAILURE() << "no error, expected " << message;
    } catch (const SiteError& e) {
      EXPECT_EQ(std::string(e.what()), message);
      EXPECT_EQ(e.kind, SiteError::Kind::bad_edit);
    }
    expect_site_holds(site, model, message);
    EXPECT_EQ(s.state().current, 1u);
    EXPECT_EQ(s.log().size(), 2u);
  };
  const std::string name = site.string();
  expect_error([&] { s.add({"2", 5, 5, 5, std::nullopt}, "add"); }, name + ": id '2' is in the site already");
  expect_error([&] { s.add({"9", 10, 0, 5, std::nullopt}, "add"); },
               name + ": the point is already in the TIN as id '2' in 'add 9 10 0 5'");
  expect_error([&] { s.add({"a b", 1, 2, 5, std::nullopt}, "add"); },
               name + ": id 'a b' is not a valid point id (empty, or with a blank or '#')");
  expect_error([&] { s.remove("7", "remove"); }, name + ": unknown id '7'");
  expect_error([&] { s.move({"7", 1, 1, 1, std::nullopt}, "move"); }, name + ": unknown id '7'");
  expect_error([&] { s.apply("add 10 1 1 1\nremove 1\nremove 99\n", "day.txt", "apply"); },
               "day.txt:3: unknown id '99' in 'remove 99'");
  expect_error([&] { s.apply("add 10 1 1 1\nadd 11 2 x 1\n", "day.txt", "apply"); },
               "day.txt:2: y 'x' is not a number in 'add 11 2 x 1'");
  io::PointTable day = table_of({{"12", {3, 3, 3}}, {"3", {7, 7, 7}}});
  expect_error([&] { s.import(day, "day.pnezd", false, "import"); },
               "day.pnezd:2: id '3' is in the site already (use --update to move it)");
  expect_error([&] { s.undo(5); }, name + ": cannot undo 5 versions, only 1 to undo");
  expect_error([&] { s.redo(1); }, name + ": cannot redo 1 versions, only 0 to redo");
  expect_error([&] { s.restore(9); }, name + ": no version 9 (versions 0 to 1)");
  // --update moves the existing ids.
  s.import(day, "day.pnezd", true, "import --update");
  model["12"] = {3, 3, 3};
  model["3"] = {7, 7, 7};
  expect_site_holds(site, model, "import --update");
}

// A script that replaces most of a site's points rewrites both layers: their
// R-trees are made again after the rows are written (not kept up row by
// row), and the editor's questions about the site's ids are answered from
// the ids read whole once there are many. Then a small edit keeps the remade
// trees up through their triggers, and undo rewrites the layers back.
TEST(Session, AScriptThatRewritesMostOfTheSiteKeepsItsLayersAndIndexWhole) {
  TempDir dir("rewrite");
  const fs::path site = dir.path / "site.gpkg";
  std::mt19937_64 random(11);
  std::uniform_real_distribution<double> coordinate(0, 1000);
  auto number = [](double v) {
    char text[32];
    std::snprintf(text, sizeof text, "%.17g", v);
    return std::string(text);
  };
  Model model;
  for (int i = 1; i <= 400; ++i) model[std::to_string(i)] = {coordinate(random), coordinate(random), double(i)};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  const Model created = model;
  // 300 new ids first (each a question the site answers: none), then 300
  // of the site's removed and 50 moved, most asked after the ids are read.
  std::string script;
  for (int i = 0; i < 300; ++i) {
    const ModelPoint p{coordinate(random), coordinate(random), 1.5};
    script += "add n" + std::to_string(i) + " " + number(p.x) + " " + number(p.y) + " 1.5\n";
    model["n" + std::to_string(i)] = p;
  }
  for (int i = 1; i <= 300; ++i) {
    script += "remove " + std::to_string(i) + "\n";
    model.erase(std::to_string(i));
  }
  for (int i = 301; i <= 350; ++i) {
    const ModelPoint p{coordinate(random), coordinate(random), 2.5};
    script += "move " + std::to_string(i) + " " + number(p.x) + " " + number(p.y) + " 2.5\n";
    model[std::to_string(i)] = p;
  }
  Session s(site);
  const EditSummary summary = s.apply(script, "day.txt", "apply");
  EXPECT_EQ(summary.added, 300u);
  EXPECT_EQ(summary.removed, 300u);
  EXPECT_EQ(summary.moved, 50u);
  expect_site_holds(site, model, "the long script");

  // Lines after the ids were read whole still meet the site's ids.
  std::string many_new;
  for (int i = 0; i < 400; ++i) many_new += "add m" + std::to_string(i) + " " + number(coordinate(random)) + " 0.5 0\n";
  auto expect_refused = [&](const std::string& last, const std::string& message) {
    try {
      Session(site).apply(many_new + last, "late.txt", "apply");
      ADD_FAILURE() << "no error, expected " << message;
    } catch (const SiteError& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
    expect_site_holds(site, model, message);
  };
  expect_refused("add 390 1 2 3\n", "late.txt:401: duplicate id '390' in 'add 390 1 2 3'");
  expect_refused("remove 7\n", "late.txt:401: unknown id '7' in 'remove 7'");
  expect_refused("move n9 1 2 3\nadd n9 4 5 6\n", "late.txt:402: duplicate id 'n9' in 'add n9 4 5 6'");

  // A small edit in a new process: the remade R-trees' triggers keep them up.
  Session(site).add({"extra", 500.5, 500.25, 7, std::nullopt}, "add extra");
  model["extra"] = {500.5, 500.25, 7};
  expect_site_holds(site, model, "an add after the long script");
  Session again(site);
  again.undo(2);
  expect_site_holds(site, created, "undo of the add and the script");
  again.redo(1);
  model.erase("extra");
  expect_site_holds(site, model, "redo of the script");
}

// Lines that leave a point as it was (a move to where it is, its removal and
// an add at the same place, an add of a new id and its removal) change no
// point, and a point named by several lines changes once: the summary and
// the version count each point once, and the site holds the result.
TEST(Session, AScriptThatPutsPointsBackChangesOnlyWhatMoved) {
  TempDir dir("back");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 0; i < 20; ++i) model[std::to_string(i + 1)] = {double(i % 5) * 3 + 0.25 * i, double(i / 5) * 2, double(i)};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  auto at = [&](const std::string& id) {
    const ModelPoint& p = model.at(id);
    char text[96];
    std::snprintf(text, sizeof text, "%.17g %.17g %.17g", p.x, p.y, p.z);
    return std::string(text);
  };
  const std::string script = "move 5 " + at("5") + "\nremove 6\nadd 6 " + at("6") +
                             "\nadd t 1 1 1\nremove t\nmove 7 0.5 0.75 9\n"
                             "move 8 1.5 0.5 2\nadd u 3.5 0.25 4\nmove 8 2.5 0.5 3\nmove u 4.5 0.25 5\n";
  model["7"] = {0.5, 0.75, 9};
  model["8"] = {2.5, 0.5, 3};
  model["u"] = {4.5, 0.25, 5};
  Session s(site);
  const EditSummary summary = s.apply(script, "back.txt", "apply");
  EXPECT_EQ(summary.added, 1u);
  EXPECT_EQ(summary.removed, 0u);
  EXPECT_EQ(summary.moved, 2u);
  const VersionDiff diff = s.diff(0, 1);
  EXPECT_EQ(diff.added, std::vector<std::string>{"u"});
  EXPECT_TRUE(diff.removed.empty());
  EXPECT_EQ(diff.moved, (std::vector<std::string>{"7", "8"}));
  expect_site_holds(site, model, "the points put back");
}

// The triangles an edit made and destroyed again cancel: a point added and
// removed in one script leaves the triangles around it as they were, in
// whatever slots, and the version names no triangle as removed or added.
// A later add in the same script counts only the triangles it changed net.
TEST(Session, TrianglesMadeAndDestroyedInOneScriptCancel) {
  TempDir dir("cancel");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 0; i < 30; ++i) model[std::to_string(i + 1)] = {double(i % 6) * 2 + 0.125 * i, double(i / 6) * 2, 1.0};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  Session s(site);
  const EditSummary back = s.apply("add t 5.1 4.9 1\nremove t\nadd w 3.1 2.9 2\nremove w\n", "back.txt", "apply");
  EXPECT_EQ(back.added + back.removed + back.moved, 0u);
  EXPECT_EQ(back.triangles_removed, 0u);
  EXPECT_EQ(back.triangles_added, 0u);
  expect_site_holds(site, model, "added and taken back");
  // A point inside the hull splits its triangle and flips some edges:
  // Euler's formula gives two more triangles net, which is all the count is.
  const EditSummary kept = s.apply("add t 5.1 4.9 1\nremove t\nadd u 5.1 4.9 3\n", "kept.txt", "apply");
  model["u"] = {5.1, 4.9, 3};
  EXPECT_EQ(kept.added, 1u);
  EXPECT_EQ(kept.triangles_added, kept.triangles_removed + 2);
  expect_site_holds(site, model, "one added");
}

// A session that has edited the site and then meets a script naming many
// ids lists the site's ids (the editor's KeyDirectory::each_key): the rows
// its own edits wrote are not the opening's and are passed over, and the ids
// they name keep what those edits made of them.
TEST(Session, ManyIdsAfterEditsInTheSameSessionMeetTheEditsOwnRows) {
  TempDir dir("listed");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 1; i <= 40; ++i) model[std::to_string(i)] = {double(i % 7) * 3 + 0.125 * i, double(i / 7) * 2, double(i)};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  Session s(site);
  s.add({"a", 7.25, 5.5, 1, std::nullopt}, "add a");
  s.move({"3", 2.75, 9.5, 4, std::nullopt}, "move 3");
  s.remove("4", "remove 4");
  model["a"] = {7.25, 5.5, 1};
  model["3"] = {2.75, 9.5, 4};
  model.erase("4");
  std::string script;
  for (int i = 0; i < 300; ++i) {
    const ModelPoint p{100 + double(i % 20), 100 + double(i / 20), 0.5};
    script += "add m" + std::to_string(i) + " " + std::to_string(int(p.x)) + " " + std::to_string(int(p.y)) + " 0.5\n";
    model["m" + std::to_string(i)] = p;
  }
  script += "remove a\nmove 3 1.5 9.5 6\nadd 4 4.5 8.5 2\nremove 5\n";
  model.erase("a");
  model["3"] = {1.5, 9.5, 6};
  model["4"] = {4.5, 8.5, 2};
  model.erase("5");
  const EditSummary summary = s.apply(script, "many.txt", "apply");
  EXPECT_EQ(summary.added, 301u);
  EXPECT_EQ(summary.removed, 2u);
  EXPECT_EQ(summary.moved, 1u);
  expect_site_holds(site, model, "many ids after edits");
}

// A site whose triangles layer has no R-tree (made before sites had one,
// or its index dropped in a GIS) takes a long script all the same, and is
// left without one.
TEST(Session, ALayerWithoutAnRtreeIsRewrittenWithoutOne) {
  TempDir dir("no_rtree");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 0; i < 60; ++i) model[std::to_string(i + 1)] = {double(i % 8) * 3 + 0.5 * (i / 8), double(i / 8) * 2, 1};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(site.c_str(), &db), SQLITE_OK);
  std::string drop;
  for (const char* trigger : {"insert", "update1", "update2", "update3", "update4", "delete"})
    drop += std::string("DROP TRIGGER rtree_triangles_geom_") + trigger + ";";
  ASSERT_EQ(sqlite3_exec(db, (drop + "DROP TABLE rtree_triangles_geom;").c_str(), nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  std::string script;
  for (int i = 1; i <= 50; ++i) {
    script += "remove " + std::to_string(i) + "\n";
    model.erase(std::to_string(i));
  }
  Session(site).apply(script, "day.txt", "apply");
  ASSERT_EQ(sqlite3_open_v2(site.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  auto count = [&](const char* sql) {
    sqlite3_stmt* s = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(db, sql, -1, &s, nullptr), SQLITE_OK);
    EXPECT_EQ(sqlite3_step(s), SQLITE_ROW);
    const std::int64_t n = sqlite3_column_int64(s, 0);
    sqlite3_finalize(s);
    return n;
  };
  EXPECT_EQ(count("SELECT count(*) FROM sqlite_master WHERE name LIKE 'rtree_triangles_geom%'"), 0);
  EXPECT_EQ(count("SELECT count(*) FROM triangles"), std::int64_t(fresh_triangles(model).size()));
  EXPECT_EQ(count("SELECT count(*) FROM points"), std::int64_t(model.size()));
  EXPECT_EQ(count("SELECT count(*) FROM rtree_points_geom"), std::int64_t(model.size()));
  sqlite3_close(db);
}

TEST(Session, AGeographicSiteKeepsItsFrameForLaterPoints) {
  TempDir dir("lonlat");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  std::mt19937_64 random(2);
  std::uniform_real_distribution<double> jitter(0.0, 0.01);
  for (int i = 0; i < 40; ++i) model[std::to_string(i)] = {15 + jitter(random), 46 + jitter(random), 300.0 + i};
  const io::PointTable first = table_of(model);
  io::FrameRequest request;
  request.geographic = true;
  Session::create(site, {&first, "lonlat.txt", request, "create --lonlat"});
  Session s(site);
  EXPECT_EQ(s.info().crs.srs_id, 4326);
  s.add({"new", 15.02, 45.99, 310, std::string("outside the fitted extent")}, "add");
  const io::FittedFrame fitted = io::CoordinateFrame::fit(request, first, "lonlat.txt");
  const io::FramePoint expected = fitted.frame.forward({15.02, 45.99, 310});
  bool found = false;
  for (const auto& [id, p] : s.points())
    if (id == "new") {
      found = true;
      EXPECT_EQ(p.x, 15.02);  // The user's own numbers in the layer,
      EXPECT_EQ(p.y, 45.99);
      EXPECT_EQ(p.work_x, expected.x);  // the frame's image in the TIN, bit for bit.
      EXPECT_EQ(p.work_y, expected.y);
      EXPECT_EQ(p.description, "outside the fitted extent");
    }
  EXPECT_TRUE(found);
  // The TIN is the Delaunay triangulation of the working coordinates.
  Model working;
  for (const auto& [id, p] : s.points()) working[id] = {p.work_x, p.work_y, p.z};
  const io::Mesh mesh = s.mesh();
  std::map<std::pair<double, double>, std::pair<double, double>> work_of;
  for (const auto& [id, p] : s.points()) work_of[{p.x, p.y}] = {p.work_x, p.work_y};
  std::set<CoordinateTriangle> exported;
  for (const auto& t : mesh.triangles) {
    CoordinateTriangle c;
    for (int k = 0; k < 3; ++k) c[k] = work_of.at({mesh.vertices[t[k]][0], mesh.vertices[t[k]][1]});
    exported.insert(canonical(c));
  }
  EXPECT_EQ(exported, fresh_triangles(working));
}

void write_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

std::string open_error(const fs::path& path) {
  try {
    Session s(path);
    s.info();
    s.add({"new", 123.5, 456.5, 1, std::nullopt}, "add");
  } catch (const SiteError& e) {
    EXPECT_EQ(e.kind, SiteError::Kind::bad_file);
    return e.what();
  }
  return "(no error)";
}

TEST(Site, RefusesWhatIsNotASiteOfThisLayout) {
  TempDir dir("refuse");
  const fs::path missing = dir.path / "missing.gpkg";
  EXPECT_EQ(open_error(missing), missing.string() + ": cannot open the site (no such file or not readable)");
  const fs::path text = dir.path / "points.gpkg";
  write_file(text, "1,2,3,4,CP\n");
  EXPECT_EQ(open_error(text), text.string() + ": not a SQLite file (a tin site is a GeoPackage)");
  const fs::path foreign = dir.path / "foreign.gpkg";
  {
    sqlite3* db = nullptr;
    sqlite3_open(foreign.c_str(), &db);
    sqlite3_exec(db, "CREATE TABLE t(x)", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  EXPECT_EQ(open_error(foreign), foreign.string() + ": not a GeoPackage (application_id is 0x00000000)");
  {
    sqlite3* db = nullptr;
    sqlite3_open(foreign.c_str(), &db);
    sqlite3_exec(db, "PRAGMA application_id = 1196444487", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  EXPECT_EQ(open_error(foreign), foreign.string() + ": not a tin site (no tin_layout table)");

  const fs::path old = dir.path / "old.gpkg";
  Model model;
  for (int i = 0; i < 400; ++i) model[std::to_string(i)] = {double(i % 20), double(i / 20) + (i % 3) * 0.25, double(i)};
  const io::PointTable points = table_of(model);
  Session::create(old, {&points, "p.txt", std::nullopt, "create"});
  {
    sqlite3* db = nullptr;
    sqlite3_open(old.c_str(), &db);
    sqlite3_exec(db, "UPDATE tin_layout SET layout_version = 0", nullptr, nullptr, nullptr);
    sqlite3_close(db);
  }
  EXPECT_EQ(open_error(old), old.string() + ": site layout version 0 is not this tin's (2): refusing to read it");

  // Truncated: the header survives, pages are missing.
  const fs::path cut = dir.path / "cut.gpkg";
  Session::create(cut, {&points, "p.txt", std::nullopt, "create"});
  const auto size = fs::file_size(cut);
  fs::resize_file(cut, size / 2);
  const std::string message = open_error(cut);
  EXPECT_EQ(message.rfind(cut.string() + ": the file is corrupt (", 0), 0u) << message;

  // Overwritten pages in the middle.
  const fs::path garbled = dir.path / "garbled.gpkg";
  Session::create(garbled, {&points, "p.txt", std::nullopt, "create"});
  {
    std::fstream f(garbled, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(4096 * 2);
    const std::string noise(4096 * 3, '\x5a');
    f.write(noise.data(), static_cast<std::streamsize>(noise.size()));
  }
  const std::string garbled_message = open_error(garbled);
  EXPECT_EQ(garbled_message.rfind(garbled.string() + ": ", 0), 0u) << garbled_message;
  EXPECT_NE(garbled_message, "(no error)");

  EXPECT_THROW(Session::create(old, {&points, "p.txt", std::nullopt, "create"}), SiteError);
}

void execute_sql(const fs::path& path, const char* sql) {
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  char* error = nullptr;
  EXPECT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, &error), SQLITE_OK) << (error ? error : "");
  sqlite3_free(error);
  sqlite3_close(db);
}

std::int64_t query_integer(const fs::path& path, const char* sql) {
  sqlite3* db = nullptr;
  EXPECT_EQ(sqlite3_open_v2(path.c_str(), &db, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db, sql, -1, &s, nullptr);
  const std::int64_t value = sqlite3_step(s) == SQLITE_ROW ? sqlite3_column_int64(s, 0) : -1;
  sqlite3_finalize(s);
  sqlite3_close(db);
  return value;
}

// A site of layout 1 is what this layout is without the slot tables.
void make_layout_1(const fs::path& path) {
  execute_sql(path, "DROP TABLE tin_slots; DROP TABLE tin_slot_counts; UPDATE tin_layout SET layout_version = 1");
}

TEST(Site, ALayout1SiteIsUpgradedAfterACopyIsKept) {
  TempDir dir("upgrade");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 0; i < 300; ++i) model[std::to_string(i)] = {double(i % 17), double(i / 17) + (i % 4) * 0.5, double(i)};
  const io::PointTable points = table_of(model);
  Session::create(site, {&points, "p.txt", std::nullopt, "create"});
  Session(site).add({"extra", 3.25, 4.75, 9, std::nullopt}, "add extra");
  model["extra"] = {3.25, 4.75, 9};
  make_layout_1(site);
  const fs::path backup = Site::upgrade_backup(site);
  {
    Session s(site);
    EXPECT_EQ(s.info().layout_version, 2);
    EXPECT_EQ(query_integer(backup, "SELECT layout_version FROM tin_layout"), 1);
    EXPECT_EQ(query_integer(backup, "SELECT count(*) FROM points"), std::int64_t(model.size()));
    EXPECT_EQ(query_integer(site, "SELECT count(*) FROM tin_slot_counts"), 0);  // Stored at the next edit.
    expect_site_holds(site, model, "upgraded, before an edit");
    s.add({"later", 8.125, 2.5, 1, std::nullopt}, "add later");
    model["later"] = {8.125, 2.5, 1};
    EXPECT_EQ(query_integer(site, "SELECT count(*) FROM tin_slot_counts"), 1);
  }
  expect_site_holds(site, model, "upgraded, after an edit");
  Session again(site);  // From the stored slots now.
  again.remove("extra", "remove extra");
  model.erase("extra");
  expect_site_holds(site, model, "reopened from the slots");
  EXPECT_EQ(again.undo(1).version, 2u);
  model["extra"] = {3.25, 4.75, 9};
  expect_site_holds(site, model, "undo across the upgrade");

  // A second upgrade never overwrites a backup.
  const fs::path other = dir.path / "other.gpkg";
  Session::create(other, {&points, "p.txt", std::nullopt, "create"});
  make_layout_1(other);
  std::ofstream(Site::upgrade_backup(other)) << "keep me";
  EXPECT_EQ(open_error(other), other.string() + ": cannot upgrade the site from layout 1: the backup " +
                                   Site::upgrade_backup(other).string() + " exists already");
}

TEST(Site, ASiteWithoutItsSlotsIsRebuiltAndStoresThemAgain) {
  TempDir dir("restore_slots");
  const fs::path site = dir.path / "site.gpkg";
  Model model;
  for (int i = 0; i < 3000; ++i) model[std::to_string(i)] = {double(i % 61) + (i % 7) * 0.125, double(i / 61), double(i)};
  const io::PointTable points = table_of(model);
  Session::create(site, {&points, "p.txt", std::nullopt, "create"});
  {
    Session s(site);
    const std::string script = [&] {
      std::string text;
      for (int i = 0; i < 3000; i += 2) text += "remove " + std::to_string(i) + "\n";
      return text;
    }();
    s.apply(script, "thin.txt", "apply");
    for (int i = 0; i < 3000; i += 2) model.erase(std::to_string(i));
  }
  // Without its slot counts the site is rebuilt from its points, a TIN of
  // fewer slots than the pages the site holds: those must not survive.
  execute_sql(site, "DELETE FROM tin_slot_counts");
  Session(site).add({"a", 20.0625, 3.5, 1, std::nullopt}, "add a");
  model["a"] = {20.0625, 3.5, 1};
  expect_site_holds(site, model, "rebuilt and stored");
  Session(site).add({"b", 30.0625, 7.5, 2, std::nullopt}, "add b");  // From the slots stored afresh.
  model["b"] = {30.0625, 7.5, 2};
  expect_site_holds(site, model, "opened from the new slots");

  // Sparse fids (a site rebuilt after many edits): the fid index is then a
  // sorted list rather than an array by fid.
  {
    Site stored(site);
    stored.begin_edit();
    stored.database().execute(
        "UPDATE points SET fid = fid * 100000; UPDATE triangles SET a = a * 100000, b = b * 100000, c = c * 100000;"
        "DELETE FROM tin_slot_counts");
    stored.commit();
  }
  Session(site).remove("1", "remove 1");  // Rebuilt, then stored with the sparse fids.
  model.erase("1");
  expect_site_holds(site, model, "sparse fids, rebuilt");
  Session(site).move({"3", 33.25, 9.5, 4, std::nullopt}, "move 3");  // Opened from the slots.
  model["3"] = {33.25, 9.5, 4};
  expect_site_holds(site, model, "sparse fids, from the slots");
}

TEST(Site, StoredSlotsThatAreNotATinAreRefused) {
  TempDir dir("slots");
  Model model;
  for (int i = 0; i < 3000; ++i) model[std::to_string(i)] = {double(i % 61) + (i % 7) * 0.125, double(i / 61), double(i)};
  const io::PointTable points = table_of(model);
  auto site_with = [&](const std::string& name, const char* sql) {
    const fs::path site = dir.path / name;
    Session::create(site, {&points, "p.txt", std::nullopt, "create"});
    execute_sql(site, sql);
    return site;
  };
  // The first triangle page: its slots are 1024 in a whole page.
  const fs::path short_page = site_with("short.gpkg", "UPDATE tin_slots SET data = substr(data, 1, 100) WHERE id = 4294967296");
  EXPECT_EQ(open_error(short_page), short_page.string() +
                                        ": the file is corrupt (its stored TIN: page 0 of the triangle slots is missing or misshapen)");
  const fs::path missing = site_with("missing.gpkg", "DELETE FROM tin_slots WHERE id = 4294967297");
  EXPECT_EQ(open_error(missing), missing.string() +
                                     ": the file is corrupt (its stored TIN: page 2 of the triangle slots is missing or misshapen)");
  // Slot 0's first two corners swapped: clockwise.
  const fs::path flipped = site_with(
      "flipped.gpkg",
      "UPDATE tin_slots SET data = substr(data, 5, 4) || substr(data, 1, 4) || substr(data, 9) WHERE id = 4294967296");
  const std::string message = open_error(flipped);
  EXPECT_EQ(message.rfind(flipped.string() + ": the file is corrupt (its stored TIN: triangle slot ", 0), 0u) << message;
  const fs::path counts = site_with("counts.gpkg", "UPDATE tin_slot_counts SET triangle_slots = triangle_slots + 5000");
  // The last page is shorter than the count says.
  EXPECT_EQ(open_error(counts), counts.string() +
                                    ": the file is corrupt (its stored TIN: page 5 of the triangle slots is missing or misshapen)");
  const fs::path cut = site_with("cut.gpkg", "DELETE FROM tin_slots WHERE id >= 4294967301");
  EXPECT_EQ(open_error(cut), cut.string() + ": the file is corrupt (its stored TIN: triangle slot pages are missing)");
}

TEST(Site, ACreateIgnoresTheWalOfADeletedSite) {
  TempDir dir("stale_wal");
  const fs::path site = dir.path / "site.gpkg";
  const fs::path wal = site.string() + "-wal", saved = dir.path / "saved-wal";
  Model model;
  for (int i = 0; i < 300; ++i) model[std::to_string(i)] = {double(i % 17), double(i / 17) + 0.5 * (i % 2), double(i)};
  const io::PointTable points = table_of(model);
  Session::create(site, {&points, "p.txt", std::nullopt, "create"});
  {
    Session s(site);
    s.remove("5", "remove");  // Leaves frames in the WAL while the session is open.
    ASSERT_TRUE(fs::exists(wal));
    fs::copy_file(wal, saved);
  }
  fs::remove(site);
  fs::copy_file(saved, wal);  // What `rm site.gpkg` leaves when a session was killed.
  Session::create(site, {&points, "p.txt", std::nullopt, "create"});
  // Made with a rollback journal, the site is left in WAL mode (bytes 18
  // and 19 of the header: 2).
  {
    std::ifstream in(site, std::ios::binary);
    char header[20];
    in.read(header, sizeof header);
    EXPECT_EQ(header[18], 2);
    EXPECT_EQ(header[19], 2);
  }
  Session s(site);
  s.add({"new", 0.25, 0.75, 1, std::nullopt}, "add");
  model["new"] = {0.25, 0.75, 1};
  expect_site_holds(site, model, "the new site");
}

TEST(Site, ASecondWriterIsToldTheSiteIsLocked) {
  TempDir dir("lock");
  const fs::path site = dir.path / "site.gpkg";
  Model model{{"1", {0, 0, 1}}, {"2", {10, 0, 2}}, {"3", {0, 10, 3}}};
  const io::PointTable first = table_of(model);
  Session::create(site, {&first, "first.txt", std::nullopt, "create"});
  Site holder(site);
  holder.begin_edit();
  Session other(site);
  try {
    other.add({"4", 4, 4, 4, std::nullopt}, "add");
    FAIL();
  } catch (const SiteError& e) {
    EXPECT_EQ(e.kind, SiteError::Kind::locked);
    EXPECT_EQ(std::string(e.what()), site.string() + ": site is locked by another edit");
  }
  // Readers are not blocked by a writer (WAL).
  EXPECT_EQ(other.info().points, 3u);
  holder.rollback();
  other.add({"4", 4, 4, 4, std::nullopt}, "add");
  model["4"] = {4, 4, 4};
  expect_site_holds(site, model, "after the lock is released");
}

// Trees whose root is a leaf, or one, two or three levels above the leaves: what bulk_load_rtree
// writes, SQLite's rtree module checks (rtreecheck), searches as a brute
// force over the boxes does, and goes on editing soundly.
TEST(RtreeBulkLoad, ATreeTheModuleChecksSearchesAndEdits) {
  TempDir dir("rtree");
  for (const std::size_t count : {std::size_t(1), std::size_t(40), std::size_t(300), std::size_t(3000), std::size_t(140000)}) {
    const fs::path path = dir.path / ("boxes" + std::to_string(count) + ".sqlite");
    Database db(path, Database::Mode::create, 1000);
    db.execute("CREATE VIRTUAL TABLE boxes USING rtree(id, minx, maxx, miny, maxy)");
    std::mt19937_64 random(count);
    std::uniform_real_distribution<double> place(-500, 500), size(0, 3);
    std::vector<RtreeBox> boxes;
    for (std::size_t i = 0; i < count; ++i) {
      const double x = place(random), y = place(random);
      boxes.push_back({std::int64_t(3 * i + 1), x, x + size(random), y, y + size(random)});
    }
    db.execute("BEGIN");
    bulk_load_rtree(db, "boxes", boxes);
    db.execute("COMMIT");
    auto check = [&](const std::string& when) {
      Statement s = db.prepare("SELECT rtreecheck('boxes')");
      ASSERT_TRUE(s.step());
      EXPECT_EQ(s.text(0), "ok") << count << " boxes, " << when;
    };
    check("loaded");
    auto expect_search_finds = [&](const std::string& when) {
      std::uniform_real_distribution<double> corner(-520, 520);
      std::size_t met = 0;
      for (int q = 0; q < 20; ++q) {
        const double x = corner(random), y = corner(random), w = q % 2 ? 40 : 400;
        std::set<std::int64_t> found, meeting, near;
        Statement s = db.prepare("SELECT id FROM boxes WHERE minx <= ? AND maxx >= ? AND miny <= ? AND maxy >= ?");
        s.bind(1, x + w).bind(2, x).bind(3, y + w).bind(4, y);
        while (s.step()) found.insert(s.integer(0));
        // Every box that meets the window is found (the floats hold the
        // boxes rounded outwards), and none farther than a float's rounding.
        auto meets = [&](const RtreeBox& b, double slack) {
          return b.min_x <= x + w + slack && b.max_x >= x - slack && b.min_y <= y + w + slack && b.max_y >= y - slack;
        };
        for (const RtreeBox& b : boxes) {
          if (meets(b, 0)) meeting.insert(b.id);
          if (meets(b, 1e-3)) near.insert(b.id);
        }
        EXPECT_TRUE(std::includes(found.begin(), found.end(), meeting.begin(), meeting.end())) << count << " boxes, " << when;
        EXPECT_TRUE(std::includes(near.begin(), near.end(), found.begin(), found.end())) << count << " boxes, " << when;
        met += meeting.size();
      }
      if (count >= 40) {
        EXPECT_GT(met, 0u) << "windows that meet no box test nothing";
      }
    };
    expect_search_finds("loaded");
    // The module's own edits on the packed tree: deletions (full nodes
    // emptied, dissolved), insertions (full nodes split).
    db.execute("BEGIN");
    Statement erase = db.prepare("DELETE FROM boxes WHERE id = ?");
    for (std::size_t i = 0; i < boxes.size(); i += 2) erase.bind(1, boxes[i].id).run();
    std::vector<RtreeBox> kept;
    for (std::size_t i = 1; i < boxes.size(); i += 2) kept.push_back(boxes[i]);
    Statement insert = db.prepare("INSERT INTO boxes VALUES(?, ?, ?, ?, ?)");
    for (std::size_t i = 0; i < count / 2 + 1; ++i) {
      const double x = place(random), y = place(random);
      kept.push_back({std::int64_t(3 * i + 2), x, x + 1, y, y + 1});
      insert.bind(1, kept.back().id).bind(2, x).bind(3, x + 1).bind(4, y).bind(5, y + 1).run();
    }
    db.execute("COMMIT");
    boxes = kept;
    check("edited");
    expect_search_finds("edited");
  }
}

TEST(GeoPackageGeometry, BlobsHoldTheHeaderEnvelopeAndWkb) {
  const std::vector<std::uint8_t> point = point_blob({1.5, -2.25, 3}, 4326);
  ASSERT_EQ(point.size(), 8u + 48u + 29u);
  EXPECT_EQ(point[0], 'G');
  EXPECT_EQ(point[1], 'P');
  EXPECT_EQ(point[3], 0x05);  // little-endian, xyz envelope
  const std::optional<Point3> back = read_point_blob(point);
  ASSERT_TRUE(back);
  EXPECT_EQ(back->x, 1.5);
  EXPECT_EQ(back->y, -2.25);
  EXPECT_EQ(back->z, 3);
  const std::vector<std::uint8_t> triangle = triangle_blob({{{0, 0, 1}, {1, 0, 2}, {0, 1, 3}}}, -1);
  EXPECT_EQ(triangle.size(), 8u + 48u + 13u + 4u * 24u);
  EXPECT_FALSE(read_point_blob(triangle));
}

}  // namespace
}  // namespace tin::session
