// tin-bench-build: building a Delaunay triangulation, this project against
// CGAL, on the same points in the same process. See bench/README.md.
//
// Every contender builds from the same point vector; the online contenders get
// one shuffled copy (fixed seed) that both of them insert in the same order.
// Per contender and repetition the driver records the wall time of the build
// (construction of the empty triangulation through the last insertion; the
// destructor is not timed) and the growth of live heap across it, with the
// built triangulation still alive. The best time of R repetitions is reported.
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_hierarchy_2.h>
#include <CGAL/Triangulation_hierarchy_vertex_base_2.h>
#include <CGAL/version.h>
#include <malloc.h>
#include <sys/resource.h>
#include <sys/utsname.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <fstream>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "grid_points.hpp"
#include "tin/triangulation.hpp"

#ifndef TIN_BENCH_BUILD_TYPE
#define TIN_BENCH_BUILD_TYPE "unknown"
#endif

namespace {

// --- CGAL -------------------------------------------------------------------

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using CgalPoint = Kernel::Point_2;
using CgalDelaunay = CGAL::Delaunay_triangulation_2<Kernel>;
using HierarchyVertexBase =
    CGAL::Triangulation_hierarchy_vertex_base_2<CGAL::Triangulation_vertex_base_2<Kernel>>;
using HierarchyTds =
    CGAL::Triangulation_data_structure_2<HierarchyVertexBase, CGAL::Triangulation_face_base_2<Kernel>>;
using CgalHierarchy = CGAL::Triangulation_hierarchy_2<CGAL::Delaunay_triangulation_2<Kernel, HierarchyTds>>;

// --- Measuring --------------------------------------------------------------

using Clock = std::chrono::steady_clock;

// Bytes handed out by malloc and not yet freed: the arenas' in-use chunks
// (uordblks) plus the chunks glibc served with mmap (hblkhd). Both are needed:
// blocks above the mmap threshold (at most 32 MiB, so every big vector) are
// never counted in uordblks. Capacity reserved but never touched counts here,
// though it is not resident; see rss_growth_kb for that view.
struct HeapSnapshot {
  std::size_t arena = 0;
  std::size_t mmapped = 0;
  std::size_t total() const { return arena + mmapped; }
};

HeapSnapshot live_heap() {
  const struct mallinfo2 info = mallinfo2();
  return {info.uordblks, info.hblkhd};
}

long peak_rss_kb() {
  struct rusage usage {};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;  // Kilobytes on Linux.
}

double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

// The 1-minute load average: above ~0.5 before a run, something else competes
// for the two cores and the wall times are not trustworthy.
double load_average() {
  double load[1] = {0};
  return getloadavg(load, 1) == 1 ? load[0] : -1.0;
}

long current_rss_kb() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * (sysconf(_SC_PAGESIZE) / 1024);
}

// One build of one contender.
struct Run {
  double seconds = 0;               // Wall time.
  double cpu_seconds = 0;           // Process CPU time (user + system) over the same span.
  std::size_t heap_bytes = 0;     // Growth of live heap across the build, result alive.
  long long heap_arena_bytes = 0; // ... of which in malloc's arenas (uordblks)
  long long heap_mmap_bytes = 0;  // ... and in mmapped chunks (hblkhd).
  std::size_t vertices = 0;
  std::size_t triangles = 0;      // Finite triangles.
  std::optional<tin::MemoryUsage> reported;  // Ours: memory_usage().
  std::optional<tin::Statistics> statistics; // Ours: statistics().
  long rss_growth_kb = 0;         // Resident-set growth across the build: touched pages only, but also
                                  // freed-yet-resident ones (vector regrowth), so informative only.
  bool valid = true;              // With --validate: validate() / is_valid().
  std::vector<std::array<std::uint32_t, 3>> canonical;  // With --validate: triangles as sorted input ranks.
};

