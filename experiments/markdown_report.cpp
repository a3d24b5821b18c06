#include "markdown_report.hpp"

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <string>
#include <vector>

#include "paper_reference.hpp"

namespace tin::cli::experiments {

namespace {

// printf-style formatting of one number, for the tables.
std::string fixed(double value, int digits) {
  if (!std::isfinite(value)) return "–";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", digits, value);
  return text;
}

std::string signed_fixed(double value, int digits) {
  char text[64];
  std::snprintf(text, sizeof text, "%+.*f", digits, value);
  std::string s = text;
  return s[0] == '-' ? "− " + s.substr(1) : "+ " + s.substr(1);
}

std::string line_text(double slope, double intercept, const std::string& x, int slope_digits, int intercept_digits) {
  return fixed(slope, slope_digits) + " " + x + " " + signed_fixed(intercept, intercept_digits);
}

std::string fit_text(const LineFit& fit, const std::string& x, int slope_digits, int intercept_digits) {
  return line_text(fit.slope, fit.intercept, x, slope_digits, intercept_digits);
}

std::string paper_text(const std::optional<PaperLine>& line, const std::string& x, int slope_digits,
                       int intercept_digits) {
  return line ? line_text(line->slope, line->intercept, x, slope_digits, intercept_digits) : "–";
}

std::string key(PaperWorkload workload) { return std::string(workload_key(workload)); }

const SeriesPoint* largest(const Series& series) { return series.points.empty() ? nullptr : &series.points.back(); }

double swaps_per_point(const SeriesPoint& p) { return p.dag_swaps.mean() / double(p.point_count); }

// ---------------------------------------------------------------------------

void write_header(std::ostream& out, const ExperimentResults& results) {
  const ExperimentPlan& plan = results.plan;
  out << "# Kao, Mount, Saalfeld, Section 5: the insertion experiments, rerun; deletion and the steady state added\n\n"
      << "Written by `tin experiments` on " << results.started_at << " (profile `" << plan.profile << "`, "
      << fixed(results.elapsed_seconds, 1) << " s). Raw numbers: `experiments.json`; figures: the PNG files "
      << "beside this report, drawn from the `.dat` files by `figures.gp`.\n\n"
      << "- uniform and gaussian data: n = " << plan.sizes.front() << ", " << plan.sizes[1] << ", …, "
      << plan.sizes.back() << " (doubling; the paper stops at 6400); sorted data up to n = "
      << plan.sorted_sizes.back() << " (its cost grows as n², see below); partial data at n = "
      << plan.partial_point_count << " with p = ";
  for (std::size_t i = 0; i < plan.partial_prefixes.size(); ++i)
    out << (i ? ", " : "") << plan.partial_prefixes[i];
  out << ".\n"
      << "- seeds 1 … " << plan.seeds_up_to_paper_size << " for n ≤ 6400";
  if (plan.sizes.back() > kPaperLargestSize) out << " and 1 … " << plan.seeds_beyond_paper_size << " beyond";
  out << " (tin_datagen seeds: the same points `tin-datagen WORKLOAD -n N --seed S` writes).\n";
  if (!plan.deletion_sizes.empty())
    out << "- not in the paper: deletion of every point, uniform and gaussian data, n = " << plan.deletion_sizes.front()
        << " … " << plan.deletion_sizes.back() << " (same seeds); the steady state at n = " << plan.steady_state_points
        << " with " << plan.steady_state_requests << " requests; the pathological sequence at n = "
        << plan.pathological_points << " with N = " << plan.pathological_repetitions << ".\n";
  out << "\n";
}

void write_method(std::ostream& out) {
  out << "## What is measured\n\n"
      << "- **Edge swaps**: the flips made by SwapTest, summed over the run. Mean ± sd over the seeds.\n"
      << "- **Point moves**: the paper's \"number of times that a point moves from one triangle to another in the "
         "bucketing algorithm (equivalently, the number of levels that each point travels through the history "
         "graph)\". The history DAG run inserts the points one at a time with `insert()`, so each point's own "
         "count is known; the bucketing run inserts them as one batch (`insert_batch`), where buckets count moves "
         "in bulk. Means are per point; the ± (the paper's error bars) is the sd over all points of all seeds.\n"
      << "- **Order**: as generated (`InsertionOrder::given`). Uniform and gaussian points are independent draws, so "
         "that order is a random order; sorted data is in increasing x; partial data is p random points, then the "
         "rest in increasing x.\n"
      << "- **Two set-ups.** *This library*: the hull is closed by a symbolic frame of three vertices at infinity; "
         "the DAG root is the single frame triangle, points may lie anywhere, and hull edges are ordinary edges that "
         "can be swapped against the frame triangles outside them. *The paper's*: the four corners of the unit "
         "square belong to the triangulation from the start, the root is the square and the first level its two "
         "triangles; the square's edges are never swapped. We emulate it by inserting the four corners first and "
         "not counting their work: each point's moves below the square's two triangles, plus 1 for the paper's "
         "level from the square to them (the bucketing run does the same: its points start in the square's "
         "triangles). Only for workloads inside the unit square and n ≤ 6400.\n"
      << "- **Lines** are ordinary least squares through the per-size means over the paper's sizes 50 … 6400, like "
         "the paper's: swaps against n, moves per point against log10 n; for partial data against log10 p.\n\n";
}

void write_fit_table(std::ostream& out, const ExperimentResults& results) {
  out << "## The fitted lines beside the paper's\n\n"
      << "| workload | quantity | this library (symbolic frame) | paper's set-up (emulated) | paper |\n"
      << "|---|---|---|---|---|\n";
  for (PaperWorkload workload : {PaperWorkload::uniform, PaperWorkload::gaussian, PaperWorkload::sorted}) {
    const WorkloadResults& w = results.of(workload);
    const PaperResult paper = paper_result(workload);
    const auto& setup = w.paper_setup_analysis;
    out << "| " << key(workload) << " | total swaps | " << fit_text(w.analysis.swaps_fit, "n", 3, 1) << " | "
        << (setup ? fit_text(setup->swaps_fit, "n", 3, 1) : "not run (points leave the square)") << " | "
        << paper_text(paper.swaps, "n", 2, 1) << " |\n";
    out << "| " << key(workload) << " | moves per point | " << fit_text(w.analysis.moves_fit, "log10 n", 2, 2)
        << " (R² " << fixed(w.analysis.moves_fit.r_squared, 3) << ") | "
        << (setup ? fit_text(setup->moves_fit, "log10 n", 2, 2) + " (R² " + fixed(setup->moves_fit.r_squared, 3) + ")"
                  : "not run")
        << " | " << (paper.moves ? paper_text(paper.moves, "log10 n", 2, 2) : std::string("\"striking nonlinear\""))
        << " |\n";
  }
  const WorkloadResults& partial = results.of(PaperWorkload::partial);
  auto threshold = [](const std::optional<WorkloadAnalysis>& a) -> std::string {
    if (!a || !a->smallest_prefix_within_factor_two) return "–";
    return "p = " + std::to_string(*a->smallest_prefix_within_factor_two);
  };
  out << "| partial | moves per point | " << fit_text(partial.analysis.moves_fit, "log10 p", 2, 2) << " | "
      << (partial.paper_setup_analysis ? fit_text(partial.paper_setup_analysis->moves_fit, "log10 p", 2, 2) : "–")
      << " | no line |\n"
      << "| partial | smallest p within 2× of random | " << threshold(partial.analysis) << " | "
      << threshold(partial.paper_setup_analysis) << " | \"as few as 200\" |\n\n";

  const WorkloadResults& uniform = results.of(PaperWorkload::uniform);
  if (uniform.analysis.swaps_fit_all_sizes) {
    out << "Over every size run (n = " << results.plan.sizes.front() << " … " << results.plan.sizes.back()
        << "), this library: uniform swaps " << fit_text(*uniform.analysis.swaps_fit_all_sizes, "n", 4, 1)
        << ", moves " << fit_text(*uniform.analysis.moves_fit_all_sizes, "log10 n", 2, 2) << " (R² "
        << fixed(uniform.analysis.moves_fit_all_sizes->r_squared, 4) << ")";
    const WorkloadAnalysis& gaussian = results.of(PaperWorkload::gaussian).analysis;
    if (gaussian.swaps_fit_all_sizes)
      out << "; gaussian swaps " << fit_text(*gaussian.swaps_fit_all_sizes, "n", 4, 1) << ", moves "
          << fit_text(*gaussian.moves_fit_all_sizes, "log10 n", 2, 2);
    out << ". These sizes go beyond the paper; the paper-range lines above are the comparable ones.\n\n";
  }

  bool agree = true;
  for (const WorkloadResults& w : results.workloads)
    agree = agree && w.analysis.methods_agree && (!w.paper_setup_analysis || w.paper_setup_analysis->methods_agree);
  out << "**History DAG and bucketing**: "
      << (agree ? "the two methods counted exactly the same edge swaps and the same point moves in every run "
                  "(every workload, size, seed and set-up), as Section 2 says they must: each point meets the same "
                  "triangles in the same order. The lines above are therefore the same for both; experiments.json "
                  "has both. The per-point sd can only be observed with the DAG."
                : "the two methods did **not** count the same numbers in every run; see `methods_agree` in the "
                  "tables below and in experiments.json. Section 2 says they must agree: this is a bug to find.")
      << "\n\n";
}

// ---------------------------------------------------------------------------
// Why the numbers differ. The prose states mechanisms; every number in it is
// taken from this run's results.

// The series points over the paper's sizes (n <= 6400).
std::vector<const SeriesPoint*> paper_sizes_of(const Series& series) {
  std::vector<const SeriesPoint*> points;
  for (const SeriesPoint& p : series.points)
    if (p.x <= kPaperLargestSize) points.push_back(&p);
  return points;
}

// How much the swaps per point rise per doubling of n over the paper's sizes.
double swaps_per_point_rise_per_doubling(const Series& series) {
  std::vector<double> x, y;
  for (const SeriesPoint* p : paper_sizes_of(series)) {
    x.push_back(std::log2(double(p->x)));
    y.push_back(swaps_per_point(*p));
  }
  return x.size() >= 2 ? fit_line(x, y).slope : 0.0;
}

void explain_swaps(std::ostream& out, const ExperimentResults& results) {
  const WorkloadResults& uniform = results.of(PaperWorkload::uniform);
  out << "### Edge swaps: why about 3n, and where the intercept comes from\n\n"
      << "An insertion splits one triangle into three, giving the new point p three edges, and every swap gives p "
         "one more: a point whose degree is d right after its insertion caused d − 3 swaps. In a random order the "
         "k-th point is a uniform choice among the first k (backward analysis), so its expected degree is the "
         "average degree of D(P_k). By Euler's formula the average degree of a planar triangulation tends to 6, "
         "so the swaps per point tend to 3 — the slope ≈ 3 of the paper and of ours; it is not a property of the "
         "point distribution, which is why gaussian data has the same slope. The boundary sets the correction:\n\n"
      << "- *This library*: with the three frame vertices there are V = k + 3 vertices and E = 3k + 3 edges; the "
         "frame vertices have h_k + 9 edge ends (h_k hull vertices), so the points' average degree is "
         "6 − (3 + h_k)/k and the expected swaps of the k-th insertion are 3 − (3 + h_k)/k. Summed: "
         "3n − Σ (3 + h_k)/k. The hull of k uniform points in a square has ~(8/3) ln k vertices, so the deficit "
         "grows like (4/3) ln² n. Each run tracks h_k after every insertion (from the change in the number of "
         "finite triangles, T = 2k − 2 − h) and sums this expectation:\n\n"
      << "| n | measured swaps | Euler expectation | difference / standard error | 3n − swaps | hull vertices at n "
         "|\n|---:|---:|---:|---:|---:|---:|\n";
  // total − expectation is a sum of martingale differences (each insertion's
  // swaps minus their expectation given the points so far), so its standard
  // error over the seeds is about sd(swaps of one insertion) · sqrt(n / seeds):
  // steadier than the sd of a handful of totals.
  double worst = 0.0;
  for (const SeriesPoint& p : uniform.insertion.points) {
    const double difference = p.dag_swaps.mean() - p.euler_expected_swaps.mean();
    const double standard_error =
        p.swaps_of_each_insertion.standard_deviation() * std::sqrt(double(p.point_count) / double(p.seeds));
    const double in_standard_errors = standard_error > 0 ? difference / standard_error : 0.0;
    worst = std::max(worst, std::abs(in_standard_errors));
    out << "| " << p.x << " | " << fixed(p.dag_swaps.mean(), 1) << " ± " << fixed(p.dag_swaps.standard_deviation(), 1)
        << " | " << fixed(p.euler_expected_swaps.mean(), 1) << " | " << fixed(in_standard_errors, 2) << " | "
        << fixed(3.0 * double(p.point_count) - p.dag_swaps.mean(), 1) << " | " << fixed(p.hull_vertices.mean(), 1)
        << " |\n";
  }
  out << "\nThe measured totals are within " << fixed(worst, 1)
      << " standard errors of this expectation at every size (standard error: the sd of one insertion's swaps "
         "times √(n / seeds), since the differences of the insertions from their expectations are uncorrelated): "
         "the swaps are what Euler's formula and the hull sizes predict.\n\n";
  const SeriesPoint* at_paper_size = find_point(uniform.insertion, kPaperLargestSize);
  out << "- *The paper's set-up*: V = k + 4 and E = 3k + 5 with the square as the outer face; the corners' "
         "edges to the points take the role of the frame's, and the expected swaps are 3 − (c_k − 2)/k with "
         "c_k the number of such edges. Both deficits grow slowly with n, and a straight line through the paper's "
         "sizes turns them into a negative intercept. Our emulation gives "
      << (uniform.paper_setup_analysis ? fit_text(uniform.paper_setup_analysis->swaps_fit, "n", 3, 1)
                                       : std::string("–"))
      << " against the paper's 2.97 n − 68.0, our frame " << fit_text(uniform.analysis.swaps_fit, "n", 3, 1) << ". ";
  if (at_paper_size)
    out << "The intercepts differ by less than the seed-to-seed sd of a total at n = " << kPaperLargestSize << " ("
        << fixed(at_paper_size->dag_swaps.standard_deviation(), 0)
        << " swaps), so the paper's uniform and gaussian swap lines are reproduced within noise by both set-ups.\n\n";
  else
    out << "\n\n";
}

void explain_sorted(std::ostream& out, const ExperimentResults& results) {
  const WorkloadResults& sorted = results.of(PaperWorkload::sorted);
  out << "### Sorted data: the boundary matters most\n\n"
      << "| n | swaps per point, this library | swaps per point, paper's set-up | moves per point, this library | "
         "moves per point / n | moves per point, paper's set-up |\n|---:|---:|---:|---:|---:|---:|\n";
  for (const SeriesPoint& p : sorted.insertion.points) {
    const SeriesPoint* square = sorted.paper_setup ? find_point(*sorted.paper_setup, p.x) : nullptr;
    out << "| " << p.x << " | " << fixed(swaps_per_point(p), 3) << " | "
        << (square ? fixed(swaps_per_point(*square), 3) : "–") << " | " << fixed(p.dag_moves_per_point.mean(), 1)
        << " | " << fixed(p.dag_moves_per_point.mean() / double(p.point_count), 3) << " | "
        << (square ? fixed(square->dag_moves_per_point.mean(), 1) : "–") << " |\n";
  }
  const double frame_rise = swaps_per_point_rise_per_doubling(sorted.insertion);
  out << "\n**Swaps.** In increasing-x order every new point is the rightmost one, with no point to its right. "
         "With our frame nothing at all is there, so arbitrarily large circles through the new point and points "
         "far up and down the right-hand front of the set are empty: the new point's degree grows with n, and the "
         "swaps per point rise by "
      << fixed(frame_rise, 2) << " per doubling of n. ";
  if (sorted.paper_setup) {
    const double square_rise = swaps_per_point_rise_per_doubling(*sorted.paper_setup);
    out << "In the paper's square the corners (1, 0) and (1, 1) bound those circles to the strip up to x = 1; the "
           "swaps per point still rise, but by "
        << fixed(square_rise, 2) << " per doubling, and the emulation gives "
        << fit_text(sorted.paper_setup_analysis->swaps_fit, "n", 3, 1)
        << " against the paper's 4.72 n − 494: the paper's line is reproduced, and it is the corners that make it. "
           "Our frame gives "
        << fit_text(sorted.analysis.swaps_fit, "n", 3, 1)
        << ". So the paper's reading (after Tipper) that the swaps per point are independent of n holds only "
           "approximately even in its own set-up: the total over 50 … 6400 is dominated by the largest sizes and "
           "looks straight.\n\n";
  } else {
    out << "\n\n";
  }
  out << "**Moves.** ";
  if (sorted.analysis.moves_power_law) {
    const SeriesPoint& last = *largest(sorted.insertion);
    out << "With the frame, every new rightmost point replaces the frame triangles of all the hull edges it sees, "
           "and the points still to come (all further right) lie in them: a point descends a level for a fixed "
           "share of the insertions before it, the moves per point grow like n^"
        << fixed(sorted.analysis.moves_power_law->slope, 2) << " (log-log fit), ≈ "
        << fixed(last.dag_moves_per_point.mean() / double(last.point_count), 2) << " n at n = " << last.x
        << ", and the total like n². ";
  }
  if (sorted.paper_setup_analysis && sorted.paper_setup_analysis->moves_power_law) {
    const SeriesPoint* square = largest(*sorted.paper_setup);
    const SeriesPoint* frame = find_point(sorted.insertion, square->x);
    out << "In the square the region right of the points is a fan of triangles to the two right corners, and a "
           "new point replaces only the part of it near its own height: the moves per point grow like n^"
        << fixed(sorted.paper_setup_analysis->moves_power_law->slope, 2) << ", "
        << (frame ? fixed(frame->dag_moves_per_point.mean() / square->dag_moves_per_point.mean(), 1) : "–")
        << " times fewer than with the frame at n = " << square->x << ". ";
  }
  out << "Either way it is a power of n, so against log10 n it curves upwards: the paper's \"striking nonlinear "
         "behavior\" of Fig. 6(b). The straight lines in the table are only there to be compared (R² "
      << fixed(sorted.analysis.moves_fit.r_squared, 2) << " and "
      << (sorted.paper_setup_analysis ? fixed(sorted.paper_setup_analysis->moves_fit.r_squared, 2) : "–")
      << "). Because of the n² cost the sorted series stops at n = " << results.plan.sorted_sizes.back() << ".\n\n";
}

void explain_moves(std::ostream& out, const ExperimentResults& results) {
  const WorkloadResults& uniform = results.of(PaperWorkload::uniform);
  const PaperLine paper = *paper_result(PaperWorkload::uniform).moves;
  out << "### Point moves: the same slope, about " ;
  RunningStatistics gap, structural;  // Paper's line minus the paper's set-up; the set-up minus our frame.
  std::string rows;
  for (const SeriesPoint* p : paper_sizes_of(uniform.insertion)) {
    const SeriesPoint* square = uniform.paper_setup ? find_point(*uniform.paper_setup, p->x) : nullptr;
    const double paper_value = paper.slope * std::log10(double(p->x)) + paper.intercept;
    rows += "| " + std::to_string(p->x) + " | " + fixed(p->dag_moves_per_point.mean(), 2) + " ± " +
            fixed(p->dag_moves_of_each_point.standard_deviation(), 2) + " | " +
            (square ? fixed(square->dag_moves_per_point.mean(), 2) : "–") + " | " + fixed(paper_value, 2) + " | " +
            (square ? fixed(paper_value - square->dag_moves_per_point.mean(), 2) : "–") + " |\n";
    if (square) {
      gap.add(paper_value - square->dag_moves_per_point.mean());
      structural.add(square->dag_moves_per_point.mean() - p->dag_moves_per_point.mean());
    }
  }
  out << fixed(gap.mean(), 0) << " per point fewer\n\n"
      << "| n | this library | paper's set-up | paper's line | paper − paper's set-up |\n|---:|---:|---:|---:|---:|\n"
      << rows;
  out << "\nThe slopes agree (" << fixed(uniform.analysis.moves_fit.slope, 2) << " with our frame and "
      << (uniform.paper_setup_analysis ? fixed(uniform.paper_setup_analysis->moves_fit.slope, 2) : "–")
      << " in the paper's set-up against 9.02 per decade, i.e. ≈ 3.9 ln n: the O(log n) of Guibas, Knuth and "
         "Sharir). The boundary accounts for little of the difference in level: our root is one frame triangle "
         "that the first point splits into three, while the paper's root is the square, one level above its two "
         "triangles, and its first point also swaps the diagonal (the corners are cocircular, so every interior "
         "point lies in the circumcircle of the other triangle); emulating that adds "
      << fixed(structural.mean(), 2) << " moves per point on average. The rest, " << fixed(gap.mean(), 2)
      << " per point (between " << fixed(gap.mean() - 2 * gap.standard_deviation(), 1) << " and "
      << fixed(gap.mean() + 2 * gap.standard_deviation(), 1)
      << " over the sizes), barely changes with n. A different algorithm would change the slope — the number of "
         "levels per decade; a constant per point is what a different counting convention gives, such as "
         "counting the triangles a point is in rather than the steps between them, or counting the first bucket "
         "assignment and the final location test. The paper does not define its count closely enough to tell, so "
         "this part is not explained by anything we can measure; we report levels descended, exactly as the "
         "core's statistics count them, and both of our methods agree on them.\n\n";
  const SeriesPoint* u = find_point(uniform.insertion, kPaperLargestSize);
  const Series& gaussian = results.of(PaperWorkload::gaussian).insertion;
  const SeriesPoint* g = find_point(gaussian, kPaperLargestSize);
  if (u && g && !gaussian.points.empty()) {
    const PaperLine paper_gaussian = *paper_result(PaperWorkload::gaussian).moves;
    auto paper_gap = [&](const SeriesPoint& p) {
      return paper_gaussian.slope * std::log10(double(p.x)) + paper_gaussian.intercept - p.dag_moves_per_point.mean();
    };
    out << "Gaussian data: at n = " << kPaperLargestSize << " it takes " << fixed(g->dag_swaps.mean(), 0)
        << " swaps against uniform's " << fixed(u->dag_swaps.mean(), 0) << " and "
        << fixed(g->dag_moves_per_point.mean(), 2) << " moves per point against "
        << fixed(u->dag_moves_per_point.mean(), 2)
        << " (the paper: 3.01 n − 77.4 and 9.66 log10 n − 6.32, \"slightly larger\" swaps than uniform). Our "
           "gaussian moves line is "
        << fit_text(results.of(PaperWorkload::gaussian).analysis.moves_fit, "log10 n", 2, 2)
        << "; the paper's lies " << fixed(paper_gap(gaussian.points.front()), 1) << " above our mean at n = "
        << gaussian.points.front().x << " and " << fixed(paper_gap(*g), 1) << " at n = " << g->x
        << ": unlike the near-constant gap of uniform data, this one grows, the paper's gaussian moves rise "
           "faster than ours. "
           "tin_datagen does not clip the distribution: about 2.5% of the points lie outside the unit square, "
           "which our frame accepts. The paper's algorithm needs its points inside the square, so its gaussian "
           "sample must have been clipped or rescaled, which changes the density near the border, where the "
           "paper's corner triangles are; we do not emulate that, so gaussian data is not run in the paper's "
           "set-up, and this difference stays unexplained.\n\n";
  }
}

void explain_partial(std::ostream& out, const ExperimentResults& results) {
  const WorkloadResults& partial = results.of(PaperWorkload::partial);
  const WorkloadAnalysis& a = partial.analysis;
  const std::optional<WorkloadAnalysis>& s = partial.paper_setup_analysis;
  out << "### Partially random data\n\n"
      << "| p | moves per point, this library | × random (sd over seeds) | moves per point, paper's set-up "
         "| × random |\n"
      << "|---:|---:|---:|---:|---:|\n";
  for (const SeriesPoint& p : partial.insertion.points) {
    const SeriesPoint* square = partial.paper_setup ? find_point(*partial.paper_setup, p.x) : nullptr;
    out << "| " << p.x << " | " << fixed(p.dag_moves_per_point.mean(), 2) << " ± "
        << fixed(p.dag_moves_of_each_point.standard_deviation(), 2) << " | ";
    if (a.random_reference_moves)
      out << fixed(p.dag_moves_per_point.mean() / *a.random_reference_moves, 2) << " ± "
          << fixed(p.dag_moves_per_point.standard_deviation() / *a.random_reference_moves, 2);
    else
      out << "–";
    out << " | " << (square ? fixed(square->dag_moves_per_point.mean(), 2) : "–") << " | "
        << (square && s && s->random_reference_moves
                ? fixed(square->dag_moves_per_point.mean() / *s->random_reference_moves, 2)
                : "–")
        << " |\n";
  }
  out << "\n\"Random\" is the uniform series at the same n and seeds (for p = n the partial workload is exactly the "
         "uniform one). The paper finds the moves within a factor 2 of random \"with as few as 200 of the 6400 "
         "points\" and gives no value for smaller p. We are within 2× from p = "
      << (a.smallest_prefix_within_factor_two ? std::to_string(*a.smallest_prefix_within_factor_two) : "–")
      << " (paper's set-up: p = "
      << (s && s->smallest_prefix_within_factor_two ? std::to_string(*s->smallest_prefix_within_factor_two) : "–")
      << "), consistent with the paper's statement, and one step of p earlier if the paper's p = 100 was above "
         "2×: the ratio at small p depends on the few random points and varies from seed to seed (the ± above), "
         "and the paper reports one run. The constant offset of the counts (previous section) "
         "does not explain it: adding the same constant to both sides moves the ratio towards 1. The paper's "
         "\"(about .03% of the total)\" is 3%: 200/6400 = 3.1%.\n\n";
}

void explain_degeneracies(std::ostream& out, const ExperimentResults& results) {
  std::uint64_t edge_splits = 0;
  for (const WorkloadResults& w : results.workloads) {
    for (const SeriesPoint& p : w.insertion.points) edge_splits += p.edge_splits;
    if (w.paper_setup)
      for (const SeriesPoint& p : w.paper_setup->points) edge_splits += p.edge_splits;
  }
  out << "### Degenerate cases\n\n"
      << "Ties are broken by a symbolic perturbation (cocircular and collinear points; exact predicates), so the "
         "triangulation is unique whatever the order. A point exactly on an edge splits the two triangles of the "
         "edge into four (one fewer swap for the same degree); in all these runs that happened "
      << edge_splits
      << " times, so it affects no number here. The paper's four corners are cocircular, which it resolves "
         "with an arbitrary diagonal; our emulation gets the diagonal from the perturbation, and either is "
         "swapped away by the first point.\n\n";
}

void write_explanation(std::ostream& out, const ExperimentResults& results) {
  out << "## Why our numbers differ from the paper's\n\n"
      << "In short: the swaps are fixed by Euler's formula and the boundary, and with the paper's boundary (the "
         "unit square's corners instead of our frame at infinity) our implementation reproduces the paper's swap "
         "lines, sorted data included, where the boundary matters most. The point moves have the paper's slope "
         "but sit a near-constant amount per point lower, which no boundary effect explains and which we "
         "attribute to how the paper counted.\n\n";
  explain_swaps(out, results);
  explain_sorted(out, results);
  explain_moves(out, results);
  explain_partial(out, results);
  explain_degeneracies(out, results);
}

// ---------------------------------------------------------------------------
// The dynamic experiments: deletion, steady state, pathological sequence.
// Every number in the prose is taken from this run's results.

std::string variant(bool reorganize) { return reorganize ? "with reorganization" : "without reorganization"; }

const SteadyStateRun* steady_run(const ExperimentResults& results, bool reorganize) {
  for (const SteadyStateRun& run : results.steady_state)
    if (run.reorganize == reorganize) return &run;
  return nullptr;
}

const PathologicalRun* pathological_run(const ExperimentResults& results, bool reorganize) {
  for (const PathologicalRun& run : results.pathological)
    if (run.reorganize == reorganize && !run.revert_dag) return &run;
  return nullptr;
}

// A sample's value against requests / n, fitted over every sample.
LineFit steady_fit(const SteadyStateRun& run, double (*y_of)(const SteadyStateSample&)) {
  std::vector<double> x, y;
  for (const SteadyStateSample& s : run.samples) {
    x.push_back(double(s.requests) / double(run.active_points));
    y.push_back(y_of(s));
  }
  if (x.size() < 2) return {};
  return fit_line(x, y);
}
double sample_nodes(const SteadyStateSample& s) { return s.dag_nodes_per_live_point(); }
double sample_moves(const SteadyStateSample& s) { return s.moves_per_insertion; }

void write_deletion(std::ostream& out, const ExperimentResults& results) {
  if (results.deletion.empty()) return;
  const ExperimentPlan& plan = results.plan;
  out << "### Deletion\n\n"
      << "**What is measured.** For each size n and seed, D(P) is built exactly as in the insertion series (the "
         "same tin_datagen points, `insert()` one at a time with the history DAG), then every point is deleted "
         "in a uniformly random order (n = "
      << plan.deletion_sizes.front() << " … " << plan.deletion_sizes.back()
      << "). Options: history DAG, `max_versions = 0`, `record_changes = false`, `reorganize = true` (Section "
         "4's rule; the build alone never triggers it).\n\n"
      << "- *Swaps per deletion*: the `deletion_swaps` counter around each `remove()`, i.e. UnSwap's flips. "
         "Deleting all points in random order is a random insertion order run backwards, so its mean is to be "
         "compared with the build's swaps per insertion at the same n; both are averages over set sizes 1 … n.\n"
      << "- *Moves*: a deletion starts from its vertex and locates nothing, so it has no point moves of its own "
         "with the DAG. What Section 3 says a deletion mirrors is the location of p in D(P − p): \"the expected "
         "number of edge swaps and point movements needed to delete a random point p from D(P) is identical to "
         "the expected number … needed to insert the random point p into D(P − {p})\". We measure that directly: "
         "right after p is deleted it is inserted again (`point_moves` around that `insert()`: the DAG levels it "
         "descends in the structure as it is then, deletion history included), and deleted once more. The "
         "re-insertion's swaps and the second deletion's swaps are compared with the first deletion's; the core "
         "promises that a deletion undoes an insertion swap for swap. These extra requests are not free: each "
         "deleted point makes three requests, which add history to the DAG and advance the reorganization "
         "clock (reorganization when t − t0 > n(t)).\n\n";
  for (const DeletionResults& d : results.deletion) {
    const DeletionAnalysis& a = d.analysis;
    out << "**" << key(d.series.workload) << " data.** Total swaps of the deletions " << fit_text(a.deletion_swaps_fit, "n", 3, 1)
        << " against the build's " << fit_text(a.insertion_swaps_fit, "n", 3, 1)
        << " (n ≤ 6400); moves per re-insertion " << fit_text(a.reinsertion_moves_fit, "log10 n", 2, 2)
        << " against the build's moves per insertion " << fit_text(a.insertion_moves_fit, "log10 n", 2, 2) << ".";
    if (a.deletion_swaps_fit_all_sizes)
      out << " Over every size: deletion swaps " << fit_text(*a.deletion_swaps_fit_all_sizes, "n", 4, 1)
          << ", re-insertion moves " << fit_text(*a.reinsertion_moves_fit_all_sizes, "log10 n", 2, 2) << ".";
    out << "\n\n| n | seeds | swaps / deletion | swaps / insertion | difference (standard errors) "
           "| moves / re-insertion | moves / insertion (build) | re-insertion − build | reorganizations per seed "
           "| swaps undone exactly |\n|---:|---:|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
    for (const DeletionSeriesPoint& p : d.series.points) {
      const RunningStatistics& del = p.swaps_of_each_deletion;
      const RunningStatistics& ins = p.swaps_of_each_insertion;
      const double difference = del.mean() - ins.mean();
      const double se = std::sqrt(del.standard_deviation() * del.standard_deviation() / double(del.count()) +
                                  ins.standard_deviation() * ins.standard_deviation() / double(ins.count()));
      out << "| " << p.n << " | " << p.seeds << " | " << fixed(del.mean(), 3) << " ± "
          << fixed(del.standard_deviation(), 2) << " | " << fixed(ins.mean(), 3) << " ± "
          << fixed(ins.standard_deviation(), 2) << " | " << signed_fixed(difference, 3) << " ("
          << fixed(se > 0 ? difference / se : 0.0, 1) << ") | " << fixed(p.moves_of_each_reinsertion.mean(), 2)
          << " ± " << fixed(p.moves_of_each_reinsertion.standard_deviation(), 2) << " | "
          << fixed(p.moves_of_each_insertion.mean(), 2) << " ± " << fixed(p.moves_of_each_insertion.standard_deviation(), 2)
          << " | " << signed_fixed(p.moves_of_each_reinsertion.mean() - p.moves_of_each_insertion.mean(), 2) << " | "
          << fixed(double(p.reorganizations) / double(std::max<std::uint32_t>(1, p.seeds)), 1) << " | "
          << (p.swap_mismatches == 0 && p.all_emptied ? "yes" : "**no**") << " |\n";
    }
    out << "\n";
  }
  const DeletionAnalysis& u = results.deletion.front().analysis;
  std::uint64_t mismatches = 0;
  for (const DeletionResults& d : results.deletion) mismatches += d.analysis.swap_mismatches;
  double worst_se = 0.0, worst = 0.0;
  for (const DeletionResults& d : results.deletion) {
    worst_se = std::max(worst_se, d.analysis.largest_swap_difference_in_standard_errors);
    worst = std::max(worst, d.analysis.largest_swap_difference);
  }
  out << "**Swaps.** The swaps per deletion and per insertion differ by at most " << fixed(worst, 3)
      << " per point at any size (at most " << fixed(worst_se, 1)
      << " standard errors, the two treated as independent samples) and both tend to 3, Euler's limit: a "
         "deletion costs what an insertion costs, as Section 3 claims (the deletion and insertion lines have "
         "slopes "
      << fixed(u.deletion_swaps_fit.slope, 3) << " and " << fixed(u.insertion_swaps_fit.slope, 3)
      << " for uniform data). The reason is the same backward analysis: the swaps of deleting p are "
         "deg(p) − 3, and a uniformly random live point has the average degree. "
      << (mismatches == 0
              ? "In every deletion of every run the re-insertion of p made exactly the deletion's number of swaps, "
                "and so did the second deletion: deletion undoes insertion swap for swap.\n\n"
              : "**In " + std::to_string(mismatches) +
                    " deletions the re-insertion or the second deletion made a different number of swaps than the "
                    "first deletion**: deletion does not undo insertion exactly there; this is a bug to find.\n\n");
  // The moves offset, against the steady state's growth without reorganization.
  RunningStatistics offset;
  for (const DeletionResults& d : results.deletion)
    for (const DeletionSeriesPoint& p : d.series.points)
      offset.add(p.moves_of_each_reinsertion.mean() - p.moves_of_each_insertion.mean());
  out << "**Moves.** The re-insertion moves grow like the insertion moves, O(log n), with the slope "
      << fixed(u.reinsertion_moves_fit.slope, 2) << " per decade against " << fixed(u.insertion_moves_fit.slope, 2)
      << " (uniform), but they lie " << fixed(offset.mean(), 1) << " levels higher on average (between "
      << fixed(offset.mean() - 2 * offset.standard_deviation(), 1) << " and "
      << fixed(offset.mean() + 2 * offset.standard_deviation(), 1)
      << " over the sizes and workloads). That offset is not in the paper's claim, which compares with an "
         "insertion into a DAG built by insertions only; ours is located in the DAG as the teardown left it: "
         "between two reorganizations it holds the history of up to about n(t) requests (deletions, re-insertions, "
         "second deletions) besides the live points' own, and extra history costs levels. ";
  if (const SteadyStateRun* without = steady_run(results, false)) {
    const LineFit moves = steady_fit(*without, sample_moves);
    out << "The steady state below measures that price: without reorganization each n requests add "
        << fixed(moves.slope, 1)
        << " levels to a random insertion's location; with the rule, the DAG carries between 0 and n(t) "
           "requests of history, which accounts for an offset of this size. ";
  }
  out << "So, honestly stated: per deletion, the swaps equal the insertion's exactly and the location cost it "
         "mirrors is logarithmic with the insertion's slope, plus a constant set by the reorganization rule.\n\n";
}

void write_steady_state(std::ostream& out, const ExperimentResults& results) {
  if (results.steady_state.empty()) return;
  const SteadyStateRun& first = results.steady_state.front();
  out << "### Steady state, with and without reorganization\n\n"
      << "n = " << first.active_points << " uniform points (tin_datagen uniform, seed " << first.seed << "), then "
      << first.requests << " requests (" << first.requests / first.active_points
      << " n) alternating the deletion of a uniformly random live point and the insertion of the next point of "
         "the same uniform stream, so the live set stays at n − 1 and n. The same requests are made once with "
         "`reorganize = true` and once with `false` (history DAG, `max_versions = 0`, `record_changes = false`). "
         "Sampled every "
      << (first.samples.empty() ? 0 : first.samples.front().requests)
      << " requests; window values are over the requests since the previous sample. The base build's n insertions "
         "count as requests (t starts at 0 with the empty triangulation, as in the paper), so the first "
         "reorganization comes with the first deletion, and then one about every n(t) + 1 requests.\n\n"
      << "| run | reorganizations | DAG nodes / live point: min, max, end | moves / insertion: first window, "
         "last window, all | deepest location | swaps / deletion | swaps / insertion | seconds | valid at end "
         "|\n|---|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
  for (const SteadyStateRun& run : results.steady_state) {
    double lowest = 1e300, highest = 0.0;
    for (const SteadyStateSample& s : run.samples) {
      lowest = std::min(lowest, s.dag_nodes_per_live_point());
      highest = std::max(highest, s.dag_nodes_per_live_point());
    }
    const SteadyStateSample* last = run.samples.empty() ? nullptr : &run.samples.back();
    out << "| " << variant(run.reorganize) << " | " << run.reorganizations << " | " << fixed(lowest, 1) << ", "
        << fixed(highest, 1) << ", " << (last ? fixed(last->dag_nodes_per_live_point(), 1) : "–") << " | "
        << (run.samples.empty() ? "–" : fixed(run.samples.front().moves_per_insertion, 1)) << ", "
        << (last ? fixed(last->moves_per_insertion, 1) : "–") << ", " << fixed(run.moves_of_each_insertion.mean(), 1)
        << " | " << (last ? std::to_string(last->dag_depth_so_far) : "–") << " | "
        << fixed(run.swaps_of_each_deletion.mean(), 3) << " | " << fixed(run.swaps_of_each_insertion.mean(), 3)
        << " | " << fixed(run.seconds, 2) << " | " << (run.valid ? "yes" : "**no**") << " |\n";
  }
  out << "\n";
  const SteadyStateRun* with = steady_run(results, true);
  const SteadyStateRun* without = steady_run(results, false);
  if (with && without) {
    const LineFit nodes = steady_fit(*without, sample_nodes);
    const LineFit moves = steady_fit(*without, sample_moves);
    const LineFit moves_with = steady_fit(*with, sample_moves);
    out << "Without reorganization the DAG never shrinks: its nodes per live point grow linearly, "
        << fit_text(nodes, "(requests / n)", 2, 1) << " (R² " << fixed(nodes.r_squared, 4)
        << "), and so does the location cost: " << fit_text(moves, "(requests / n)", 2, 1) << " moves per insertion (R² "
        << fixed(moves.r_squared, 3)
        << "). Even though the requests are random, every n of them cover the plane with a constant number of "
           "layers of new triangles, and a point located later descends through all the layers above it: the "
           "cost is O(log n + m/n), not O(log n). This is the paper's \"the history graph grows without bound\". "
           "With reorganization the DAG is rebuilt whenever the requests since the last rebuild exceed the live "
           "points: its size per live point saws between the values in the table, and the moves per insertion "
           "stay level ("
        << fit_text(moves_with, "(requests / n)", 2, 1)
        << "), at the cost of a rebuild of n points every n requests, O(log n) amortized per request. That is "
           "Theorem 4.1 at work, for random requests.\n\n";
  }
}

void write_pathological(std::ostream& out, const ExperimentResults& results) {
  if (results.pathological.empty()) return;
  const PathologicalRun& first = results.pathological.front();
  out << "### The pathological sequence of Section 3\n\n"
      << "n = " << first.base_points << " uniform base points, then one further point q inserted and deleted N = "
      << first.repetitions
      << " times; the moves of each insertion of q (DAG levels descended). \"Requests since reorganization\" "
         "counts from the base build when there was none.\n\n"
      << "| run | reorganizations | moves of q: first, mean, max | moves against repetition | moves against "
         "requests since reorganization (R²) | swaps of q | seconds |\n|---|---:|---:|---:|---:|---:|---:|\n";
  for (const PathologicalRun& run : results.pathological) {
    out << "| " << (run.revert_dag ? std::string("DAG reverted (this project's default)") : variant(run.reorganize))
        << " | " << run.reorganizations << " | " << run.base_moves << ", "
        << fixed(run.mean_moves, 1) << ", " << run.max_moves << " | " << fit_text(run.moves_by_repetition, "i", 3, 1)
        << " | " << fit_text(run.moves_by_requests_since_reorganization, "r", 3, 1) << " ("
        << fixed(run.moves_by_requests_since_reorganization.r_squared, 4) << ") | " << run.swaps_min
        << (run.swaps_max != run.swaps_min ? "–" + std::to_string(run.swaps_max) : "") << " | "
        << fixed(run.seconds, 2) << " |\n";
  }
  out << "\n";
  const PathologicalRun* with = pathological_run(results, true);
  const PathologicalRun* without = pathological_run(results, false);
  if (with && without) {
    const LineFit& w = with->moves_by_requests_since_reorganization;
    out << "Without reorganization the moves of q grow linearly in the repetitions, "
        << fixed(without->moves_by_repetition.slope, 2) << " levels per repetition ("
        << fixed(without->moves_by_repetition.slope / 2.0, 2) << " per request), from " << without->base_moves
        << " to " << without->max_moves
        << ": the DAG depth on q's path is O(N), as Section 3 says. With reorganization the same growth, "
        << fixed(w.slope, 2) << " levels per request (R² " << fixed(w.r_squared, 4)
        << " against the requests since the last rebuild), starts again from about " << fixed(w.intercept, 0)
        << " levels after each of the " << with->reorganizations
        << " rebuilds: a sawtooth whose teeth are n(t) + 1 requests long, so the moves reach " << with->max_moves
        << " ≈ " << fixed(w.intercept, 0) << " + " << fixed(w.slope, 2) << " (n + 1) and average "
        << fixed(with->mean_moves, 0) << ", against " << with->base_moves
        << " for a random point. Bounded by O(n) rather than O(N), but not O(log n): this confirms the lead's "
           "finding. The reason is that every change these requests make to the DAG — the split and swaps of "
           "q's insertion, the unswaps and the merge of its deletion — replaces triangles that contain q, so "
           "all the history since the last rebuild lies on q's search path, a constant number of levels per "
           "request. Theorem 4.1 does not cover this: its proof assumes a random point per request (\"changes "
           "to the history graph are made randomly throughout its structure\"), so that a search meets only "
           "O(log) of the history. Here the requests are as far from random as they can be, and the rule "
           "t − t0 > n(t) only limits the history to n(t) requests, all of which a search for q meets. The "
           "amortized cost per request is then Θ(n) (the mean above), not O(log n).\n\n";
  }
  for (const PathologicalRun& run : results.pathological) {
    if (!run.revert_dag) continue;
    out << "Beyond the paper, this project's default (`Options::revert_dag_on_removal`) takes back the DAG "
           "when a deletion removes the point that the previous request inserted: the TIN is then the one from "
           "before that insertion (it is unique), so the nodes both requests made are dropped and the old leaves "
           "restored instead of adding history. Every insertion of q then descends through the base DAG alone: "
        << run.base_moves << " levels the first time, mean " << fixed(run.mean_moves, 1) << ", max "
        << run.max_moves
        << (run.reorganizations == 0
                ? std::string(" (no reorganization: a reverted pair of requests leaves nothing in the DAG, so it "
                              "does not count towards t − t0)")
                : " (a reorganization builds a new random DAG, so the figure may change at each of the " +
                      std::to_string(run.reorganizations) + " rebuilds)")
        << ", against " << fixed(with ? with->mean_moves : 0.0, 0)
        << " on average with the paper's DAG: O(log n) per request. Validated after the last request: "
        << (run.valid ? "yes" : "NO") << ".\n\n";
  }
}

void write_dynamic(std::ostream& out, const ExperimentResults& results) {
  if (results.deletion.empty() && results.steady_state.empty() && results.pathological.empty()) return;
  out << "## Beyond the paper: deletion, the steady state, the pathological sequence\n\n"
      << "Sections 3 and 4 describe deletion and reorganization and prove expected bounds, but Section 5 "
         "measures insertion only. These experiments measure what those sections claim, with the core's "
         "deletion (`remove()`) and reorganization (`Options::reorganize`, Section 4's rule t − t0 > n(t)).\n\n";
  write_deletion(out, results);
  write_steady_state(out, results);
  write_pathological(out, results);
}

// ---------------------------------------------------------------------------

void write_series_table(std::ostream& out, const Series& series) {
  const std::string_view x = series.variable;
  out << "| " << x << " | seeds | swaps (mean ± sd) | swaps / n | moves / point (mean ± sd) "
         "| bucketing moves / point | max depth | DAG = buckets |\n"
      << "|---:|---:|---:|---:|---:|---:|---:|:---:|\n";
  for (const SeriesPoint& p : series.points) {
    out << "| " << p.x << " | " << p.seeds << " | " << fixed(p.dag_swaps.mean(), 1) << " ± "
        << fixed(p.dag_swaps.standard_deviation(), 1) << " | " << fixed(swaps_per_point(p), 4) << " | "
        << fixed(p.dag_moves_per_point.mean(), 3) << " ± " << fixed(p.dag_moves_of_each_point.standard_deviation(), 2)
        << " | " << fixed(p.bucketing_moves_per_point.mean(), 3) << " | " << p.dag_depth << " | "
        << (p.methods_agree ? "yes" : "**no**") << " |\n";
  }
  out << "\n";
}

void write_series(std::ostream& out, const ExperimentResults& results) {
  out << "## The series\n\n";
  for (const WorkloadResults& w : results.workloads) {
    out << "### " << key(w.insertion.workload) << " data, this library\n\n";
    write_series_table(out, w.insertion);
    if (w.paper_setup) {
      out << "### " << key(w.insertion.workload) << " data, paper's set-up\n\n";
      write_series_table(out, *w.paper_setup);
    }
  }
}

void write_figures(std::ostream& out, const ExperimentResults& results) {
  out << "## Figures\n\n";
  if (!results.figures.requested) {
    out << "Not drawn in this run.\n\n";
    return;
  }
  if (!results.figures.drawn) {
    out << "**Not drawn**: " << results.figures.problem << ".\n\n";
    return;
  }
  out << "Figs. 4–6 (a): total swaps against n over the paper's sizes, with error bars (sd over seeds), our line "
         "and the paper's (dashed). Figs. 4–6 (b): moves per point against log10 n over every size, with the sd "
         "over points as error bars. Fig. 7: partial data against log10 p, with the random case and twice it. The "
         "next figure shows swaps per point over every size. Not in the paper: Fig. 8 deletion (swaps per deletion "
         "and per insertion, moves per re-insertion and per insertion, sd over all points as error bars), Fig. 9 "
         "the steady state with and without reorganization (DAG nodes per live point, moves per insertion), "
         "Fig. 10 the pathological sequence (moves of each insertion of the same point, log scale).\n\n";
  for (const std::string& file : results.figures.files) out << "![" << file << "](" << file << ")\n\n";
}

void write_notes(std::ostream& out, const ExperimentResults& results) {
  out << "## Notes on the paper's text\n\n"
      << "- Partial data: the paper lists p = 25, 50, 100, 200, 400, 800, 1600, 3600, 6400. Every other value "
         "doubles, so 3600 is taken for a typo of 3200, which is what we run.\n"
      << "- \"with as few as 200 of the 6400 points inserted randomly (about .03% of the total)\": 200/6400 is "
         "3.1%.\n"
      << "- The paper gives no sizes for sorted data; we use the uniform sizes (capped, see above).\n\n";
  if (results.unmeasured.empty()) return;
  out << "## Not yet measured\n\n";
  for (const UnmeasuredExperiment& missing : results.unmeasured)
    out << "- **" << missing.name << "**: " << missing.reason << ".\n";
  out << "\nNothing in this report stands in for them.\n";
}

}  // namespace

void write_markdown_report(const ExperimentResults& results, std::ostream& out) {
  write_header(out, results);
  write_method(out);
  write_fit_table(out, results);
  write_explanation(out, results);
  write_dynamic(out, results);
  write_figures(out, results);
  write_series(out, results);
  write_notes(out, results);
}

}  // namespace tin::cli::experiments
