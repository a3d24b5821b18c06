// A survey editing session: the site file (site.hpp) and, in memory, the
// keyed TIN of its current version (tin_editing's EditableTin), kept in step.
//
// Every changing call is one SQLite transaction under the site's write lock:
// it reads the site (when another process changed it since, or on the first
// call), applies the edit to the TIN incrementally, and writes only what
// changed: the points touched, the triangles the edit destroyed and created
// (MeshMirror's change log, named by their corners' point fids, so no
// mapping has to survive a rebuild), the history row and its point changes.
// A failed call rolls back: the site and the session are as before it.
//
// Versions form one line, as in EditableTin: version 0 is the site as
// created; each edit adds the next one; undo, redo and restore move the
// current version along the line (applying the stored point changes
// backwards or forwards, incrementally); an edit made after an undo drops
// the versions after the current one. disable/enable V switch one version's
// changes off or on as a new version.
//
// Coordinates: the caller's x, y, z (longitude and latitude for a
// geographic site); the site's frame maps x, y to the TIN's plane.
//
// Errors: SiteError (site.hpp), and for edits Kind::bad_edit with what():
//   PATH: id 'ID' is in the site already                       (add)
//   PATH: unknown id 'ID'                                      (remove, move)
//   PATH: the point is already in the TIN as id 'OTHER' in 'TEXT'
//   PATH: id 'ID' is not a valid point id (empty, or with a blank or '#')
//   SCRIPT:LINE: REASON                                        (apply: edit_script.hpp's reasons)
//   POINTS:LINE: id 'ID' is in the site already (use --update to move it)   (import)
//   POINTS:LINE: id 'ID' is given twice (first at line N)      (create, import)
//   POINTS: has no point ids; ids are numbered from N          (never: numbered silently)
//   PATH: cannot undo 3 versions, only 2 to undo               (likewise redo)
//   PATH: no version V (versions 0 to N)
//   PATH: version V is disabled already / is not disabled
//   PATH: cannot disable version V: point 'ID' was changed by a later version
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "tin_editing/editable_tin.hpp"
#include "tin_io/geographic_frame.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/point_table.hpp"
#include "tin_session/site.hpp"

namespace tin::session {

struct SurveyPoint {
  std::string id;
  double x = 0, y = 0, z = 0;
  std::optional<std::string> description;  // move: empty keeps the old one.
};

// What a changing call did.
struct EditSummary {
  std::uint64_t version = 0;  // The current version afterwards.
  std::uint64_t added = 0, removed = 0, moved = 0;  // Points, net.
  std::uint64_t triangles_removed = 0, triangles_added = 0;
  std::vector<std::string> warnings;  // create: duplicates ignored.
};

struct VersionDiff {
  std::vector<std::string> added, removed, moved;  // Point ids, sorted.
  std::uint64_t triangles_removed = 0, triangles_added = 0;
};

struct SiteInfo {
  std::uint64_t points = 0, triangles = 0;
  std::uint64_t current = 0, newest = 0;
  std::string frame;  // CoordinateFrame::description().
  SiteCrs crs;
  std::int64_t layout_version = kLayoutVersion;
};

// How a site is made.
struct CreateRequest {
  const io::PointTable* points = nullptr;  // Optional first points (ids numbered 1.. when the table has none).
  std::string points_name;                 // For messages.
  std::optional<io::FrameRequest> frame;   // Fit a frame to the points (needs points).
  std::string command;                     // For the history.
};

class Session {
 public:
  static EditSummary create(const std::filesystem::path& path, const CreateRequest& request);
  // Opens the site; reads nothing yet (the first call does, in its transaction).
  explicit Session(const std::filesystem::path& path, bool wait_for_lock = false);
  ~Session();

  // --- Edits: one version each --------------------------------------------
  EditSummary add(const SurveyPoint& point, const std::string& command);
  EditSummary remove(const std::string& id, const std::string& command);
  EditSummary move(const SurveyPoint& point, const std::string& command);
  EditSummary apply(std::string_view script, const std::string& script_name, const std::string& command);
  EditSummary import(const io::PointTable& points, const std::string& points_name, bool update,
                     const std::string& command);
  EditSummary disable(std::uint64_t version, const std::string& command);
  EditSummary enable(std::uint64_t version, const std::string& command);

  // --- Moving along the versions (no new version) --------------------------
  EditSummary undo(std::uint64_t steps);
  EditSummary redo(std::uint64_t steps);
  EditSummary restore(std::uint64_t version);

  // --- Looking (read transactions) -----------------------------------------
  std::vector<VersionRecord> log();
  SiteState state();
  VersionDiff diff(std::uint64_t from, std::uint64_t to);
  // The TIN of a version (default: the current one) in the user's
  // coordinates: vertices in point-id order, then every triangle.
  io::Mesh mesh(std::optional<std::uint64_t> version = std::nullopt);
  SiteInfo info();
  // Where the last cold open (the first call, or one after another process's
  // edit) spent its time: reading the stored slots (or, on a site without
  // them, the points), and opening the TIN from them (or the batch build).
  struct LoadTiming {
    double read_s = 0, build_s = 0;
  };
  LoadTiming load_timing() const { return load_timing_; }

  // The layout the site had when opened, when it was older and upgraded.
  std::optional<std::int64_t> upgraded_layout() const {
    if (site_.opened_layout() == kLayoutVersion) return std::nullopt;
    return site_.opened_layout();
  }

  // The live point ids of the current version with their points, sorted by id.
  std::vector<std::pair<std::string, PointState>> points();

 private:
  struct Memory;
  struct Edit;
  EditSummary run_edit(Edit& edit);
  void load(bool journal);
  void ensure_loaded(bool journal = false);
  void move_to(std::uint64_t target, Edit& edit);
  void store_slots();
  void insert_triangles(std::span<const std::array<VertexId, 3>> triangles);

  std::filesystem::path path_;
  Site site_;
  std::unique_ptr<Memory> memory_;
  LoadTiming load_timing_;
};

}  // namespace tin::session
