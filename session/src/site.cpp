#include "tin_session/site.hpp"

#include <chrono>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <sqlite3.h>

#include "tin_session/rtree_bulk_load.hpp"
#include "tin_session/site_error.hpp"

namespace tin::session {
namespace {

constexpr const char* kWgs84Wkt =
    "GEOGCS[\"WGS 84\",DATUM[\"WGS_1984\",SPHEROID[\"WGS 84\",6378137,298.257223563,AUTHORITY[\"EPSG\",\"7030\"]],"
    "AUTHORITY[\"EPSG\",\"6326\"]],PRIMEM[\"Greenwich\",0,AUTHORITY[\"EPSG\",\"8901\"]],UNIT[\"degree\","
    "0.0174532925199433,AUTHORITY[\"EPSG\",\"9122\"]],AXIS[\"Latitude\",NORTH],AXIS[\"Longitude\",EAST],"
    "AUTHORITY[\"EPSG\",\"4326\"]]";

// The GeoPackage core tables (the spec's table definitions) and the site's.
constexpr const char* kSchema = R"sql(
CREATE TABLE gpkg_spatial_ref_sys (
  srs_name TEXT NOT NULL, srs_id INTEGER NOT NULL PRIMARY KEY, organization TEXT NOT NULL,
  organization_coordsys_id INTEGER NOT NULL, definition TEXT NOT NULL, description TEXT);
CREATE TABLE gpkg_contents (
  table_name TEXT NOT NULL PRIMARY KEY, data_type TEXT NOT NULL, identifier TEXT UNIQUE,
  description TEXT DEFAULT '', last_change DATETIME NOT NULL DEFAULT (strftime('%Y-%m-%dT%H:%M:%fZ','now')),
  min_x DOUBLE, min_y DOUBLE, max_x DOUBLE, max_y DOUBLE, srs_id INTEGER,
  CONSTRAINT fk_gc_r_srs_id FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys(srs_id));
CREATE TABLE gpkg_geometry_columns (
  table_name TEXT NOT NULL, column_name TEXT NOT NULL, geometry_type_name TEXT NOT NULL,
  srs_id INTEGER NOT NULL, z TINYINT NOT NULL, m TINYINT NOT NULL,
  CONSTRAINT pk_geom_cols PRIMARY KEY (table_name, column_name),
  CONSTRAINT uk_gc_table_name UNIQUE (table_name),
  CONSTRAINT fk_gc_tn FOREIGN KEY (table_name) REFERENCES gpkg_contents(table_name),
  CONSTRAINT fk_gc_srs FOREIGN KEY (srs_id) REFERENCES gpkg_spatial_ref_sys (srs_id));
CREATE TABLE points (
  fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom POINT, point_id TEXT NOT NULL UNIQUE,
  elevation DOUBLE NOT NULL, description TEXT, work_x DOUBLE NOT NULL, work_y DOUBLE NOT NULL);
CREATE TABLE triangles (
  fid INTEGER PRIMARY KEY AUTOINCREMENT NOT NULL, geom POLYGON,
  a INTEGER NOT NULL, b INTEGER NOT NULL, c INTEGER NOT NULL);
CREATE UNIQUE INDEX triangles_corners ON triangles(a, b, c);
CREATE TABLE tin_layout (layout_version INTEGER NOT NULL);
CREATE TABLE tin_frame (frame TEXT NOT NULL);
CREATE TABLE tin_state (current_version INTEGER NOT NULL, newest_version INTEGER NOT NULL,
  generation INTEGER NOT NULL);
CREATE TABLE tin_history (
  version INTEGER PRIMARY KEY, time TEXT NOT NULL, command TEXT NOT NULL, kind TEXT NOT NULL,
  target INTEGER, added INTEGER NOT NULL, removed INTEGER NOT NULL, moved INTEGER NOT NULL);
CREATE TABLE tin_changes (
  version INTEGER NOT NULL, seq INTEGER NOT NULL, point_id TEXT NOT NULL,
  before_x DOUBLE, before_y DOUBLE, before_z DOUBLE, before_work_x DOUBLE, before_work_y DOUBLE, before_description TEXT,
  after_x DOUBLE, after_y DOUBLE, after_z DOUBLE, after_work_x DOUBLE, after_work_y DOUBLE, after_description TEXT,
  PRIMARY KEY (version, seq)) WITHOUT ROWID;
)sql";

// The tables layout 2 added (also what an upgrade from layout 1 makes).
constexpr const char* kSlotSchema = R"sql(
CREATE TABLE tin_slots (id INTEGER PRIMARY KEY, data BLOB NOT NULL);
CREATE TABLE tin_slot_counts (vertex_slots INTEGER NOT NULL, triangle_slots INTEGER NOT NULL);
)sql";