// Triangles named by the ranks of their corners in the lexicographically
// sorted input, each triple sorted, the list sorted: equal lists mean equal
// triangulations, whatever the vertex handles.
class Ranker {
 public:
  explicit Ranker(const std::vector<tin::Point2>& points) : sorted_(points) {
    std::sort(sorted_.begin(), sorted_.end(), tin::lexicographically_less);
  }
  std::uint32_t rank(double x, double y) const {
    const tin::Point2 p{x, y};
    auto it = std::lower_bound(sorted_.begin(), sorted_.end(), p, tin::lexicographically_less);
    return static_cast<std::uint32_t>(it - sorted_.begin());
  }
  static void canonicalize(std::vector<std::array<std::uint32_t, 3>>& triangles) {
    for (auto& t : triangles) std::sort(t.begin(), t.end());
    std::sort(triangles.begin(), triangles.end());
  }

 private:
  std::vector<tin::Point2> sorted_;
};

struct Config {
  bool quick = false;
  bool large = false;
  bool validate = false;
  bool no_journal = false;  // Options::max_versions = 0 (undo journal off), where the option exists.
  int reps_override = 0;
  std::uint64_t seed = 20240601;
  std::string json_path = "bench-build.json";
  std::vector<std::string> dataset_filter;    // Empty: all.
  std::vector<std::string> contender_filter;  // Empty: all.
};

struct Dataset {
  std::string name;  // e.g. "uniform-1e6"
  std::string kind;  // uniform, gaussian, grid
  std::string description;
  std::vector<tin::Point2> points;
  int reps = 1;       // Repetitions of the slow (random-order) contenders.
  int fast_reps = 1;  // Repetitions of ours-bulk and cgal-range (cheap, and noisier at small n).
  bool unique_delaunay = true;  // False for cocircular sets: only counts are compared.
};

struct Contender {
  std::string name;
  std::string reference;  // The CGAL contender it is compared with, or empty.
  bool fast = false;      // Spatially sorted builds: run Dataset::fast_reps times.
};

const std::vector<Contender> kContenders = {
    {"ours-bulk", "cgal-range", true},
    {"ours-bulk-2t", "cgal-range", true},
    {"ours-bucketing", "cgal-range", false},
    {"cgal-range", "", true},
    {"ours-online-dag", "cgal-hierarchy", false},
    {"ours-online-walk", "cgal-hierarchy", false},
    {"cgal-hierarchy", "", false},
};

// --- Contenders -------------------------------------------------------------

// Switches the undo journal off if this version of the library has one.
template <class O>
void disable_journal(O& options) {
  if constexpr (requires { options.max_versions; }) options.max_versions = 0;
}

// The library's version journal setting, or -1 when it has none.
long long journal_versions(const tin::Options& options) {
  if constexpr (requires { options.max_versions; })
    return static_cast<long long>(options.max_versions);
  else
    return -1;
}

bool g_no_journal = false;

tin::Options our_options(tin::LocateMethod locate, std::uint64_t seed) {
  tin::Options options;  // Library defaults for everything not set here.
  options.locate = locate;
  options.seed = seed;
  options.record_changes = false;
  if (g_no_journal) disable_journal(options);
  return options;
}

void finish_ours(Run& run, const tin::Triangulation& t, const Config& config, const Ranker* ranker) {
  run.vertices = t.vertex_count();
  run.triangles = t.finite_triangle_count();
  run.reported = t.memory_usage();
  run.statistics = t.statistics();
  if (config.validate) {
    run.valid = t.validate().ok;
    if (ranker) {
      for (const auto& tri : t.finite_triangles()) {
        std::array<std::uint32_t, 3> r;
        for (int i = 0; i < 3; ++i) {
          const tin::Point2 p = t.point(tri[i]);
          r[i] = ranker->rank(p.x, p.y);
        }
        run.canonical.push_back(r);
      }
      Ranker::canonicalize(run.canonical);
    }
  }
}

template <class Dt>
void finish_cgal(Run& run, const Dt& dt, const Config& config, const Ranker* ranker) {
  run.vertices = dt.number_of_vertices();
  run.triangles = dt.number_of_faces();
  if (config.validate) {
    run.valid = dt.is_valid();
    if (ranker) {
      for (auto f : dt.finite_face_handles()) {
        std::array<std::uint32_t, 3> r;
        for (int i = 0; i < 3; ++i) r[i] = ranker->rank(f->vertex(i)->point().x(), f->vertex(i)->point().y());
        run.canonical.push_back(r);
      }
      Ranker::canonicalize(run.canonical);
    }
  }
}

