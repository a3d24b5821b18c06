// tin-bench-session: survey sessions through the library. For each size, a
// site of uniform random points: the time to create it, a cold open (read
// the points, batch build, triangle list) against a fresh batch build of the
// same points, and the time per edit (add, remove, move, undo), each one
// SQLite transaction on an open session. The whole command, process start
// included, is bench_session.py's.
//
// usage: tin-bench-session [N...]   (default 10000 100000)
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tin/triangulation.hpp"
#include "tin_session/session.hpp"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::size_t> sizes;
  for (int i = 1; i < argc; ++i) sizes.push_back(std::stoul(argv[i]));
  if (sizes.empty()) sizes = {10000, 100000};
  std::printf("%9s %9s %8s %8s %8s %8s %9s %9s %9s %8s %8s %8s %8s\n", "points", "create_s", "read_s", "build_s", "mirror_s",
              "open_s", "fresh_s", "journal_s", "tri_rd_s", "add_ms", "remove_ms", "move_ms", "undo_ms");
  for (std::size_t n : sizes) {
    std::mt19937_64 random(n);
    std::uniform_real_distribution<double> coordinate(0.0, 1000.0);
    tin::io::PointTable table;
    for (std::size_t i = 0; i < n; ++i) {
      table.x.push_back(coordinate(random)), table.y.push_back(coordinate(random)), table.z.push_back(coordinate(random) / 10);
      table.id.push_back(std::to_string(i + 1));
      table.source_line.push_back(i + 1);
    }
    const std::filesystem::path site = std::filesystem::temp_directory_path() / ("tin_bench_session_" + std::to_string(n) + ".gpkg");
    std::filesystem::remove(site);
    auto start = Clock::now();
    tin::session::Session::create(site, {&table, "points", std::nullopt, "create"});
    const double create_s = seconds_since(start);

    auto owned = std::make_unique<tin::session::Session>(site);
    tin::session::Session& session = *owned;
    start = Clock::now();
    session.add({"first", 500.5, 500.25, 1, std::nullopt}, "add");  // Opens cold, then the edit.
    const double open_s = seconds_since(start);
    const auto timing = session.load_timing();

    // What opening from the stored triangles instead would read at least:
    // the corners of every triangle row (the core has no constructor from
    // a stored mesh; docs/sessions.md).
    start = Clock::now();
    std::size_t corner_sum = 0;
    {
      tin::session::Site stored(site);
      stored.begin_read();
      tin::session::Statement rows = stored.database().prepare("SELECT a, b, c FROM triangles");
      while (rows.step()) corner_sum += static_cast<std::size_t>(rows.integer(0) + rows.integer(1) + rows.integer(2));
      stored.rollback();
    }
    const double triangles_s = seconds_since(start);

    std::vector<tin::Point2> xy(n);
    for (std::size_t i = 0; i < n; ++i) xy[i] = {table.x[i], table.y[i]};
    start = Clock::now();
    tin::Triangulation fresh({.locate = tin::LocateMethod::walk, .record_changes = false, .max_versions = 0});
    fresh.insert_batch(xy, table.z);
    const double fresh_s = seconds_since(start);
    // The same build with EditableTin's options (journal and change records
    // on), to split the cold open's build: the core's bookkeeping, or the
    // editor's key map.
    start = Clock::now();
    tin::Triangulation journaled({.locate = tin::LocateMethod::walk});
    journaled.insert_batch(xy, table.z);
    const double journaled_s = seconds_since(start);

    const int edits = 100;
    auto per_edit_ms = [&](auto&& edit) {
      const auto begin = Clock::now();
      for (int k = 0; k < edits; ++k) edit(k);
      return seconds_since(begin) * 1000 / edits;
    };
    const double add_ms = per_edit_ms([&](int k) {
      session.add({"new" + std::to_string(k), coordinate(random), coordinate(random), 5, std::nullopt}, "add");
    });
    const double remove_ms = per_edit_ms([&](int k) { session.remove(std::to_string(k + 1), "remove"); });
    const double move_ms = per_edit_ms([&](int k) {
      session.move({std::to_string(k + 1001), coordinate(random), coordinate(random), 7, std::nullopt}, "move");
    });
    const double undo_ms = per_edit_ms([&](int) { session.undo(1); });
    std::printf("%9zu %9.2f %8.3f %8.3f %8.3f %8.3f %9.3f %9.3f %9.3f %8.2f %8.2f %8.2f %8.2f\n", n, create_s,
                timing.read_s, timing.build_s, timing.mirror_s, open_s, fresh_s, journaled_s, triangles_s, add_ms, remove_ms, move_ms, undo_ms);
    std::fflush(stdout);
    owned.reset();
    std::filesystem::remove(site);
    if (corner_sum == 0) std::printf("(no triangles read)\n");
  }
  return 0;
}
