// The site file: one SQLite database in the GeoPackage layout (OGC 12-128r18,
// version 1.3: application_id 'GPKG', user_version 10300), so that QGIS and
// GDAL open its two layers of the current version:
//
//   points     PointZ   fid, geom, point_id TEXT UNIQUE, elevation, description,
//                       work_x, work_y (the point in the TIN's working plane)
//   triangles  PolygonZ fid, geom, a, b, c (the corners' point fids, the
//                       smallest first, counter-clockwise; UNIQUE)
//
// each with the GeoPackage R-tree spatial index (rtree_points_geom,
// rtree_triangles_geom, kept by the standard triggers, whose ST_MinX ...
// ST_IsEmpty functions a Site registers on its connection), and, beside
// them, the session's own tables:
//
//   tin_layout   the layout version (kLayoutVersion)
//   tin_frame    the coordinate frame as text (geographic_frame.hpp)
//   tin_state    current version, newest version, generation (bumped by every commit)
//   tin_history  one row per version: time, command, counts, kind, target
//   tin_changes  per version, the point changes that lead to it from the
//                version before: id, the point before and after (NULL: absent)
//   tin_slots    the current version's TIN as the core's slots, in pages of
//                kSlotsPerPage (SlotPage), so that a command opens the TIN
//                without rebuilding it and writes back only the pages its
//                edit changed; id = kind << 32 | page number
//   tin_slot_counts  how many vertex and triangle slots the pages hold (no
//                row: the slots are not stored yet, the TIN is built from
//                the points and its slots written at the next edit)
//
// Every edit is one SQLite transaction, taken with BEGIN IMMEDIATE (the
// write lock) before anything is read, so two editors never interleave. The
// journal is WAL with synchronous=FULL: a process killed at any instant
// leaves the last committed version, and readers (QGIS) never block an edit.
//
// Coordinates: geom holds the user's own x, y, z (longitude, latitude for a
// geographic site, EPSG:4326), work_x/work_y the frame's image of them.
//
// Errors are SiteError, what() "PATH: REASON", REASON one of:
//   cannot open the site (SQLITE MESSAGE)
//   the site exists already                                 (create)
//   not a SQLite file (a tin site is a GeoPackage)
//   not a GeoPackage (application_id is 0x...)
//   not a tin site (no tin_layout table)
//   site layout version N is not this tin's (M): refusing to read it
//   cannot upgrade the site from layout 1: the backup BACKUP exists already
//   the file is corrupt (its stored TIN: REASON)            (Session, opening the slots:
//                                                            Triangulation::open_slots's reasons, a page
//                                                            missing or misshapen, a vertex's fid)
//   the file is corrupt (SQLITE MESSAGE)                    (any read)
//   site is locked by another edit                          (Kind::locked)
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "tin_session/geopackage_geometry.hpp"
#include "tin_session/sqlite_database.hpp"

namespace tin::session {

// Layout 2 added tin_slots and tin_slot_counts; a layout 1 site is upgraded
// on opening (after a copy of it is kept, see Site::Site).
inline constexpr std::int64_t kLayoutVersion = 2;
inline constexpr std::int32_t kApplicationIdGpkg = 0x47504B47;  // 'GPKG'
inline constexpr std::int32_t kGeoPackageVersion = 10300;

// A surveyed point as the site stores it.
struct PointState {
  double x = 0, y = 0, z = 0;  // The user's coordinates.
  double work_x = 0, work_y = 0;  // The TIN's plane coordinates (the frame's image of x, y).
  std::string description;
  friend bool operator==(const PointState&, const PointState&) = default;
};

// One point's change within a version.
struct PointChange {
  std::string id;
  std::optional<PointState> before;  // Empty: the id named no point.
  std::optional<PointState> after;
};

// The same as append_version writes it, over states the caller keeps: a long
// script changes 10^6 points, and copies of their ids and states would cost
// about 200 bytes each while the version is written.
struct PointChangeView {
  std::string_view id;
  const PointState* before = nullptr;  // Null: the id named no point.
  const PointState* after = nullptr;
};

// A version's row of tin_history.
struct VersionRecord {
  std::uint64_t version = 0;
  std::string time;     // UTC, ISO 8601.
  std::string command;  // As the user gave it.
  std::string kind;     // create, add, remove, move, apply, import, disable, enable
  std::optional<std::uint64_t> target;  // disable, enable: the version switched.
  std::uint64_t added = 0, removed = 0, moved = 0;
};

// The coordinate reference system of the layers.
struct SiteCrs {
  std::int32_t srs_id = -1;  // -1: undefined Cartesian; 4326: WGS 84 longitude/latitude.
  std::string name;          // For a site's own CRS (srs_id 100000).
  std::string wkt;
};

struct SiteState {
  std::uint64_t current = 0;
  std::uint64_t newest = 0;
  std::uint64_t generation = 0;
};

// The stored slots: how many, and one page of them.
struct SlotCounts {
  std::uint64_t vertex_slots = 0, triangle_slots = 0;
};
enum class SlotKind : std::int64_t { vertices = 0, triangles = 1 };
// Slots per page: a vertex page is 32 KiB (x, y, z, fid: little-endian
// doubles and an int64), a triangle page 24 KiB (three uint32 corners, then
// three uint32 neighbours, 0xFFFFFFFF for none; frame vertices keep the
// core's handles).
inline constexpr std::uint32_t kSlotsPerPage = 1024;
inline constexpr std::size_t kVertexSlotBytes = 32, kTriangleSlotBytes = 24;

class Site {
 public:
  // How long a writer waits for another's lock: a short while, or (wait) an hour.
  static constexpr int kBusyTimeoutMs = 2000;
  static constexpr int kWaitTimeoutMs = 3600 * 1000;