// Times `build` (which returns the built structure in a unique_ptr), measures
// the heap while the structure lives, then lets `finish` inspect it.
template <class Build, class Finish>
Run measure(Build&& build, Finish&& finish) {
  Run run;
  const HeapSnapshot heap_before = live_heap();
  const long rss_before = current_rss_kb();
  const double cpu_start = process_cpu_seconds();
  const auto start = Clock::now();
  auto built = build();
  const auto stop = Clock::now();
  run.cpu_seconds = process_cpu_seconds() - cpu_start;
  const HeapSnapshot heap_after = live_heap();
  run.heap_bytes = heap_after.total() - heap_before.total();
  run.heap_arena_bytes = static_cast<long long>(heap_after.arena) - static_cast<long long>(heap_before.arena);
  run.heap_mmap_bytes = static_cast<long long>(heap_after.mmapped) - static_cast<long long>(heap_before.mmapped);
  run.rss_growth_kb = current_rss_kb() - rss_before;
  run.seconds = std::chrono::duration<double>(stop - start).count();
  finish(run, *built);
  built.reset();
  malloc_trim(0);  // Give the pages back so the next contender starts from the same state.
  return run;
}

Run run_contender(const std::string& name, const Dataset& data, const std::vector<tin::Point2>& shuffled,
                  const std::vector<CgalPoint>& cgal_points, const std::vector<CgalPoint>& cgal_shuffled,
                  const Config& config, const Ranker* ranker) {
  const std::uint64_t seed = config.seed;
  if (name == "ours-bulk") {
    return measure(
        [&] {
          auto t = std::make_unique<tin::Triangulation>(our_options(tin::LocateMethod::walk, seed));
          t->insert_batch(data.points, {}, tin::InsertionOrder::spatial);
          return t;
        },
        [&](Run& run, const tin::Triangulation& t) { finish_ours(run, t, config, ranker); });
  }
  if (name == "ours-bulk-2t") {
    // The same batch as two halves on two threads (Options::build_threads),
    // which asks for no journal: nothing will undo the batch.
    return measure(
        [&] {
          tin::Options options = our_options(tin::LocateMethod::walk, seed);
          options.max_versions = 0;
          options.build_threads = 2;
          auto t = std::make_unique<tin::Triangulation>(options);
          t->insert_batch(data.points, {}, tin::InsertionOrder::spatial);
          if (t->statistics().seam_points == 0) {
            std::cerr << "tin-bench-build: ours-bulk-2t was built on one thread (a split did not balance)\n";
            std::exit(1);
          }
          return t;
        },
        [&](Run& run, const tin::Triangulation& t) { finish_ours(run, t, config, ranker); });
  }
  if (name == "ours-bucketing") {
    return measure(
        [&] {
          auto t = std::make_unique<tin::Triangulation>(our_options(tin::LocateMethod::bucketing, seed));
          t->insert_batch(data.points, {}, tin::InsertionOrder::random);
          return t;
        },
        [&](Run& run, const tin::Triangulation& t) { finish_ours(run, t, config, ranker); });
  }
  if (name == "ours-online-dag" || name == "ours-online-walk") {
    // One point at a time in the shuffled order; without the DAG each walk
    // starts from a grid cell's vertex near the point.
    const tin::LocateMethod locate =
        name == "ours-online-dag" ? tin::LocateMethod::history_dag : tin::LocateMethod::walk;
    return measure(
        [&] {
          auto t = std::make_unique<tin::Triangulation>(our_options(locate, seed));
          for (const tin::Point2& p : shuffled) t->insert(p);
          return t;
        },
        [&](Run& run, const tin::Triangulation& t) { finish_ours(run, t, config, ranker); });
  }
  if (name == "cgal-range") {
    return measure(
        [&] {
          auto dt = std::make_unique<CgalDelaunay>();
          dt->insert(cgal_points.begin(), cgal_points.end());
          return dt;
        },
        [&](Run& run, const CgalDelaunay& dt) { finish_cgal(run, dt, config, ranker); });
  }
  if (name == "cgal-hierarchy") {
    return measure(
        [&] {
          auto dt = std::make_unique<CgalHierarchy>();
          for (const CgalPoint& p : cgal_shuffled) dt->insert(p);
          return dt;
        },
        [&](Run& run, const CgalHierarchy& dt) { finish_cgal(run, dt, config, ranker); });
  }
  std::cerr << "unknown contender " << name << "\n";
  std::exit(2);
}

