#include "dynamic_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>
#include <string>

#include "tin/triangulation.hpp"
#include "tin_datagen/generators.hpp"

namespace tin::cli::experiments {

namespace {

using Clock = std::chrono::steady_clock;

std::vector<Point2> generate_points(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed) {
  datagen::GeneratorOptions options;
  switch (workload) {
    case PaperWorkload::uniform: options.workload = datagen::Workload::uniform; break;
    case PaperWorkload::gaussian: options.workload = datagen::Workload::gaussian; break;
    default: throw std::invalid_argument("the dynamic experiments run on uniform or gaussian data");
  }
  options.point_count = point_count;
  options.seed = seed;
  std::vector<Point2> points;
  points.reserve(point_count);
  datagen::generate(options, [&](const datagen::Point3& p) { points.push_back({p.x, p.y}); });
  return points;
}

// The history DAG one request at a time; no journal and no change lists, so
// that nothing but the algorithm's own work is done and counted.
Options dynamic_options(std::uint64_t seed, bool reorganize) {
  return {.locate = LocateMethod::history_dag,
          .seed = seed,
          .record_changes = false,
          .max_versions = 0,
          .reorganize = reorganize,
          .revert_dag_on_removal = false};  // The paper's DAG: a deletion adds history.
}

// The random streams of the requests, kept apart from the points' seeds.
std::mt19937_64 request_stream(std::uint64_t seed) {
  std::seed_seq sequence{seed, std::uint64_t{0x6b6d73}};  // "kms"
  return std::mt19937_64(sequence);
}

std::string seconds_text(Clock::time_point start) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f s", std::chrono::duration<double>(Clock::now() - start).count());
  return text;
}

LineFit fit_or_empty(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2 || std::all_of(x.begin(), x.end(), [&](double v) { return v == x.front(); })) {
    LineFit empty;
    empty.points = x.size();
    return empty;
  }
  return fit_line(x, y);
}

}  // namespace

// --- Deletion -----------------------------------------------------------------

DeletionRun measure_deletion_run(PaperWorkload workload, std::uint64_t point_count, std::uint64_t seed,
                                 bool reorganize) {
  const std::vector<Point2> points = generate_points(workload, point_count, seed);
  Triangulation tin(dynamic_options(seed, reorganize));
  const Statistics& s = tin.statistics();
  DeletionRun run;
  std::vector<VertexId> live;
  live.reserve(points.size());
  for (const Point2& p : points) {
    const std::uint64_t moves = s.point_moves, swaps = s.edge_swaps;
    const InsertResult inserted = tin.insert(p);
    if (!inserted.inserted) continue;
    live.push_back(inserted.vertex);
    run.swaps_of_each_insertion.add(double(s.edge_swaps - swaps));
    run.moves_of_each_insertion.add(double(s.point_moves - moves));
  }
  run.point_count = live.size();
  run.insertion_swaps = s.edge_swaps;
  run.insertion_moves = s.point_moves;

  std::mt19937_64 order = request_stream(seed);
  std::shuffle(live.begin(), live.end(), order);
  const std::uint64_t reorganizations_before = s.reorganizations;
  for (VertexId v : live) {
    const Point2 p = tin.point(v);
    std::uint64_t before = s.deletion_swaps;
    tin.remove(v);
    const std::uint64_t deletion_swaps = s.deletion_swaps - before;
    run.swaps_of_each_deletion.add(double(deletion_swaps));
    run.deletion_swaps += deletion_swaps;

    // What the deletion mirrors: p's insertion into D(P - p), located in the DAG as it is now.
    const std::uint64_t moves = s.point_moves, swaps = s.edge_swaps;
    const InsertResult again = tin.insert(p);
    const std::uint64_t reinsertion_moves = s.point_moves - moves;
    const std::uint64_t reinsertion_swaps = s.edge_swaps - swaps;
    run.moves_of_each_reinsertion.add(double(reinsertion_moves));
    run.reinsertion_moves += reinsertion_moves;
    before = s.deletion_swaps;
    if (again.inserted) tin.remove(again.vertex);
    const std::uint64_t second_deletion_swaps = s.deletion_swaps - before;
    if (!again.inserted || reinsertion_swaps != deletion_swaps || second_deletion_swaps != deletion_swaps)
      ++run.swap_mismatches;
  }
  run.reorganizations = s.reorganizations - reorganizations_before;
  run.dag_depth = s.dag_depth;
  run.empty_at_end = tin.vertex_count() == 0;
  return run;
}