std::int64_t slot_page_id(SlotKind kind, std::uint32_t page) {
  return static_cast<std::int64_t>(kind) << 32 | static_cast<std::int64_t>(page);
}

// The GeoPackage R-tree extension for a layer (OGC 12-128r18, annex F.3):
// the rtree table and the triggers that keep it in step with every write,
// ours or another program's (QGIS editing the layer).
std::string rtree_table_sql(const std::string& t) {
  return "CREATE VIRTUAL TABLE rtree_" + t + "_geom USING rtree(id, minx, maxx, miny, maxy);";
}

std::string rtree_triggers_sql(const std::string& t) {
  const std::string r = "rtree_" + t + "_geom";
  const std::string values = "VALUES (NEW.fid, ST_MinX(NEW.geom), ST_MaxX(NEW.geom), ST_MinY(NEW.geom), ST_MaxY(NEW.geom))";
  return "CREATE TRIGGER " + r + "_insert AFTER INSERT ON " + t +
         " WHEN (new.geom NOT NULL AND NOT ST_IsEmpty(NEW.geom)) BEGIN INSERT OR REPLACE INTO " + r + " " + values + "; END;"
         "CREATE TRIGGER " + r + "_update1 AFTER UPDATE OF geom ON " + t +
         " WHEN OLD.fid = NEW.fid AND (NEW.geom NOTNULL AND NOT ST_IsEmpty(NEW.geom)) BEGIN INSERT OR REPLACE INTO " + r +
         " " + values + "; END;"
         "CREATE TRIGGER " + r + "_update2 AFTER UPDATE OF geom ON " + t +
         " WHEN OLD.fid = NEW.fid AND (NEW.geom IS NULL OR ST_IsEmpty(NEW.geom)) BEGIN DELETE FROM " + r +
         " WHERE id = OLD.fid; END;"
         "CREATE TRIGGER " + r + "_update3 AFTER UPDATE ON " + t +
         " WHEN OLD.fid != NEW.fid AND (NEW.geom NOTNULL AND NOT ST_IsEmpty(NEW.geom)) BEGIN DELETE FROM " + r +
         " WHERE id = OLD.fid; INSERT OR REPLACE INTO " + r + " " + values + "; END;"
         "CREATE TRIGGER " + r + "_update4 AFTER UPDATE ON " + t +
         " WHEN OLD.fid != NEW.fid AND (NEW.geom IS NULL OR ST_IsEmpty(NEW.geom)) BEGIN DELETE FROM " + r +
         " WHERE id IN (OLD.fid, NEW.fid); END;"
         "CREATE TRIGGER " + r + "_delete AFTER DELETE ON " + t + " WHEN old.geom NOT NULL BEGIN DELETE FROM " + r +
         " WHERE id = OLD.fid; END;";
}

// ST_MinX, ST_MaxX, ST_MinY, ST_MaxY and ST_IsEmpty over geometry blobs, the
// SQL functions the R-tree triggers call (GDAL registers its own; a
// connection of ours needs these).
void envelope_function(sqlite3_context* context, int, sqlite3_value** argv) {
  const int which = static_cast<int>(reinterpret_cast<std::intptr_t>(sqlite3_user_data(context)));
  const auto* data = static_cast<const std::uint8_t*>(sqlite3_value_blob(argv[0]));
  const std::span<const std::uint8_t> blob(data, static_cast<std::size_t>(sqlite3_value_bytes(argv[0])));
  if (which == 4) {
    sqlite3_result_int(context, data ? blob_is_empty(blob) : 1);
    return;
  }
  const std::optional<std::array<double, 4>> envelope = data ? blob_envelope(blob) : std::nullopt;
  if (envelope)
    sqlite3_result_double(context, (*envelope)[which]);
  else
    sqlite3_result_null(context);
}

void register_geometry_functions(sqlite3* db) {
  const char* names[] = {"ST_MinX", "ST_MaxX", "ST_MinY", "ST_MaxY", "ST_IsEmpty"};
  for (std::intptr_t k = 0; k < 5; ++k)
    sqlite3_create_function_v2(db, names[k], 1, SQLITE_UTF8 | SQLITE_DETERMINISTIC, reinterpret_cast<void*>(k),
                               envelope_function, nullptr, nullptr, nullptr);
}

