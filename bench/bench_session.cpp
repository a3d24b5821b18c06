// tin-bench-session: survey sessions through the library. For each size, a
// site of uniform random points: the time to create it; a cold open from the
// stored slots (reading the pages, opening the TIN from them) against a cold
// open that rebuilds the TIN from the points (a site whose slots are not
// stored, as an upgraded one) and a plain batch build of the same points;
// and the time per edit (add, remove, move, undo), each one SQLite
// transaction on an open session. The whole command, process start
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
  std::printf("%9s %9s %9s %8s %8s %10s %9s %8s %9s %8s %8s\n", "points", "create_s", "slots_s", "read_s", "open_s",
              "rebuild_s", "fresh_s", "add_ms", "remove_ms", "move_ms", "undo_ms");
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

    // A cold open: a look (a diff of the current version with itself) on a
    // session nothing has read yet.
    auto cold_open = [&] {
      tin::session::Session cold(site);
      const std::uint64_t v = cold.state().current;
      const auto begin = Clock::now();
      cold.diff(v, v);
      return std::pair(seconds_since(begin), cold.load_timing());
    };
    const auto [slots_s, timing] = cold_open();

    auto owned = std::make_unique<tin::session::Session>(site);
    tin::session::Session& session = *owned;
    std::vector<tin::Point2> xy(n);
    for (std::size_t i = 0; i < n; ++i) xy[i] = {table.x[i], table.y[i]};
    start = Clock::now();
    tin::Triangulation fresh({.locate = tin::LocateMethod::walk, .record_changes = false, .max_versions = 0});
    fresh.insert_batch(xy, table.z);
    const double fresh_s = seconds_since(start);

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
    owned.reset();
    // The same site without its stored slots: the cold open rebuilds.
    {
      tin::session::Site stored(site);
      stored.begin_edit();
      stored.database().execute("DELETE FROM tin_slot_counts");
      stored.commit();
    }
    const double rebuild_s = cold_open().first;
    std::printf("%9zu %9.2f %9.3f %8.3f %8.3f %10.3f %9.3f %8.2f %9.2f %8.2f %8.2f\n", n, create_s, slots_s,
                timing.read_s, timing.build_s, rebuild_s, fresh_s, add_ms, remove_ms, move_ms, undo_ms);
    std::fflush(stdout);
    std::filesystem::remove(site);
  }
  return 0;
}