// --- Data -------------------------------------------------------------------

std::vector<tin::Point2> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<tin::Point2> points(n);
  for (auto& p : points) {
    p.x = unit(random);
    p.y = unit(random);
  }
  return points;
}

std::vector<tin::Point2> gaussian_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::normal_distribution<double> normal(0.5, 0.2);
  std::vector<tin::Point2> points(n);
  for (auto& p : points) {
    p.x = normal(random);
    p.y = normal(random);
  }
  return points;
}

// Fisher-Yates with a fixed generator: the same order on every platform.
std::vector<tin::Point2> shuffled_copy(const std::vector<tin::Point2>& points, std::uint64_t seed) {
  std::vector<tin::Point2> result = points;
  std::mt19937_64 random(seed);
  for (std::size_t i = result.size(); i > 1; --i) {
    std::uniform_int_distribution<std::size_t> pick(0, i - 1);
    std::swap(result[i - 1], result[pick(random)]);
  }
  return result;
}

std::size_t distinct_count(const std::vector<tin::Point2>& points) {
  std::vector<tin::Point2> sorted = points;
  std::sort(sorted.begin(), sorted.end(), tin::lexicographically_less);
  return static_cast<std::size_t>(std::unique(sorted.begin(), sorted.end()) - sorted.begin());
}

std::vector<Dataset> make_datasets(const Config& config) {
  // R: repetitions (best of R is reported): `reps` for the random-order
  // contenders, `fast` for the two spatially sorted bulk builds. Fewer for the
  // big sets to keep the default run within a few minutes on a small machine.
  std::vector<Dataset> sets;
  auto add = [&](std::string name, std::string kind, std::string description, int reps, int fast, bool unique,
                 std::function<std::vector<tin::Point2>()> make) {
    if (!config.dataset_filter.empty() &&
        std::find(config.dataset_filter.begin(), config.dataset_filter.end(), name) == config.dataset_filter.end())
      return;
    Dataset d;
    d.name = std::move(name);
    d.kind = std::move(kind);
    d.description = std::move(description);
    d.reps = config.reps_override > 0 ? config.reps_override : reps;
    d.fast_reps = config.reps_override > 0 ? config.reps_override : fast;
    d.unique_delaunay = unique;
    d.points = make();
    sets.push_back(std::move(d));
  };
  const std::uint64_t s = config.seed;
  add("uniform-1e5", "uniform", "uniform in [0,1)^2", 3, 5, true, [&] { return uniform_points(100000, s + 1); });
  add("gaussian-1e5", "gaussian", "normal, centre (0.5,0.5), sigma 0.2", 3, 5, true,
      [&] { return gaussian_points(100000, s + 2); });
  add("grid-316", "grid", "316x316 integer grid (cocircular)", 3, 5, false, [&] { return grid_points(316); });
  add("lattice-316", "lattice", "316x316 lattice i/316 (rounded: near-cocircular)", 3, 5, false,
      [&] { return rounded_lattice_points(316); });
  if (!config.quick) {
    add("uniform-1e6", "uniform", "uniform in [0,1)^2", 2, 3, true, [&] { return uniform_points(1000000, s + 3); });
    add("gaussian-1e6", "gaussian", "normal, centre (0.5,0.5), sigma 0.2", 2, 3, true,
        [&] { return gaussian_points(1000000, s + 4); });
    add("grid-1000", "grid", "1000x1000 integer grid (cocircular)", 2, 3, false, [&] { return grid_points(1000); });
  }
  if (config.large)
    add("uniform-1e7", "uniform", "uniform in [0,1)^2, for scale", 1, 1, true,
        [&] { return uniform_points(10000000, s + 5); });
  return sets;
}

// --- Reporting --------------------------------------------------------------

std::string read_cpu_model() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line))
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(" \t", colon + 1));
    }
  return "unknown";
}

long read_mem_total_kb() {
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  long value = 0;
  while (meminfo >> key >> value) {
    if (key == "MemTotal:") return value;
    meminfo.ignore(256, '\n');
  }
  return 0;
}

