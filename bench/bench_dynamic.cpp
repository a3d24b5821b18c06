// tin-bench-dynamic: deletion, the steady state, the paper's pathological
// sequence and restore(), against CGAL's Delaunay_triangulation_2 (plain and
// with Triangulation_hierarchy_2) on the same sequences in the same run.
//
//   tin-bench-dynamic [--quick] [--deletion | --steady | --steady-walk | --pathological] [--reps R] [--json PATH] [--write-steady-script DIR]
//
// 1. deletion: remove 10% of n points (random vertices) from a built TIN, on
//    uniform points and on an integer grid (cocircular everywhere), at 10^5
//    and 10^6 (--quick: 10^5 only); --deletion runs this part alone.
// 2. steady state: n live points, then m operations alternating a removal of
//    a random live point and the insertion of a new uniform point, with
//    restore() (4.); --steady runs this part alone, --steady-walk only its
//    rows of CGAL's hierarchy and of the walk (bench_replay.py's peers).
// 3. pathological (Section 3): insert and delete the same point N times next
//    to a probe; the probe's DAG depth with and without reorganization, and
//    with the DAG reverted (the default), against CGAL's hierarchy;
//    --pathological runs this part alone.
// 4. restore: undo the last k versions of the steady state, against
//    rebuilding that version from scratch.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_hierarchy_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <ctime>
#include <fstream>
#include <memory>
#include <type_traits>
#include <random>
#include <string>
#include <tuple>
#include <vector>

#include "grid_points.hpp"
#include "tin/triangulation.hpp"
#include "tin_editing/editable_tin.hpp"

namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalDelaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using HierarchyVb = CGAL::Triangulation_hierarchy_vertex_base_2<CGAL::Triangulation_vertex_base_2<Kernel>>;
using HierarchyTds = CGAL::Triangulation_data_structure_2<HierarchyVb>;
using CgalHierarchy = CGAL::Triangulation_hierarchy_2<CGAL::Delaunay_triangulation_2<Kernel, HierarchyTds>>;
using InfoVb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
using CgalIndexed = CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<InfoVb>>;

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

double uniform01(std::mt19937_64& random) { return double(random() >> 11) * 0x1.0p-53; }
std::vector<tin::Point2> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::vector<tin::Point2> points(n);
  for (auto& p : points) p = {uniform01(random), uniform01(random)};
  return points;
}

struct Row {
  std::string experiment, contender;
  double ns_per_op;
  std::string note;
};
std::vector<Row> rows;

// Every timed loop runs `reps` times on fresh structures and reports its best
// run: on a shared machine the best run is the one least disturbed.
int reps = 1;
template <class Run>
double best_of(Run&& run) {
  double best = run();
  for (int r = 1; r < reps; ++r) best = std::min(best, run());
  return best;
}

void report(const std::string& experiment, const std::string& contender, double ns, const std::string& note = "") {
  rows.push_back({experiment, contender, ns, note});
  std::printf("%-14s %-38s %10.0f ns/op  %s\n", experiment.c_str(), contender.c_str(), ns, note.c_str());
  std::fflush(stdout);
}

tin::Options ours(tin::LocateMethod locate, bool journal, bool reorganize = true) {
  tin::Options options;
  options.locate = locate;
  options.record_changes = false;
  options.max_versions = journal ? 100000 : 0;
  options.reorganize = reorganize;
  return options;
}