DeletionSeries run_deletion_series(const ExperimentPlan& plan, PaperWorkload workload,
                                   const ProgressReporter& progress) {
  DeletionSeries series;
  series.workload = workload;
  for (std::uint64_t n : plan.deletion_sizes) {
    const auto start = Clock::now();
    DeletionSeriesPoint point;
    point.n = n;
    const std::uint32_t seeds = plan.seeds_for(n);
    for (std::uint64_t seed = 1; seed <= seeds; ++seed) {
      const DeletionRun run = measure_deletion_run(workload, n, seed, series.reorganize);
      const double points = double(run.point_count);
      ++point.seeds;
      point.deletion_swaps_total.add(double(run.deletion_swaps));
      point.insertion_swaps_total.add(double(run.insertion_swaps));
      point.reinsertion_moves_per_point.add(double(run.reinsertion_moves) / points);
      point.insertion_moves_per_point.add(double(run.insertion_moves) / points);
      point.swaps_of_each_deletion.merge(run.swaps_of_each_deletion);
      point.swaps_of_each_insertion.merge(run.swaps_of_each_insertion);
      point.moves_of_each_reinsertion.merge(run.moves_of_each_reinsertion);
      point.moves_of_each_insertion.merge(run.moves_of_each_insertion);
      point.swap_mismatches += run.swap_mismatches;
      point.reorganizations += run.reorganizations;
      point.dag_depth = std::max(point.dag_depth, run.dag_depth);
      point.all_emptied = point.all_emptied && run.empty_at_end;
    }
    series.points.push_back(point);
    if (progress)
      progress("deletion, " + std::string(workload_key(workload)) + " n=" + std::to_string(n) + ": " +
               std::to_string(seeds) + " seeds, " + seconds_text(start));
  }
  return series;
}

DeletionAnalysis analyse_deletion_series(const DeletionSeries& series) {
  DeletionAnalysis analysis;
  auto fit = [&](std::uint64_t largest, bool log_x, auto y_of) {
    std::vector<double> x, y;
    for (const DeletionSeriesPoint& p : series.points) {
      if (p.n > largest) continue;
      x.push_back(log_x ? std::log10(double(p.n)) : double(p.n));
      y.push_back(y_of(p));
    }
    return fit_or_empty(x, y);
  };
  auto deletion_swaps = [](const DeletionSeriesPoint& p) { return p.deletion_swaps_total.mean(); };
  auto insertion_swaps = [](const DeletionSeriesPoint& p) { return p.insertion_swaps_total.mean(); };
  auto reinsertion_moves = [](const DeletionSeriesPoint& p) { return p.reinsertion_moves_per_point.mean(); };
  auto insertion_moves = [](const DeletionSeriesPoint& p) { return p.insertion_moves_per_point.mean(); };
  analysis.deletion_swaps_fit = fit(kPaperLargestSize, false, deletion_swaps);
  analysis.insertion_swaps_fit = fit(kPaperLargestSize, false, insertion_swaps);
  analysis.reinsertion_moves_fit = fit(kPaperLargestSize, true, reinsertion_moves);
  analysis.insertion_moves_fit = fit(kPaperLargestSize, true, insertion_moves);
  if (!series.points.empty() && series.points.back().n > kPaperLargestSize) {
    const std::uint64_t every_size = ~std::uint64_t{0};
    analysis.deletion_swaps_fit_all_sizes = fit(every_size, false, deletion_swaps);
    analysis.reinsertion_moves_fit_all_sizes = fit(every_size, true, reinsertion_moves);
  }
  for (const DeletionSeriesPoint& p : series.points) {
    const RunningStatistics& d = p.swaps_of_each_deletion;
    const RunningStatistics& i = p.swaps_of_each_insertion;
    const double difference = d.mean() - i.mean();
    const double standard_error = std::sqrt(d.standard_deviation() * d.standard_deviation() / double(d.count()) +
                                            i.standard_deviation() * i.standard_deviation() / double(i.count()));
    analysis.largest_swap_difference = std::max(analysis.largest_swap_difference, std::abs(difference));
    if (standard_error > 0)
      analysis.largest_swap_difference_in_standard_errors =
          std::max(analysis.largest_swap_difference_in_standard_errors, std::abs(difference) / standard_error);
    analysis.swap_mismatches += p.swap_mismatches;
  }
  return analysis;
}