std::string compiler_string() {
#if defined(__clang__)
  return std::string("clang ") + __clang_version__;
#elif defined(__GNUC__)
  return std::string("gcc ") + __VERSION__;
#else
  return "unknown";
#endif
}

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  char buffer[64];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&now));
  return buffer;
}

std::string json_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else {
      out += c;
    }
  }
  return out;
}

std::string number(double v) {
  if (!std::isfinite(v)) return "null";
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

struct Result {
  std::string dataset;
  std::string kind;
  std::size_t n = 0;
  std::string contender;
  std::string reference;
  std::vector<Run> runs;
  double best_seconds = 0;
  double speedup = std::nan("");       // reference time / our time (> 1: ours faster).
  double memory_ratio = std::nan("");  // our heap bytes / reference heap bytes.
  long peak_rss_kb_after = 0;
};

const Run& best_run(const Result& r) {
  return *std::min_element(r.runs.begin(), r.runs.end(),
                           [](const Run& a, const Run& b) { return a.seconds < b.seconds; });
}

void write_json(const std::string& path, const Config& config, const std::vector<Dataset>& sets,
                const std::vector<Result>& results, double total_seconds, double load_before) {
  std::ostringstream o;
  struct utsname uts {};
  uname(&uts);
  o << "{\n";
  o << "  \"schema\": \"tin-bench-build/1\",\n";
  o << "  \"date\": \"" << utc_now() << "\",\n";
  o << "  \"machine\": {\"nproc\": " << sysconf(_SC_NPROCESSORS_ONLN) << ", \"cpu_model\": \""
    << json_escape(read_cpu_model()) << "\", \"mem_total_kb\": " << read_mem_total_kb() << ", \"kernel\": \""
    << json_escape(std::string(uts.sysname) + " " + uts.release) << "\"},\n";
  o << "  \"compiler\": \"" << json_escape(compiler_string()) << "\",\n";
  o << "  \"build_type\": \"" << TIN_BENCH_BUILD_TYPE << "\",\n";
  o << "  \"cgal_version\": \"" << CGAL_VERSION_STR << "\",\n";
  o << "  \"options\": {\"quick\": " << (config.quick ? "true" : "false")
    << ", \"large\": " << (config.large ? "true" : "false")
    << ", \"validate\": " << (config.validate ? "true" : "false") << ", \"seed\": " << config.seed
    << ", \"no_journal\": " << (config.no_journal ? "true" : "false") << "},\n";
  {
    const tin::Options ours = our_options(tin::LocateMethod::walk, config.seed);
    o << "  \"our_options\": {\"record_changes\": " << (ours.record_changes ? "true" : "false")
      << ", \"max_versions\": " << journal_versions(ours) << "},\n";
  }
  o << "  \"heap_measure\": \"growth of mallinfo2().uordblks + hblkhd across the build, structure alive\",\n";
  o << "  \"datasets\": [\n";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    o << "    {\"name\": \"" << sets[i].name << "\", \"kind\": \"" << sets[i].kind << "\", \"n\": "
      << sets[i].points.size() << ", \"reps\": " << sets[i].reps << ", \"fast_reps\": " << sets[i].fast_reps << ", \"description\": \""
      << json_escape(sets[i].description) << "\", \"unique_delaunay\": "
      << (sets[i].unique_delaunay ? "true" : "false") << "}" << (i + 1 < sets.size() ? "," : "") << "\n";
  }
  o << "  ],\n";
  o << "  \"results\": [\n";
  for (std::size_t i = 0; i < results.size(); ++i) {
    const Result& r = results[i];
    const Run& best = best_run(r);
    const double n = double(r.n);
    o << "    {\"dataset\": \"" << r.dataset << "\", \"kind\": \"" << r.kind << "\", \"n\": " << r.n
      << ", \"contender\": \"" << r.contender << "\", \"reference\": "
      << (r.reference.empty() ? "null" : "\"" + r.reference + "\"") << ",\n";
    o << "     \"seconds\": [";
    for (std::size_t k = 0; k < r.runs.size(); ++k) o << (k ? ", " : "") << number(r.runs[k].seconds);
    o << "], \"cpu_seconds\": [";
    for (std::size_t k = 0; k < r.runs.size(); ++k) o << (k ? ", " : "") << number(r.runs[k].cpu_seconds);
    o << "], \"best_seconds\": " << number(r.best_seconds) << ", \"ns_per_point\": " << number(r.best_seconds * 1e9 / n)
      << ", \"speedup_vs_reference\": " << number(r.speedup) << ",\n";
    o << "     \"heap_bytes\": [";
    for (std::size_t k = 0; k < r.runs.size(); ++k) o << (k ? ", " : "") << r.runs[k].heap_bytes;
    o << "], \"heap_arena_bytes\": " << best.heap_arena_bytes << ", \"heap_mmap_bytes\": " << best.heap_mmap_bytes
      << ", \"heap_bytes_per_vertex\": " << number(double(best.heap_bytes) / double(best.vertices))
      << ", \"heap_ratio_vs_reference\": " << number(r.memory_ratio) << ",\n";
    if (best.reported) {
      o << "     \"mesh_bytes\": " << best.reported->mesh_bytes << ", \"history_bytes\": " << best.reported->history_bytes
        << ", \"mesh_bytes_per_vertex\": " << number(double(best.reported->mesh_bytes) / double(best.vertices))
        << ", \"history_bytes_per_vertex\": "
        << number(double(best.reported->history_bytes) / double(best.vertices)) << ",\n";
    }
    if (best.statistics) {
      const tin::Statistics& s = *best.statistics;
      o << "     \"statistics\": {\"insertions\": " << s.insertions << ", \"duplicates\": " << s.duplicates
        << ", \"edge_swaps\": " << s.edge_swaps << ", \"point_moves\": " << s.point_moves
        << ", \"triangles_created\": " << s.triangles_created << ", \"edge_splits\": " << s.edge_splits
        << ", \"dag_nodes\": " << s.dag_nodes << ", \"dag_depth\": " << s.dag_depth << "},\n";
    }
    o << "     \"vertices\": " << best.vertices << ", \"finite_triangles\": " << best.triangles
      << ", \"rss_growth_kb\": " << best.rss_growth_kb << ", \"rss_growth_bytes_per_vertex\": "
      << number(double(best.rss_growth_kb) * 1024.0 / double(best.vertices)) << ", \"peak_rss_kb_after\": " << r.peak_rss_kb_after;
    if (config.validate) o << ", \"valid\": " << (best.valid ? "true" : "false");
    o << "}" << (i + 1 < results.size() ? "," : "") << "\n";
  }
  o << "  ],\n";
  o << "  \"peak_rss_kb\": " << peak_rss_kb() << ",\n";
  o << "  \"load_average_1min\": {\"before\": " << number(load_before) << ", \"after\": " << number(load_average())
    << "},\n";
  o << "  \"total_seconds\": " << number(total_seconds) << "\n";
  o << "}\n";
  std::ofstream file(path);
  file << o.str();
  if (!file) {
    std::cerr << "tin-bench-build: cannot write " << path << "\n";
    std::exit(2);
  }
}