// The first 16 bytes of every SQLite database file.
constexpr char kSqliteMagic[16] = "SQLite format 3";

void bind_state(Statement& s, int first, const PointState* p) {
  if (!p) {
    for (int i = 0; i < 6; ++i) s.bind_null(first + i);
    return;
  }
  s.bind(first, p->x).bind(first + 1, p->y).bind(first + 2, p->z).bind(first + 3, p->work_x).bind(first + 4, p->work_y);
  s.bind(first + 5, std::string_view(p->description));
}

std::optional<PointState> read_state(const Statement& s, int first) {
  if (s.is_null(first)) return std::nullopt;
  return PointState{s.real(first),     s.real(first + 1), s.real(first + 2),
                    s.real(first + 3), s.real(first + 4), s.text(first + 5)};
}

VersionRecord read_record(const Statement& s) {
  VersionRecord r;
  r.version = static_cast<std::uint64_t>(s.integer(0));
  r.time = s.text(1);
  r.command = s.text(2);
  r.kind = s.text(3);
  if (!s.is_null(4)) r.target = static_cast<std::uint64_t>(s.integer(4));
  r.added = static_cast<std::uint64_t>(s.integer(5));
  r.removed = static_cast<std::uint64_t>(s.integer(6));
  r.moved = static_cast<std::uint64_t>(s.integer(7));
  return r;
}