  // Makes a new site file with empty layers. Fails if the file exists. The
  // layers' R-trees are filled, and their triggers made, by index_layers(),
  // which the creator calls once it has written the first points and
  // triangles (in the same transaction).
  // The file is in rollback-journal mode until the creator, done writing
  // it, calls log_ahead() (outside a transaction).
  static void create(const std::filesystem::path& path, const SiteCrs& crs, const std::string& frame_text);
  void log_ahead();
  // Opens an existing site, checking that it is one of this layout. A site
  // of layout 1 is upgraded first: copied to upgrade_backup(path) (which
  // must not exist), then given the slot tables in one transaction; its TIN
  // is built from the points until the next edit stores the slots.
  Site(const std::filesystem::path& path, bool wait_for_lock = false);
  static std::filesystem::path upgrade_backup(const std::filesystem::path& path) {
    return path.string() + ".layout-1.bak";
  }
  // The layout the site had when it was opened (1: it was upgraded).
  std::int64_t opened_layout() const { return opened_layout_; }

  const std::string& name() const { return db_.name(); }
  Database& database() { return db_; }

  // --- Transactions --------------------------------------------------------
  void begin_edit();  // The write lock, or SiteError::Kind::locked.
  void begin_read();
  void commit();
  void rollback();  // Never throws.

  // --- What is stored ------------------------------------------------------
  SiteState state();
  void set_state(const SiteState& state);
  std::string frame_text();
  SiteCrs crs();
  std::size_t point_count();
  std::size_t largest_point_fid();  // 0 when there are no points.
  std::size_t triangle_count();
  // Calls `each` for every point, in fid order.
  void read_points(const std::function<void(std::int64_t fid, const std::string& id, const PointState&)>& each);

  // One point by its id or by its fid (none: no such point).
  std::optional<std::int64_t> fid_of(const std::string& id);
  // Every point's fid and id, in one pass.
  void read_point_ids(const std::function<void(std::int64_t fid, std::string_view id)>& each);
  std::optional<std::pair<std::string, PointState>> point_of_fid(std::int64_t fid);
  // The points of many fids, many a statement: each(fid, state) for each
  // fid that names a point, in no particular order.
  void points_of_fids(std::span<const std::int64_t> fids,
                      const std::function<void(std::int64_t fid, PointState&& point)>& each);

  // --- The stored slots ------------------------------------------------------
  std::optional<SlotCounts> slot_counts();
  void set_slot_counts(const SlotCounts& counts);
  // Calls `each` for every stored page of `kind`, in page order.
  void read_slot_pages(SlotKind kind,
                       const std::function<void(std::uint32_t page, std::span<const std::uint8_t> data)>& each);
  void write_slot_page(SlotKind kind, std::uint32_t page, std::span<const std::uint8_t> data);
  void delete_slot_pages();  // All of them, before the slots are written afresh.

  // --- The layers ----------------------------------------------------------
  // Rows of new points; the first gets the layer's next fid, the others
  // the fids after it in turn (returned: the first).
  struct PointRow {
    std::string_view id;
    const PointState* point;
  };
  std::int64_t insert_points(std::span<const PointRow> rows);
  void update_point(std::int64_t fid, const PointState& point);
  void delete_points(std::span<const std::int64_t> fids);
  // A triangle row: its corners' point fids counter-clockwise, the smallest
  // first, with their coordinates.
  struct TriangleRow {
    std::array<std::int64_t, 3> fids;
    std::array<Point3, 3> corners;
  };
  void insert_triangles(std::span<const TriangleRow> rows);
  void delete_triangle(std::array<std::int64_t, 3> fids);
  // A rewrite of the whole triangles layer: every row deleted and the
  // corners' unique index dropped, so that the rows written next go in
  // without an index update each; `index_triangle_corners` makes the index
  // again from them, in one sort. Call `unindex_layer("triangles")` first:
  // without the R-tree's triggers the delete empties the table in one step.
  void delete_all_triangles();
  void index_triangle_corners();
  // Fills both layers' R-trees and makes their triggers.
  void index_layers();
  // An edit that rewrites much of a layer (`layer`: "points" or
  // "triangles") drops its R-tree and triggers first, and has them made
  // again from the rows at the end, in the same transaction: one pass over
  // the layer instead of a trigger and a tree update for every row written.
  // False, doing nothing, when the layer has no R-tree.
  bool unindex_layer(const std::string& layer);
  void index_layer(const std::string& layer);

  // --- History -------------------------------------------------------------
  void append_version(const VersionRecord& record, std::span<const PointChangeView> changes);
  std::vector<VersionRecord> versions();
  std::optional<VersionRecord> version(std::uint64_t v);
  std::vector<PointChange> changes_of(std::uint64_t version);
  void delete_versions_after(std::uint64_t version);
  // Sets the last_change of both layers (gpkg_contents) to now.
  void touch_contents();

 private:
  void check_layout();
  void upgrade_from_layout_1();
  Statement& cached(int slot, const char* sql);
  // The point of a points row selected as "geom, elevation, description,
  // work_x, work_y" from column `geom` on; a blob that is not a PointZ is
  // a corrupt file (`fid` names the row in the message).
  PointState point_state_of_row(Statement& s, int geom, std::int64_t fid);

  Database db_;
  std::int32_t srs_id_ = -1;
  std::int64_t opened_layout_ = kLayoutVersion;
  std::vector<std::optional<Statement>> statements_;
};

// The time now as GeoPackage writes it: "2026-12-16T13:45:00.000Z".
std::string utc_now();

}  // namespace tin::session