void print_header() {
  std::printf("%-13s %9s  %-16s %9s %9s %9s %9s %9s\n", "dataset", "n", "contender", "ns/pt", "speedup",
              "heap B/v", "mesh B/v", "hist B/v");
}

void print_row(const Result& r) {
  const Run& best = best_run(r);
  char speedup[32] = "";
  if (!std::isnan(r.speedup)) std::snprintf(speedup, sizeof speedup, "%.2fx", r.speedup);
  char mesh[32] = "", history[32] = "";
  if (best.reported) {
    std::snprintf(mesh, sizeof mesh, "%.1f", double(best.reported->mesh_bytes) / double(best.vertices));
    std::snprintf(history, sizeof history, "%.1f", double(best.reported->history_bytes) / double(best.vertices));
  }
  // '*': the best run got less than 90% of a CPU (another process competed): rerun on an idle machine.
  const bool contended = best.cpu_seconds < 0.9 * best.seconds;
  std::printf("%-13s %9zu  %-16s %8.0f%s %9s %9.1f %9s %9s\n", r.dataset.c_str(), r.n, r.contender.c_str(),
              r.best_seconds * 1e9 / double(r.n), contended ? "*" : " ", speedup,
              double(best.heap_bytes) / double(best.vertices), mesh, history);
  std::fflush(stdout);
}