// The CPU time this thread has run: unlike the wall clock, it leaves out the
// time other processes held the core (the machine is shared).
double thread_seconds() {
  timespec now{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
  return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
}

// 1. Remove 10% of the points, in a random order of vertices. The contenders
// take turns, one run each per round, so that all of them meet the same load;
// each reports its best run by the wall clock, and the note gives the best
// by this thread's CPU time too.
void deletion(const std::vector<tin::Point2>& points, const std::string& set) {
  const std::size_t n = points.size();
  std::mt19937_64 random(2);
  std::vector<std::size_t> victims(n / 10);
  for (auto& v : victims) v = random() % n;
  std::sort(victims.begin(), victims.end());
  victims.erase(std::unique(victims.begin(), victims.end()), victims.end());
  std::shuffle(victims.begin(), victims.end(), random);
  const std::string name = "delete 10% of " + std::to_string(n) + " " + set;
  struct Best {
    double wall_ns = 1e300, cpu_ns = 1e300;
    void add(Clock::time_point start, double cpu_start, std::size_t ops) {
      wall_ns = std::min(wall_ns, seconds_since(start) * 1e9 / double(ops));
      cpu_ns = std::min(cpu_ns, (thread_seconds() - cpu_start) * 1e9 / double(ops));
    }
  };
  auto run_cgal = [&](Best& best) {
    CgalIndexed dt;
    std::vector<std::pair<Kernel::Point_2, std::size_t>> indexed;
    for (std::size_t i = 0; i < n; ++i) indexed.push_back({{points[i].x, points[i].y}, i});
    dt.insert(indexed.begin(), indexed.end());
    std::vector<CgalIndexed::Vertex_handle> handles(n);
    for (auto v : dt.finite_vertex_handles()) handles[v->info()] = v;
    const auto start = Clock::now();
    const double cpu_start = thread_seconds();
    for (std::size_t v : victims) dt.remove(handles[v]);
    best.add(start, cpu_start, victims.size());
  };
  // The last contender is handed the victims at once (remove_each), as an
  // editor's deletion of a selection is; the others, one at a time.
  const std::vector<std::tuple<const char*, tin::LocateMethod, tin::RemovalMethod>> contenders = {
      {"ours (walk, no DAG: in place)", tin::LocateMethod::walk, tin::RemovalMethod::automatic},
      {"ours (walk, paper's scratch D_Gamma)", tin::LocateMethod::walk, tin::RemovalMethod::star_triangulation},
      {"ours (history DAG kept up)", tin::LocateMethod::history_dag, tin::RemovalMethod::automatic},
      {"ours (in place, the victims at once: remove_each)", tin::LocateMethod::walk, tin::RemovalMethod::automatic}};
  const std::size_t at_once = contenders.size() - 1;
  auto run_ours = [&](std::size_t which, Best& best) {
    tin::Options options = ours(std::get<1>(contenders[which]), false, false);
    options.removal = std::get<2>(contenders[which]);
    tin::Triangulation t(options);
    const tin::BatchResult batch = t.insert_batch(points, {}, tin::InsertionOrder::spatial);
    std::vector<tin::VertexId> handles;
    const auto start = Clock::now();
    const double cpu_start = thread_seconds();
    if (which == at_once) {
      // The handles are gathered inside the timed part, as CGAL's loop and
      // the others look theirs up there.
      handles.reserve(victims.size());
      for (std::size_t v : victims) handles.push_back(batch.vertex_of_input[v]);
      t.remove_each(handles);
    } else {
      for (std::size_t v : victims) t.remove(batch.vertex_of_input[v]);
    }
    best.add(start, cpu_start, victims.size());
  };
  Best cgal;
  std::vector<Best> mine(contenders.size());
  for (int r = 0; r < reps; ++r) {
    run_cgal(cgal);
    for (std::size_t c = 0; c < contenders.size(); ++c) run_ours(c, mine[c]);
  }
  char note[128];
  std::snprintf(note, sizeof note, "CPU time %.0f ns/op", cgal.cpu_ns);
  report(name, "CGAL Delaunay_triangulation_2", cgal.wall_ns, note);
  for (std::size_t c = 0; c < contenders.size(); ++c) {
    std::snprintf(note, sizeof note, "CGAL/ours = %.2f; CPU time %.0f ns/op, CGAL/ours = %.2f", cgal.wall_ns / mine[c].wall_ns,
                  mine[c].cpu_ns, cgal.cpu_ns / mine[c].cpu_ns);
    report(name, std::get<0>(contenders[c]), mine[c].wall_ns, note);
  }
}

// 2. The steady state: remove a random live point, insert a new one, m times.
// walk_only: CGAL's hierarchy and the walk's rows alone (what bench_replay.py
// compares `tin replay` with), without CGAL's plain triangulation and the DAG.
void steady_state(std::size_t n, std::size_t m, bool walk_only) {
  const auto base = uniform_points(n, 3);
  const auto arrivals = uniform_points(m / 2, 4);
  std::mt19937_64 choose(5);
  std::vector<std::size_t> picks(m / 2);
  for (auto& p : picks) p = choose();
  const std::string name = "steady " + std::to_string(n);
  auto cgal = [&](auto type, const char* label) {
    const double ns = best_of([&] {
      typename decltype(type)::type dt;
      std::vector<typename decltype(type)::type::Vertex_handle> live;
      for (const auto& p : base) live.push_back(dt.insert({p.x, p.y}));
      const auto start = Clock::now();
      for (std::size_t k = 0; k < m / 2; ++k) {
        const std::size_t i = picks[k] % live.size();
        dt.remove(live[i]);
        live[i] = dt.insert({arrivals[k].x, arrivals[k].y});
      }
      return seconds_since(start) * 1e9 / double(m);
    });
    report(name, label, ns);
    return ns;
  };
  if (!walk_only) cgal(std::type_identity<CgalDelaunay>{}, "CGAL Delaunay_triangulation_2");
  const double hierarchy_ns = cgal(std::type_identity<CgalHierarchy>{}, "CGAL Triangulation_hierarchy_2");
  for (const auto& [label, locate, journal] :
       {std::tuple{"ours (DAG + reorganization)", tin::LocateMethod::history_dag, false},
        std::tuple{"ours (DAG + reorg. + undo journal)", tin::LocateMethod::history_dag, true},
        std::tuple{"ours (walk: grid starts, ears)", tin::LocateMethod::walk, false},
        std::tuple{"ours (walk + undo journal)", tin::LocateMethod::walk, true}}) {
    if (walk_only && locate != tin::LocateMethod::walk) continue;
    std::unique_ptr<tin::Triangulation> kept;  // The last run's, for the notes and the restore.
    std::size_t max_nodes = 0;
    const double ns = best_of([&] {
      auto t = std::make_unique<tin::Triangulation>(ours(locate, journal));
      std::vector<tin::VertexId> live;
      for (const auto& p : base) live.push_back(t->insert(p).vertex);
      max_nodes = 0;
      const auto start = Clock::now();
      for (std::size_t k = 0; k < m / 2; ++k) {
        const std::size_t i = picks[k] % live.size();
        t->remove(live[i]);
        live[i] = t->insert(arrivals[k]).vertex;
        max_nodes = std::max<std::size_t>(max_nodes, t->statistics().dag_nodes);
      }
      const double run_ns = seconds_since(start) * 1e9 / double(m);
      kept = std::move(t);
      return run_ns;
    });
    tin::Triangulation& t = *kept;
    char note[160];
    std::snprintf(note, sizeof note, "hierarchy/ours = %.2f; reorganizations %llu, DAG nodes at most %.1f per live point",
                  hierarchy_ns / ns, (unsigned long long)t.statistics().reorganizations,
                  double(max_nodes) / double(n));
    report(name, label, ns, note);
    if (journal) {
      // 4. Restore 1000 versions back, against a rebuild of that version.
      const std::uint64_t target = t.version() - 1000;
      const auto restore_start = Clock::now();
      t.restore(target);
      const double restore_s = seconds_since(restore_start);
      std::vector<tin::Point2> live_points;
      for (std::uint32_t v = 0; v < t.vertex_slot_count(); ++v)
        if (t.is_live(tin::VertexId(v))) live_points.push_back(t.point(tin::VertexId(v)));
      const auto rebuild_start = Clock::now();
      tin::Triangulation rebuilt(ours(tin::LocateMethod::walk, false));
      rebuilt.insert_batch(live_points);
      const double rebuild_s = seconds_since(rebuild_start);
      char restore_note[128];
      std::snprintf(restore_note, sizeof restore_note, "1000 versions back: %.2f ms; a rebuild: %.2f ms (%.1fx)",
                    restore_s * 1e3, rebuild_s * 1e3, rebuild_s / restore_s);
      report("restore", std::string("restore(version - 1000), ") + label, restore_s * 1e9 / 1000, restore_note);
    }
  }

  // The editing layer (EditableTin, under the VTK filter and the survey
  // sessions) making the same edits by key, against the core driven as the
  // editor drives it: both start from one batch of the base (the editor's
  // load()) and record each update's changes (the editor's mirror follows
  // them), with the journal. Keys as tin replay's script names the points:
  // the base's line numbers, then a0, a1, ...
  std::vector<tin::editing::PointKey> base_keys(n), new_keys(m / 2);
  for (std::size_t i = 0; i < n; ++i) base_keys[i] = std::to_string(i + 1);
  for (std::size_t k = 0; k < m / 2; ++k) new_keys[k] = "a" + std::to_string(k);
  const double core_ns = best_of([&] {
    tin::Options options = ours(tin::LocateMethod::walk, false);
    tin::Triangulation t(options);
    std::vector<tin::VertexId> live = t.insert_batch(base).vertex_of_input;
    t.set_record_changes(true);
    t.reset_history(100000);
    const auto start = Clock::now();
    for (std::size_t k = 0; k < m / 2; ++k) {
      const std::size_t i = picks[k] % live.size();
      t.remove(live[i]);
      live[i] = t.insert(arrivals[k]).vertex;
    }
    return seconds_since(start) * 1e9 / double(m);
  });
  char core_note[96];
  std::snprintf(core_note, sizeof core_note, "hierarchy/ours = %.2f; the base one batch", hierarchy_ns / core_ns);
  report(name, "ours (walk + journal + change lists)", core_ns, core_note);
  const double editor_ns = best_of([&] {
    tin::editing::EditableTin editor({.locate = tin::LocateMethod::walk});
    // An observer, as the VTK filter's mirror is: the editor records each
    // update's changes only while one follows them.
    editor.set_update_observer([](void*, const tin::Triangulation&, bool) {}, nullptr);
    std::vector<tin::editing::KeyedPoint> keyed(n);
    for (std::size_t i = 0; i < n; ++i) keyed[i] = {base_keys[i], base[i], 0.0, i};
    editor.load(keyed);
    editor.vertex_of(base_keys[0]);  // Its key index is built at the first look-up.
    std::vector<tin::editing::PointKey> live = base_keys;
    const auto start = Clock::now();
    for (std::size_t k = 0; k < m / 2; ++k) {
      const std::size_t i = picks[k] % live.size();
      editor.remove(live[i]);
      editor.add({new_keys[k], arrivals[k], 0.0, n + k});
      live[i] = new_keys[k];
    }
    return seconds_since(start) * 1e9 / double(m);
  });
  char editor_note[96];
  std::snprintf(editor_note, sizeof editor_note, "hierarchy/ours = %.2f; %.2fx the core's edit above", hierarchy_ns / editor_ns,
                editor_ns / core_ns);
  report(name, "ours through the editor (EditableTin, keys)", editor_ns, editor_note);
}

// The steady state of steady_state(n, m) as input for `tin replay`: DIR/base.xyz
// (the n base points; replay names them by line number) and DIR/steady.txt
// (m edits alternating `remove` and `add`), coordinates in the shortest form
// that reads back exactly.
// Returns false, with a message, when DIR cannot be made or written.
bool write_steady_script(std::size_t n, std::size_t m, const std::string& directory) {
  std::error_code error;
  std::filesystem::create_directories(directory, error);
  if (error) {
    std::fprintf(stderr, "tin-bench-dynamic: %s: cannot create directory: %s\n", directory.c_str(),
                 error.message().c_str());
    return false;
  }
  const auto base = uniform_points(n, 3);
  const auto arrivals = uniform_points(m / 2, 4);
  std::mt19937_64 choose(5);
  std::vector<std::string> live;
  std::ofstream points(directory + "/base.xyz"), script(directory + "/steady.txt");
  char line[128];
  for (std::size_t i = 0; i < n; ++i) {
    std::snprintf(line, sizeof line, "%.17g %.17g 0\n", base[i].x, base[i].y);
    points << line;
    live.push_back(std::to_string(i + 1));
  }
  for (std::size_t k = 0; k < m / 2; ++k) {
    const std::size_t i = choose() % live.size();
    script << "remove " << live[i] << "\n";
    live[i] = "a" + std::to_string(k);
    std::snprintf(line, sizeof line, "add %s %.17g %.17g 0\n", live[i].c_str(), arrivals[k].x, arrivals[k].y);
    script << line;
  }
  points.close();
  script.close();
  if (!points || !script) {
    std::fprintf(stderr, "tin-bench-dynamic: %s: cannot write base.xyz and steady.txt\n", directory.c_str());
    return false;
  }
  std::printf("wrote %s/base.xyz and %s/steady.txt\n", directory.c_str(), directory.c_str());
  return true;
}

// 3. The pathological sequence: one point inserted and deleted N times,
// with a probe next to it every fifth of the way. The paper's DAG with and
// without reorganization, this project's default (the DAG reverted on each
// deletion of the point just inserted), and CGAL's hierarchy on the same
// requests.
void pathological(std::size_t n, std::size_t repeats) {
  const std::vector<tin::Point2> base = uniform_points(n, 6);
  const tin::Point2 q{0.5, 0.5}, probe{0.5000001, 0.5000001};
  double hierarchy_ns = 0.0;
  {
    CgalHierarchy dt;
    for (const tin::Point2& p : base) dt.insert({p.x, p.y});
    const auto start = Clock::now();
    for (std::size_t k = 1; k <= repeats; ++k) {
      dt.remove(dt.insert({q.x, q.y}));
      if (k % (repeats / 5) == 0) dt.remove(dt.insert({probe.x, probe.y}));
    }
    hierarchy_ns = seconds_since(start) * 1e9 / double(2 * repeats);
    report("pathological", "CGAL Triangulation_hierarchy_2", hierarchy_ns);
  }
  struct Variant {
    const char* name;
    bool reorganize, revert;
  };
  for (const Variant& variant : {Variant{"ours, the paper's DAG + reorganization", true, false},
                                 Variant{"ours, the paper's DAG, no reorganization", false, false},
                                 Variant{"ours, DAG reverted (default)", true, true}}) {
    tin::Options options = ours(tin::LocateMethod::history_dag, false, variant.reorganize);
    options.revert_dag_on_removal = variant.revert;
    tin::Triangulation t(options);
    t.insert_batch(base);
    std::string depths;
    const auto start = Clock::now();
    for (std::size_t k = 1; k <= repeats; ++k) {
      t.remove(t.insert(q).vertex);
      if (k % (repeats / 5) == 0) {
        const std::uint64_t before = t.statistics().point_moves;
        const tin::VertexId probed = t.insert(probe).vertex;
        const std::uint64_t depth = t.statistics().point_moves - before;
        t.remove(probed);
        if (!depths.empty()) depths += ' ';
        depths += std::to_string(depth);
      }
    }
    const double ns = seconds_since(start) * 1e9 / double(2 * repeats);
    char ratio[64];
    std::snprintf(ratio, sizeof ratio, "hierarchy/ours = %.2f; ", hierarchy_ns / ns);
    report("pathological", variant.name, ns, ratio + ("probe depth after each fifth: " + depths));
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false, deletion_only = false, pathological_only = false, steady_only = false, steady_walk = false;
  std::string json = "bench-dynamic.json";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--deletion") deletion_only = true;
    else if (arg == "--pathological") pathological_only = true;
    else if (arg == "--steady") steady_only = true;
    else if (arg == "--steady-walk") steady_only = steady_walk = true;
    else if (arg == "--json" && i + 1 < argc) json = argv[++i];
    else if (arg == "--reps" && i + 1 < argc) reps = std::max(1, std::atoi(argv[++i]));
    else if (arg == "--write-steady-script" && i + 1 < argc) {
      return write_steady_script(quick ? 10000 : 100000, quick ? 100000 : 1000000, argv[++i]) ? 0 : 1;
    } else {
      std::fprintf(stderr, "usage: tin-bench-dynamic [--quick] [--deletion | --steady | --steady-walk | --pathological] [--reps R] [--json PATH] [--write-steady-script DIR]\n");
      return 2;
    }
  }
  for (std::size_t n : {std::size_t(100000), std::size_t(1000000)}) {
    if ((quick && n > 100000) || pathological_only || steady_only) break;
    deletion(uniform_points(n, 1), "uniform");
    deletion(grid_points(n == 100000 ? 316 : 1000), "grid");
    if (n == 100000) deletion(rounded_lattice_points(316), "lattice");
  }
  if (!deletion_only) {
    if (!pathological_only) steady_state(quick ? 10000 : 100000, quick ? 100000 : 1000000, steady_walk);
    if (!steady_only) pathological(quick ? 1000 : 10000, quick ? 5000 : 20000);
  }
  std::ofstream out(json);
  out << "{\"rows\": [\n";
  for (std::size_t i = 0; i < rows.size(); ++i)
    out << "  {\"experiment\": \"" << rows[i].experiment << "\", \"contender\": \"" << rows[i].contender
        << "\", \"ns_per_op\": " << rows[i].ns_per_op << ", \"note\": \"" << rows[i].note << "\"}"
        << (i + 1 < rows.size() ? ",\n" : "\n");
  out << "]}\n";
  std::printf("wrote %s\n", json.c_str());
  return 0;
}