std::string quoted(const std::string& text) {
  std::string out = "'";
  for (char c : text) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string utc_now() {
  const auto now = std::chrono::system_clock::now();
  const std::time_t seconds = std::chrono::system_clock::to_time_t(now);
  const auto millis =
      std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::tm utc{};
  gmtime_r(&seconds, &utc);
  char text[96];
  std::snprintf(text, sizeof text, "%04d-%02d-%02dT%02d:%02d:%02d.%03dZ", utc.tm_year + 1900, utc.tm_mon + 1,
                utc.tm_mday, utc.tm_hour, utc.tm_min, utc.tm_sec, static_cast<int>(millis));
  return text;
}

void Site::create(const std::filesystem::path& path, const SiteCrs& crs, const std::string& frame_text) {
  if (std::filesystem::exists(path))
    throw SiteError(SiteError::Kind::bad_file, path.string() + ": the site exists already");
  Database db(path, Database::Mode::create, kBusyTimeoutMs);
  register_geometry_functions(db.handle());
  // Made with a rollback journal, which a new file's pages do not go to:
  // each page is written once, where the WAL writes it twice (the log, then
  // the checkpoint). The creator switches the finished file to the WAL
  // (log_ahead), the mode every site is used in.
  db.execute("PRAGMA application_id = " + std::to_string(kApplicationIdGpkg) +
             "; PRAGMA user_version = " + std::to_string(kGeoPackageVersion));
  db.execute("BEGIN IMMEDIATE");
  db.execute(kSchema);
  db.execute(kSlotSchema);
  db.execute(
      "INSERT INTO gpkg_spatial_ref_sys VALUES"
      "('Undefined Cartesian SRS', -1, 'NONE', -1, 'undefined', 'undefined Cartesian coordinate reference system'),"
      "('Undefined geographic SRS', 0, 'NONE', 0, 'undefined', 'undefined geographic coordinate reference system'),"
      "('WGS 84 geodetic', 4326, 'EPSG', 4326, " + quoted(kWgs84Wkt) +
      ", 'longitude/latitude coordinates in decimal degrees on the WGS 84 spheroid')");
  if (crs.srs_id != -1 && crs.srs_id != 0 && crs.srs_id != 4326)
    db.execute("INSERT INTO gpkg_spatial_ref_sys VALUES(" + quoted(crs.name) + ", " + std::to_string(crs.srs_id) +
               ", 'NONE', " + std::to_string(crs.srs_id) + ", " + quoted(crs.wkt) + ", 'the site''s CRS')");
  const std::string srs = std::to_string(crs.srs_id);
  db.execute("INSERT INTO gpkg_contents(table_name, data_type, identifier, description, srs_id) VALUES"
             "('points', 'features', 'points', 'survey points of the current version', " + srs + "),"
             "('triangles', 'features', 'triangles', 'TIN triangles of the current version', " + srs + ")");
  db.execute("INSERT INTO gpkg_geometry_columns VALUES('points', 'geom', 'POINT', " + srs + ", 1, 0),"
             "('triangles', 'geom', 'POLYGON', " + srs + ", 1, 0)");
  db.execute(
      "CREATE TABLE gpkg_extensions (table_name TEXT, column_name TEXT, extension_name TEXT NOT NULL,"
      " definition TEXT NOT NULL, scope TEXT NOT NULL, CONSTRAINT ge_tce UNIQUE (table_name, column_name, extension_name));"
      "INSERT INTO gpkg_extensions VALUES"
      "('points', 'geom', 'gpkg_rtree_index', 'http://www.geopackage.org/spec120/#extension_rtree', 'write-only'),"
      "('triangles', 'geom', 'gpkg_rtree_index', 'http://www.geopackage.org/spec120/#extension_rtree', 'write-only')");
  // The R-trees are filled and their triggers made by index_layers(), once
  // the first points and triangles are in (one pass instead of a trigger a row).
  db.execute(rtree_table_sql("points") + rtree_table_sql("triangles"));
  db.execute("INSERT INTO tin_layout VALUES(" + std::to_string(kLayoutVersion) + ")");
  db.execute("INSERT INTO tin_frame VALUES(" + quoted(frame_text) + ")");
  db.execute("INSERT INTO tin_state VALUES(0, 0, 0)");
  db.execute("COMMIT");
}

Site::Site(const std::filesystem::path& path, bool wait_for_lock)
    : db_((
              [&] {
                // Refuse what is not a SQLite file before SQLite sees it (it
                // would otherwise report "file is not a database" later).
                std::ifstream in(path, std::ios::binary);
                if (!in)
                  throw SiteError(SiteError::Kind::bad_file,
                                  path.string() + ": cannot open the site (no such file or not readable)");
                char head[16] = {};
                in.read(head, sizeof head);
                if (in.gcount() != 16 || std::memcmp(head, kSqliteMagic, 16) != 0)
                  throw SiteError(SiteError::Kind::bad_file,
                                  path.string() + ": not a SQLite file (a tin site is a GeoPackage)");
              }(),
              path),
          Database::Mode::read_write, wait_for_lock ? kWaitTimeoutMs : kBusyTimeoutMs) {
  statements_.resize(29);
  register_geometry_functions(db_.handle());
  db_.execute("PRAGMA synchronous = FULL");  // Before an upgrade commits too.
  check_layout();
  // The slot pages are read whole at every open: mapped, SQLite hands them
  // out from the page cache without copying each through a read().
  db_.execute("PRAGMA mmap_size = 17179869184");
  // A long edit (a script, an import) changes more pages than SQLite's
  // default cache of 2 MB holds: they spilled to the WAL, to be written
  // there again at every later change, and the statement journals of the
  // R-tree triggers went to temporary files. A script of 10^6 edits on 10^5
  // points took 54 s so, 31 s with these (docs/sessions.md). The cache takes
  // memory only for the pages an edit uses.
  db_.execute("PRAGMA cache_size = -262144; PRAGMA temp_store = MEMORY");
}

void Site::log_ahead() {
  Statement mode = db_.prepare("PRAGMA journal_mode = WAL");
  if (!mode.step() || mode.text(0) != "wal")
    throw SiteError(SiteError::Kind::bad_file, name() + ": cannot switch the site to SQLite's write-ahead log");
}

void Site::check_layout() {
  auto pragma = [&](const char* sql) {
    Statement s = db_.prepare(sql);
    s.step();
    return s.integer(0);
  };
  const std::int64_t application = pragma("PRAGMA application_id");
  if (application != kApplicationIdGpkg) {
    char hex[16];
    std::snprintf(hex, sizeof hex, "0x%08X", static_cast<unsigned>(application));
    throw SiteError(SiteError::Kind::bad_file, name() + ": not a GeoPackage (application_id is " + hex + ")");
  }
  if (pragma("SELECT count(*) FROM sqlite_master WHERE type = 'table' AND name = 'tin_layout'") == 0)
    throw SiteError(SiteError::Kind::bad_file, name() + ": not a tin site (no tin_layout table)");
  std::int64_t layout = pragma("SELECT layout_version FROM tin_layout");
  opened_layout_ = layout;
  if (layout == 1) {
    upgrade_from_layout_1();
    layout = pragma("SELECT layout_version FROM tin_layout");
  }
  if (layout != kLayoutVersion)
    throw SiteError(SiteError::Kind::bad_file, name() + ": site layout version " + std::to_string(layout) +
                                                   " is not this tin's (" + std::to_string(kLayoutVersion) +
                                                   "): refusing to read it");
  Statement srs = db_.prepare("SELECT srs_id FROM gpkg_geometry_columns WHERE table_name = 'points'");
  if (!srs.step()) throw SiteError(SiteError::Kind::bad_file, name() + ": not a tin site (no points layer)");
  srs_id_ = static_cast<std::int32_t>(srs.integer(0));
}

void Site::upgrade_from_layout_1() {
  // The copy first, of a consistent snapshot (VACUUM INTO reads one), so
  // that nothing of the old file can be lost whatever happens next; then the
  // new tables and the layout number in one transaction.
  const std::filesystem::path backup = upgrade_backup(name());
  if (std::filesystem::exists(backup))
    throw SiteError(SiteError::Kind::bad_file, name() + ": cannot upgrade the site from layout 1: the backup " +
                                                   backup.string() + " exists already");
  db_.execute("VACUUM INTO " + quoted(backup.string()));
  db_.execute("BEGIN IMMEDIATE");
  try {
    Statement s = db_.prepare("SELECT layout_version FROM tin_layout");
    s.step();
    if (s.integer(0) == 1) {  // Not upgraded by another process meanwhile.
      db_.execute(kSlotSchema);
      db_.execute("UPDATE tin_layout SET layout_version = " + std::to_string(kLayoutVersion));
    }
    db_.execute("COMMIT");
  } catch (...) {
    rollback();
    throw;
  }
}

Statement& Site::cached(int slot, const char* sql) {
  if (!statements_[slot]) statements_[slot].emplace(db_.prepare(sql));
  return *statements_[slot];
}

void Site::begin_edit() { db_.execute("BEGIN IMMEDIATE"); }
void Site::begin_read() {
  db_.execute("BEGIN");
  // A deferred transaction takes its snapshot at the first read.
  state();
}
void Site::commit() { db_.execute("COMMIT"); }
void Site::rollback() { sqlite3_exec(db_.handle(), "ROLLBACK", nullptr, nullptr, nullptr); }

SiteState Site::state() {
  Statement& s = cached(0, "SELECT current_version, newest_version, generation FROM tin_state");
  if (!s.step()) throw SiteError(SiteError::Kind::bad_file, name() + ": not a tin site (tin_state is empty)");
  SiteState state{static_cast<std::uint64_t>(s.integer(0)), static_cast<std::uint64_t>(s.integer(1)),
                  static_cast<std::uint64_t>(s.integer(2))};
  s.reset();
  return state;
}

void Site::set_state(const SiteState& state) {
  cached(1, "UPDATE tin_state SET current_version = ?, newest_version = ?, generation = ?")
      .bind(1, std::int64_t(state.current))
      .bind(2, std::int64_t(state.newest))
      .bind(3, std::int64_t(state.generation))
      .run();
}

std::string Site::frame_text() {
  Statement s = db_.prepare("SELECT frame FROM tin_frame");
  if (!s.step()) throw SiteError(SiteError::Kind::bad_file, name() + ": not a tin site (tin_frame is empty)");
  return s.text(0);
}

SiteCrs Site::crs() {
  Statement s = db_.prepare("SELECT srs_id, srs_name, definition FROM gpkg_spatial_ref_sys WHERE srs_id = ?");
  s.bind(1, std::int64_t(srs_id_));
  SiteCrs crs;
  crs.srs_id = srs_id_;
  if (s.step()) crs.name = s.text(1), crs.wkt = s.text(2);
  return crs;
}

std::size_t Site::point_count() {
  Statement s = db_.prepare("SELECT count(*) FROM points");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

std::size_t Site::largest_point_fid() {
  Statement s = db_.prepare("SELECT coalesce(max(fid), 0) FROM points");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

std::size_t Site::triangle_count() {
  Statement s = db_.prepare("SELECT count(*) FROM triangles");
  s.step();
  return static_cast<std::size_t>(s.integer(0));
}

void Site::read_points(const std::function<void(std::int64_t, const std::string&, const PointState&)>& each) {
  Statement s = db_.prepare("SELECT fid, point_id, geom, elevation, description, work_x, work_y FROM points");
  while (s.step()) each(s.integer(0), s.text(1), point_state_of_row(s, 2, s.integer(0)));
}

PointState Site::point_state_of_row(Statement& s, int geom, std::int64_t fid) {
  const std::optional<Point3> xyz = read_point_blob(s.blob(geom));
  if (!xyz) {
    s.reset();
    throw SiteError(SiteError::Kind::bad_file,
                    name() + ": the file is corrupt (point fid " + std::to_string(fid) + " has no PointZ geometry)");
  }
  return {xyz->x, xyz->y, s.real(geom + 1), s.real(geom + 3), s.real(geom + 4), s.text(geom + 2)};
}

void Site::read_point_ids(const std::function<void(std::int64_t, std::string_view)>& each) {
  Statement s = db_.prepare("SELECT fid, point_id FROM points");
  while (s.step()) each(s.integer(0), s.text(1));
}

std::optional<std::int64_t> Site::fid_of(const std::string& id) {
  Statement& s = cached(14, "SELECT fid FROM points WHERE point_id = ?");
  s.bind(1, std::string_view(id));
  std::optional<std::int64_t> fid;
  if (s.step()) fid = s.integer(0);
  s.reset();
  return fid;
}

std::optional<std::pair<std::string, PointState>> Site::point_of_fid(std::int64_t fid) {
  Statement& s = cached(15, "SELECT point_id, geom, elevation, description, work_x, work_y FROM points WHERE fid = ?");
  s.bind(1, fid);
  std::optional<std::pair<std::string, PointState>> out;
  if (s.step()) out.emplace(s.text(0), point_state_of_row(s, 1, fid));
  s.reset();
  return out;
}

void Site::points_of_fids(std::span<const std::int64_t> fids,
                          const std::function<void(std::int64_t fid, PointState&& point)>& each) {
  constexpr std::size_t kFidsAStatement = 64;
  static const std::string select = "SELECT fid, geom, elevation, description, work_x, work_y FROM points WHERE fid IN ";
  static const std::string many = select + placeholder_rows(int(kFidsAStatement), 1);
  static const std::string one = select + placeholder_rows(1, 1);
  auto read_rows = [&](Statement& s) {
    while (s.step()) {
      const std::int64_t fid = s.integer(0);
      each(fid, point_state_of_row(s, 1, fid));
    }
    s.reset();
  };
  std::size_t done = 0;
  for (; done + kFidsAStatement <= fids.size(); done += kFidsAStatement) {
    Statement& s = cached(27, many.c_str());
    for (std::size_t k = 0; k < kFidsAStatement; ++k) s.bind(int(k + 1), fids[done + k]);
    read_rows(s);
  }
  for (; done < fids.size(); ++done) {
    Statement& s = cached(28, one.c_str());
    s.bind(1, fids[done]);
    read_rows(s);
  }
}

std::optional<SlotCounts> Site::slot_counts() {
  Statement& s = cached(16, "SELECT vertex_slots, triangle_slots FROM tin_slot_counts");
  std::optional<SlotCounts> counts;
  if (s.step()) counts = SlotCounts{std::uint64_t(s.integer(0)), std::uint64_t(s.integer(1))};
  s.reset();
  return counts;
}

void Site::set_slot_counts(const SlotCounts& counts) {
  cached(17, "DELETE FROM tin_slot_counts").run();
  cached(18, "INSERT INTO tin_slot_counts VALUES(?, ?)")
      .bind(1, std::int64_t(counts.vertex_slots))
      .bind(2, std::int64_t(counts.triangle_slots))
      .run();
}

void Site::read_slot_pages(SlotKind kind,
                           const std::function<void(std::uint32_t, std::span<const std::uint8_t>)>& each) {
  Statement& s = cached(19, "SELECT id, data FROM tin_slots WHERE id >= ? AND id < ? ORDER BY id");
  s.bind(1, slot_page_id(kind, 0)).bind(2, slot_page_id(kind, 0) + (std::int64_t(1) << 32));
  try {
    while (s.step()) each(static_cast<std::uint32_t>(s.integer(0) & 0xFFFFFFFF), s.blob(1));
  } catch (...) {
    s.reset();
    throw;
  }
  s.reset();
}

void Site::delete_slot_pages() { cached(21, "DELETE FROM tin_slots").run(); }

void Site::write_slot_page(SlotKind kind, std::uint32_t page, std::span<const std::uint8_t> data) {
  cached(20, "INSERT OR REPLACE INTO tin_slots VALUES(?, ?)").bind(1, slot_page_id(kind, page)).bind_blob(2, data).run();
}

std::int64_t Site::insert_points(std::span<const PointRow> rows) {
  // The fids are given, not left to AUTOINCREMENT, so that many rows can go
  // in one statement and each still know its fid: the next is past every
  // fid the layer ever had, as AUTOINCREMENT's is.
  Statement& next = cached(23,
                           "SELECT max(coalesce((SELECT seq FROM sqlite_sequence WHERE name = 'points'), 0), "
                           "coalesce((SELECT max(fid) FROM points), 0)) + 1");
  next.step();
  const std::int64_t first = next.integer(0);
  next.reset();
  constexpr std::size_t kRowsAStatement = 32;
  constexpr int kColumns = 7;
  static const std::string insert = "INSERT INTO points(fid, geom, point_id, elevation, description, work_x, work_y) VALUES";
  static const std::string many = insert + placeholder_rows(kColumns, kRowsAStatement);
  static const std::string one = insert + placeholder_rows(kColumns, 1);
  run_rows(cached(24, many.c_str()), kRowsAStatement, cached(2, one.c_str()), kColumns, rows.size(),
           [&](Statement& s, int at, std::size_t k) {
             const PointState& p = *rows[k].point;
             s.bind(at, first + std::int64_t(k))
                 .bind_blob(at + 1, point_blob({p.x, p.y, p.z}, srs_id_))
                 .bind(at + 2, rows[k].id)
                 .bind(at + 3, p.z)
                 .bind(at + 4, std::string_view(p.description))
                 .bind(at + 5, p.work_x)
                 .bind(at + 6, p.work_y);
           });
  return first;
}

void Site::update_point(std::int64_t fid, const PointState& p) {
  cached(3, "UPDATE points SET geom = ?, elevation = ?, description = ?, work_x = ?, work_y = ? WHERE fid = ?")
      .bind_blob(1, point_blob({p.x, p.y, p.z}, srs_id_))
      .bind(2, p.z)
      .bind(3, std::string_view(p.description))
      .bind(4, p.work_x)
      .bind(5, p.work_y)
      .bind(6, fid)
      .run();
}

void Site::delete_points(std::span<const std::int64_t> fids) {
  constexpr std::size_t kRowsAStatement = 64;
  static const std::string many = "DELETE FROM points WHERE fid IN " + placeholder_rows(int(kRowsAStatement), 1);
  run_rows(cached(25, many.c_str()), kRowsAStatement, cached(4, "DELETE FROM points WHERE fid = ?"), 1, fids.size(),
           [&](Statement& s, int at, std::size_t k) { s.bind(at, fids[k]); });
}

void Site::insert_triangles(std::span<const TriangleRow> rows) {
  constexpr std::size_t kRowsAStatement = 64;
  constexpr int kColumns = 4;
  static const std::string many = "INSERT INTO triangles(geom, a, b, c) VALUES" + placeholder_rows(kColumns, kRowsAStatement);
  run_rows(cached(22, many.c_str()), kRowsAStatement, cached(5, "INSERT INTO triangles(geom, a, b, c) VALUES(?, ?, ?, ?)"),
           kColumns, rows.size(), [&](Statement& s, int at, std::size_t k) {
             s.bind_blob(at, triangle_blob(rows[k].corners, srs_id_))
                 .bind(at + 1, rows[k].fids[0])
                 .bind(at + 2, rows[k].fids[1])
                 .bind(at + 3, rows[k].fids[2]);
           });
}

void Site::delete_triangle(std::array<std::int64_t, 3> fids) {
  cached(6, "DELETE FROM triangles WHERE a = ? AND b = ? AND c = ?")
      .bind(1, fids[0])
      .bind(2, fids[1])
      .bind(3, fids[2])
      .run();
}

void Site::delete_all_triangles() {
  db_.execute("DROP INDEX IF EXISTS triangles_corners; DELETE FROM triangles");
}

void Site::index_triangle_corners() {
  db_.execute("CREATE UNIQUE INDEX IF NOT EXISTS triangles_corners ON triangles(a, b, c)");
}

void Site::append_version(const VersionRecord& r, std::span<const PointChangeView> changes) {
  Statement& history = cached(7, "INSERT INTO tin_history VALUES(?, ?, ?, ?, ?, ?, ?, ?)");
  history.bind(1, std::int64_t(r.version))
      .bind(2, std::string_view(r.time))
      .bind(3, std::string_view(r.command))
      .bind(4, std::string_view(r.kind));
  if (r.target)
    history.bind(5, std::int64_t(*r.target));
  else
    history.bind_null(5);
  history.bind(6, std::int64_t(r.added)).bind(7, std::int64_t(r.removed)).bind(8, std::int64_t(r.moved)).run();
  constexpr std::size_t kRowsAStatement = 32;
  constexpr int kColumns = 15;
  static const std::string many = "INSERT INTO tin_changes VALUES" + placeholder_rows(kColumns, kRowsAStatement);
  static const std::string one = "INSERT INTO tin_changes VALUES" + placeholder_rows(kColumns, 1);
  run_rows(cached(26, many.c_str()), kRowsAStatement, cached(8, one.c_str()), kColumns, changes.size(),
           [&](Statement& s, int at, std::size_t k) {
             s.bind(at, std::int64_t(r.version)).bind(at + 1, std::int64_t(k)).bind(at + 2, changes[k].id);
             bind_state(s, at + 3, changes[k].before);
             bind_state(s, at + 9, changes[k].after);
           });
}

std::vector<VersionRecord> Site::versions() {
  Statement s = db_.prepare("SELECT * FROM tin_history ORDER BY version");
  std::vector<VersionRecord> out;
  while (s.step()) out.push_back(read_record(s));
  return out;
}

std::optional<VersionRecord> Site::version(std::uint64_t v) {
  Statement& s = cached(9, "SELECT * FROM tin_history WHERE version = ?");
  s.bind(1, std::int64_t(v));
  std::optional<VersionRecord> out;
  if (s.step()) out = read_record(s);
  s.reset();
  return out;
}

std::vector<PointChange> Site::changes_of(std::uint64_t version) {
  Statement& s = cached(10, "SELECT * FROM tin_changes WHERE version = ? ORDER BY seq");
  s.bind(1, std::int64_t(version));
  std::vector<PointChange> out;
  while (s.step()) out.push_back({s.text(2), read_state(s, 3), read_state(s, 9)});
  s.reset();
  return out;
}

void Site::delete_versions_after(std::uint64_t version) {
  cached(11, "DELETE FROM tin_history WHERE version > ?").bind(1, std::int64_t(version)).run();
  cached(12, "DELETE FROM tin_changes WHERE version > ?").bind(1, std::int64_t(version)).run();
}

void Site::index_layers() {
  for (const std::string t : {"points", "triangles"}) index_layer(t);
}

void Site::index_layer(const std::string& t) {
  // The rows the triggers would index, each blob's envelope read once (the
  // four ST_ functions would read it four times); a blob without one could
  // not be indexed by the triggers either.
  std::vector<RtreeBox> boxes;
  Statement read = db_.prepare("SELECT fid, geom FROM " + t + " WHERE geom NOT NULL");
  while (read.step()) {
    const std::span<const std::uint8_t> blob = read.blob(1);
    if (blob_is_empty(blob)) continue;
    if (const std::optional<std::array<double, 4>> e = blob_envelope(blob))
      boxes.push_back({read.integer(0), (*e)[0], (*e)[1], (*e)[2], (*e)[3]});
  }
  bulk_load_rtree(db_, "rtree_" + t + "_geom", std::move(boxes));
  db_.execute(rtree_triggers_sql(t));
}

bool Site::unindex_layer(const std::string& t) {
  const std::string r = "rtree_" + t + "_geom";
  {
    // A site may have no R-tree on the layer (one made before the index
    // was, or whose index a GIS dropped): it is left so.
    Statement exists = db_.prepare("SELECT 1 FROM sqlite_master WHERE type = 'table' AND name = ?");
    exists.bind(1, std::string_view(r));
    if (!exists.step()) return false;
  }
  // Dropped and made anew rather than emptied: a DELETE of every row of an
  // R-tree rebalances it row by row.
  std::string sql;
  for (const char* trigger : {"_insert", "_update1", "_update2", "_update3", "_update4", "_delete"})
    sql += "DROP TRIGGER IF EXISTS " + r + trigger + ";";
  db_.execute(sql + "DROP TABLE " + r + ";" + rtree_table_sql(t));
  return true;
}

void Site::touch_contents() {
  cached(13, "UPDATE gpkg_contents SET last_change = strftime('%Y-%m-%dT%H:%M:%fZ','now')").run();
}

}  // namespace tin::session