[[noreturn]] void fail(const std::string& message) {
  std::fflush(stdout);
  std::cerr << "\ntin-bench-build: SANITY CHECK FAILED: " << message << "\n";
  std::exit(1);
}

std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream stream(s);
  std::string part;
  while (std::getline(stream, part, ','))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

void usage() {
  std::cout << "usage: tin-bench-build [--quick | --large] [--validate] [--no-journal] [--json PATH] [--reps R]\n"
               "                       [--datasets a,b,...] [--contenders a,b,...] [--seed S]\n"
               "  ours: Options{locate, seed, record_changes=false}, library defaults otherwise;\n"
               "  --no-journal also sets max_versions=0 (no undo journal)\n"
               "  default   10^5 sets (R=3, bulk builds R=5) and 10^6 sets (R=2, bulk builds R=3);\n"
               "  --quick: 10^5 sets only; --large: adds uniform 10^7 (R=1); --reps R: R for everything\n"
               "  contenders: ours-bulk ours-bulk-2t ours-bucketing cgal-range ours-online-dag ours-online-walk cgal-hierarchy\n"
               "  datasets:   uniform-1e5 gaussian-1e5 grid-316 lattice-316 uniform-1e6 gaussian-1e6 grid-1000 uniform-1e7\n";
}

Config parse(int argc, char** argv) {
  Config config;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::cerr << a << " needs a value\n";
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--quick") config.quick = true;
    else if (a == "--large") config.large = true;
    else if (a == "--validate") config.validate = true;
    else if (a == "--no-journal") config.no_journal = true;
    else if (a == "--json") config.json_path = value();
    else if (a == "--reps") config.reps_override = std::stoi(value());
    else if (a == "--seed") config.seed = std::stoull(value());
    else if (a == "--datasets") config.dataset_filter = split(value());
    else if (a == "--contenders") config.contender_filter = split(value());
    else if (a == "--help" || a == "-h") {
      usage();
      std::exit(0);
    } else {
      std::cerr << "unknown argument " << a << "\n";
      usage();
      std::exit(2);
    }
  }
  if (config.quick && config.large) {
    std::cerr << "--quick and --large exclude each other\n";
    std::exit(2);
  }
  for (const auto& c : config.contender_filter)
    if (std::none_of(kContenders.begin(), kContenders.end(), [&](const Contender& k) { return k.name == c; })) {
      std::cerr << "unknown contender " << c << "\n";
      std::exit(2);
    }
  return config;
}

}  // namespace