// --- Steady state ---------------------------------------------------------------

SteadyStateRun run_steady_state(std::uint64_t active_points, std::uint64_t requests, std::uint64_t samples,
                                std::uint64_t seed, bool reorganize) {
  SteadyStateRun run;
  run.reorganize = reorganize;
  run.active_points = active_points;
  run.requests = requests;
  run.seed = seed;
  // The base points, then the points to insert, from one uniform stream
  // (a few spare ones in case of a duplicate).
  const std::vector<Point2> points = generate_points(PaperWorkload::uniform, active_points + requests / 2 + 16, seed);
  Triangulation tin(dynamic_options(seed, reorganize));
  const Statistics& s = tin.statistics();
  std::vector<VertexId> live;
  live.reserve(active_points + 1);
  std::size_t next = 0;
  while (live.size() < active_points && next < points.size()) {
    const InsertResult inserted = tin.insert(points[next++]);
    if (inserted.inserted) live.push_back(inserted.vertex);
  }
  run.base_dag_nodes = s.dag_nodes;

  std::mt19937_64 choose = request_stream(seed);
  const std::uint64_t interval = std::max<std::uint64_t>(1, requests / std::max<std::uint64_t>(1, samples));
  RunningStatistics window_moves, window_deletion_swaps, window_insertion_swaps;
  std::uint64_t window_max = 0;
  const auto start = Clock::now();
  for (std::uint64_t r = 1; r <= requests; ++r) {
    if (r % 2 == 1 && !live.empty()) {  // Delete a random live point.
      std::uniform_int_distribution<std::size_t> pick(0, live.size() - 1);
      const std::size_t k = pick(choose);
      const VertexId v = live[k];
      live[k] = live.back();
      live.pop_back();
      const std::uint64_t before = s.deletion_swaps;
      tin.remove(v);
      const double swaps = double(s.deletion_swaps - before);
      window_deletion_swaps.add(swaps);
      run.swaps_of_each_deletion.add(swaps);
    } else {  // Insert the next new point.
      InsertResult inserted;
      std::uint64_t moves = 0, swaps = 0;
      while (!inserted.inserted && next < points.size()) {
        const std::uint64_t m0 = s.point_moves, e0 = s.edge_swaps;
        inserted = tin.insert(points[next++]);
        moves = s.point_moves - m0;
        swaps = s.edge_swaps - e0;
      }
      if (!inserted.inserted) throw std::runtime_error("steady state: ran out of points");
      live.push_back(inserted.vertex);
      window_moves.add(double(moves));
      window_insertion_swaps.add(double(swaps));
      window_max = std::max(window_max, moves);
      run.moves_of_each_insertion.add(double(moves));
      run.swaps_of_each_insertion.add(double(swaps));
    }
    if (r % interval == 0 || r == requests) {
      SteadyStateSample sample;
      sample.requests = r;
      sample.live_points = tin.vertex_count();
      sample.dag_nodes = s.dag_nodes;
      sample.moves_per_insertion = window_moves.mean();
      sample.window_max_moves = window_max;
      sample.dag_depth_so_far = s.dag_depth;
      sample.swaps_per_deletion = window_deletion_swaps.mean();
      sample.swaps_per_insertion = window_insertion_swaps.mean();
      sample.reorganizations = s.reorganizations;
      run.samples.push_back(sample);
      window_moves = window_deletion_swaps = window_insertion_swaps = RunningStatistics{};
      window_max = 0;
    }
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.reorganizations = s.reorganizations;
  run.valid = tin.validate().ok;
  run.valid = tin.validate().ok;
  return run;
}

// --- The pathological sequence -------------------------------------------------------

std::string pathological_title(const PathologicalRun& run) {
  if (run.revert_dag) return "DAG reverted";
  return run.reorganize ? "with reorganization" : "without reorganization";
}

std::string pathological_key(const PathologicalRun& run) {
  if (run.revert_dag) return "revert";
  return run.reorganize ? "reorganize" : "no_reorganize";
}

PathologicalRun run_pathological(std::uint64_t base_points, std::uint64_t repetitions, std::uint64_t seed,
                                 bool reorganize, bool revert_dag) {
  PathologicalRun run;
  run.reorganize = reorganize;
  run.revert_dag = revert_dag;
  run.base_points = base_points;
  run.repetitions = repetitions;
  const std::vector<Point2> base = generate_points(PaperWorkload::uniform, base_points, seed);
  Options options = dynamic_options(seed, reorganize);
  options.revert_dag_on_removal = revert_dag;
  Triangulation tin(options);
  const Statistics& s = tin.statistics();
  for (const Point2& p : base) tin.insert(p);
  // q: a uniform point of another stream that is not a base point.
  Point2 q{0.5, 0.5};
  for (const Point2& candidate : generate_points(PaperWorkload::uniform, 16, seed + 1000003))
    if (tin.find_vertex(candidate).is_none()) {
      q = candidate;
      break;
    }

  std::uint64_t since = 0;  // Requests since the base build or the last reorganization.
  std::uint64_t reorganizations = s.reorganizations;
  auto count_request = [&] {
    ++since;
    if (s.reorganizations != reorganizations) {
      reorganizations = s.reorganizations;
      since = 0;
    }
  };
  run.moves.reserve(repetitions);
  const auto start = Clock::now();
  for (std::uint64_t i = 0; i < repetitions; ++i) {
    run.requests_since_reorganization.push_back(since);
    const std::uint64_t moves = s.point_moves, swaps = s.edge_swaps;
    const InsertResult inserted = tin.insert(q);
    if (!inserted.inserted) throw std::runtime_error("pathological sequence: q was not inserted");
    count_request();
    run.moves.push_back(s.point_moves - moves);
    const std::uint64_t q_swaps = s.edge_swaps - swaps;
    run.swaps_min = i == 0 ? q_swaps : std::min(run.swaps_min, q_swaps);
    run.swaps_max = std::max(run.swaps_max, q_swaps);
    run.dag_nodes.push_back(s.dag_nodes);
    tin.remove(inserted.vertex);
    count_request();
  }
  run.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  run.reorganizations = s.reorganizations;
  run.valid = tin.validate().ok;

  std::vector<double> repetition, since_reorganization, moves;
  double total = 0.0;
  for (std::uint64_t i = 0; i < repetitions; ++i) {
    repetition.push_back(double(i + 1));
    since_reorganization.push_back(double(run.requests_since_reorganization[i]));
    moves.push_back(double(run.moves[i]));
    total += double(run.moves[i]);
    run.max_moves = std::max(run.max_moves, run.moves[i]);
  }
  run.mean_moves = repetitions ? total / double(repetitions) : 0.0;
  run.base_moves = run.moves.empty() ? 0 : run.moves.front();
  run.moves_by_repetition = fit_or_empty(repetition, moves);
  run.moves_by_requests_since_reorganization = fit_or_empty(since_reorganization, moves);
  return run;
}

}  // namespace tin::cli::experiments