int main(int argc, char** argv) {
  const Config config = parse(argc, argv);
  g_no_journal = config.no_journal;
  const auto wall_start = Clock::now();
  const double load_before = load_average();
  if (load_before > 0.5)
    std::fprintf(stderr, "warning: load average %.2f before the run: other processes compete for the CPUs\n",
                 load_before);
  if (std::string(TIN_BENCH_BUILD_TYPE) != "Release")
    std::fprintf(stderr, "warning: built as '%s', not Release: numbers are not representative\n",
                 TIN_BENCH_BUILD_TYPE);

  std::vector<Contender> contenders;
  for (const Contender& c : kContenders)
    if (config.contender_filter.empty() ||
        std::find(config.contender_filter.begin(), config.contender_filter.end(), c.name) !=
            config.contender_filter.end())
      contenders.push_back(c);

  std::vector<Dataset> sets = make_datasets(config);
  if (sets.empty()) {
    std::cerr << "no dataset selected\n";
    return 2;
  }
  std::printf("tin-bench-build: %s, %ld cpus, %s, CGAL %s; ours: record_changes off, max_versions %lld\n",
              read_cpu_model().c_str(), sysconf(_SC_NPROCESSORS_ONLN), compiler_string().c_str(), CGAL_VERSION_STR,
              journal_versions(our_options(tin::LocateMethod::walk, config.seed)));
  std::printf("ns/pt: best of R wall time / n; speedup: CGAL reference time / our time (>1: ours faster;\n"
              "bulk & bucketing vs cgal-range, online-dag and online-walk vs cgal-hierarchy); heap B/v: live-heap growth per vertex;\n"
              "mesh/hist B/v: memory_usage() per vertex (ours); peak RSS and RSS growth are in the JSON;\n"
              "'*' after ns/pt: the run got <90%% of a CPU (contended: rerun on an idle machine).\n\n");
  print_header();

  std::vector<Result> results;
  for (const Dataset& data : sets) {
    const std::size_t n = data.points.size();
    const std::size_t distinct = distinct_count(data.points);
    if (distinct != n)
      std::fprintf(stderr, "note: %s has %zu duplicate points; counts are compared with %zu\n", data.name.c_str(),
                   n - distinct, distinct);
    const std::vector<tin::Point2> shuffled = shuffled_copy(data.points, config.seed ^ 0x5eedULL);
    std::vector<CgalPoint> cgal_points, cgal_shuffled;
    cgal_points.reserve(n);
    cgal_shuffled.reserve(n);
    for (const auto& p : data.points) cgal_points.emplace_back(p.x, p.y);
    for (const auto& p : shuffled) cgal_shuffled.emplace_back(p.x, p.y);
    std::unique_ptr<Ranker> ranker;
    if (config.validate && data.unique_delaunay) ranker = std::make_unique<Ranker>(data.points);

    std::vector<Result> local(contenders.size());
    for (std::size_t c = 0; c < contenders.size(); ++c) {
      local[c].dataset = data.name;
      local[c].kind = data.kind;
      local[c].n = n;
      local[c].contender = contenders[c].name;
      local[c].reference = contenders[c].reference;
    }
    // Repetitions interleave the contenders, so slow drifts of the machine hit all alike.
    for (int rep = 0; rep < std::max(data.reps, data.fast_reps); ++rep)
      for (std::size_t c = 0; c < contenders.size(); ++c) {
        if (rep >= (contenders[c].fast ? data.fast_reps : data.reps)) continue;
        Run run = run_contender(contenders[c].name, data, shuffled, cgal_points, cgal_shuffled, config, ranker.get());
        local[c].peak_rss_kb_after = peak_rss_kb();
        // Only the first repetition's triangle list is kept for the cross-check.
        if (rep > 0) run.canonical.clear();
        local[c].runs.push_back(std::move(run));
      }

    // Sanity: every contender triangulated every distinct point into the same number of triangles.
    for (const Result& r : local) {
      for (const Run& run : r.runs) {
        if (run.vertices != distinct)
          fail(data.name + ": " + r.contender + " has " + std::to_string(run.vertices) + " vertices, expected " +
               std::to_string(distinct));
        if (run.triangles != local[0].runs[0].triangles)
          fail(data.name + ": " + r.contender + " has " + std::to_string(run.triangles) + " finite triangles, " +
               local[0].contender + " has " + std::to_string(local[0].runs[0].triangles));
        if (!run.valid) fail(data.name + ": " + r.contender + " failed its own validity check");
      }
      if (ranker && r.runs[0].canonical != local[0].runs[0].canonical)
        fail(data.name + ": " + r.contender + " built other triangles than " + local[0].contender);
    }

    for (Result& r : local) {
      r.best_seconds = best_run(r).seconds;
      r.runs.front().canonical.clear();
      r.runs.front().canonical.shrink_to_fit();
    }
    for (Result& r : local) {
      if (r.reference.empty()) continue;
      for (const Result& ref : local)
        if (ref.contender == r.reference) {
          r.speedup = ref.best_seconds / r.best_seconds;
          r.memory_ratio = double(best_run(r).heap_bytes) / double(best_run(ref).heap_bytes);
        }
    }
    for (const Result& r : local) {
      print_row(r);
      results.push_back(r);
    }
    if (config.validate)
      std::printf("%-13s %9s  %s\n", data.name.c_str(), "",
                  ranker ? "validated: counts, validity, identical triangle sets" : "validated: counts, validity");
    std::printf("\n");
  }

  const double total = std::chrono::duration<double>(Clock::now() - wall_start).count();
  write_json(config.json_path, config, sets, results, total, load_before);
  std::printf("peak RSS %.1f MiB, %.0f s total; JSON written to %s\n", double(peak_rss_kb()) / 1024.0, total,
              config.json_path.c_str());
  return 0;
}
