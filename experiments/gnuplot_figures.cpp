#include "gnuplot_figures.hpp"

#include <sys/wait.h>  // WIFEXITED: std::system runs gnuplot through the POSIX shell.

#include <cmath>
#include <cstdlib>
#include <ostream>
#include <sstream>
#include <string>
#include <vector>

#include "paper_reference.hpp"
#include "tin_io/atomic_file.hpp"
#include "tin_io/number_format.hpp"

namespace tin::cli::experiments {

namespace {

namespace fs = std::filesystem;
using tin::io::format_double;

std::string data_file_name(const Series& series) {
  return std::string(workload_key(series.workload)) +
         (series.setup == BoundarySetup::unit_square_corners ? "_paper_setup" : "") + ".dat";
}

// The paper's set-up as a third set of points, when it was run.
std::string paper_setup_plot(const WorkloadResults& results, const char* using_columns) {
  if (!results.paper_setup) return "";
  return ", \\\n     '" + data_file_name(*results.paper_setup) + "' using " + using_columns +
         " with points pt 8 ps 1.4 lc rgb '#1b9e77' title \"paper's set-up (unit-square corners)\"";
}

// Columns, 1-based as gnuplot counts them.
constexpr const char* kDataColumns =
    "# 1 x (n, or p for partial)  2 log10 x  3 dag swaps mean  4 dag swaps sd (seeds)\n"
    "# 5 bucketing swaps mean  6 dag moves/point mean  7 dag moves/point sd (points)\n"
    "# 8 bucketing moves/point mean  9 swaps per point (dag)\n";

void write_data(std::ostream& out, const Series& series) {
  out << "# " << workload_key(series.workload) << ", insertion"
      << (series.setup == BoundarySetup::unit_square_corners ? ", paper's unit-square set-up" : "")
      << ", written by tin experiments\n"
      << kDataColumns;
  for (const SeriesPoint& p : series.points) {
    out << p.x << ' ' << format_double(std::log10(double(p.x))) << ' ' << format_double(p.dag_swaps.mean()) << ' '
        << format_double(p.dag_swaps.standard_deviation()) << ' ' << format_double(p.bucketing_swaps.mean()) << ' '
        << format_double(p.dag_moves_per_point.mean()) << ' '
        << format_double(p.dag_moves_of_each_point.standard_deviation()) << ' '
        << format_double(p.bucketing_moves_per_point.mean()) << ' '
        << format_double(p.dag_swaps.mean() / double(p.point_count)) << '\n';
  }
}

std::string line_expression(double slope, double intercept) {
  return "(" + format_double(slope) + ")*x + (" + format_double(intercept) + ")";
}

std::string temporary_name(const std::string& png) { return "." + png + ".tmp"; }

struct Figure {
  std::string png;
  std::string commands;  // Everything after "set output".
};

// (a): total swaps against n over the paper's sizes, our line and the paper's.
Figure swaps_figure(const WorkloadResults& results, const std::string& number) {
  const Series& series = results.insertion;
  const std::string key(workload_key(series.workload));
  const std::string data = data_file_name(series);
  const LineFit& fit = results.analysis.swaps_fit;
  std::ostringstream gp;
  gp << "set title 'Fig. " << number << "a: " << key << " data, total edge swaps'\n"
     << "set xlabel 'n'\nset ylabel 'total edge swaps'\nset key top left\nset xrange [0:" << kPaperLargestSize * 21 / 20
     << "]\nset autoscale y\n"
     << "plot '" << data << "' using 1:($1 <= " << kPaperLargestSize
     << " ? $3 : 1/0):4 with yerrorbars pt 7 lc rgb '#1f4e9a' title 'history DAG (mean, sd over seeds)', \\\n"
     << "     '' using 1:($1 <= " << kPaperLargestSize
     << " ? $5 : 1/0) with points pt 2 ps 1.6 lc rgb '#d95f02' title 'bucketing'"
     << paper_setup_plot(results, "1:3") << ", \\\n"
     << "     [0:" << kPaperLargestSize << "] " << line_expression(fit.slope, fit.intercept)
     << " lw 2 lc rgb '#1f4e9a' title sprintf('fit %.3fn %+.1f', " << format_double(fit.slope) << ", "
     << format_double(fit.intercept) << ")";
  if (const auto paper = paper_result(series.workload).swaps)
    gp << ", \\\n     [0:" << kPaperLargestSize << "] " << line_expression(paper->slope, paper->intercept)
       << " dt 2 lw 2 lc rgb '#666666' title 'paper " << format_double(paper->slope) << "n "
       << format_double(paper->intercept) << "'";
  gp << "\n";
  return {"fig" + number + "a_" + key + "_swaps.png", gp.str()};
}

// (b): moves per point against log10 n, sd over points as error bars.
Figure moves_figure(const WorkloadResults& results, const std::string& number) {
  const Series& series = results.insertion;
  const std::string key(workload_key(series.workload));
  const std::string data = data_file_name(series);
  const LineFit& fit = results.analysis.moves_fit;
  std::ostringstream gp;
  gp << "set title 'Fig. " << number << "b: " << key << " data, point moves per point'\n"
     << "set xlabel 'log10 n'\nset ylabel 'point moves per point'\nset key top left\n"
     << "set xrange [1.5:*]\nset yrange [0:*]\n"
     << "plot '" << data << "' using 2:6:7 with yerrorbars pt 7 lc rgb '#1f4e9a' "
     << "title 'history DAG (mean, sd over points)', \\\n"
     << "     '' using 2:8 with points pt 2 ps 1.6 lc rgb '#d95f02' title 'bucketing'"
     << paper_setup_plot(results, "2:6") << ", \\\n"
     << "     " << line_expression(fit.slope, fit.intercept) << " lw 2 lc rgb '#1f4e9a' "
     << "title sprintf('fit (n <= " << kPaperLargestSize << ") %.2f log10 n %+.2f', " << format_double(fit.slope)
     << ", " << format_double(fit.intercept) << ")";
  if (const auto paper = paper_result(series.workload).moves)
    gp << ", \\\n     " << line_expression(paper->slope, paper->intercept)
       << " dt 2 lw 2 lc rgb '#666666' title 'paper " << format_double(paper->slope) << " log10 n "
       << format_double(paper->intercept) << "'";
  gp << "\n";
  return {"fig" + number + "b_" + key + "_moves.png", gp.str()};
}

// Fig. 7: partial data, moves per point against log10 p, with the fully
// random case (uniform data of the same size) and twice it as references.
Figure partial_figure(const WorkloadResults& results) {
  const std::string data = data_file_name(results.insertion);
  const double reference = results.analysis.random_reference_moves.value_or(0.0);
  const std::uint64_t n = results.insertion.points.empty() ? 0 : results.insertion.points.front().point_count;
  std::ostringstream gp;
  gp << "set title 'Fig. 7: partially random data (n = " << n << "), point moves per point'\n"
     << "set xlabel 'log10 p (points inserted in random order first)'\nset ylabel 'point moves per point'\n"
     << "set key top right\nset xrange [*:*]\nset logscale y\nset autoscale y\n"
     << "plot '" << data << "' using 2:6:7 with yerrorbars pt 7 lc rgb '#1f4e9a' "
     << "title 'history DAG (mean, sd over points)', \\\n"
     << "     '' using 2:8 with points pt 2 ps 1.6 lc rgb '#d95f02' title 'bucketing'"
     << paper_setup_plot(results, "2:6");
  if (results.analysis.random_reference_moves)
    gp << ", \\\n     " << format_double(reference) << " lw 2 lc rgb '#1b9e77' title 'random order (uniform, n = " << n
       << ")', \\\n     " << format_double(kPaperPartialFactor * reference)
       << " dt 2 lw 2 lc rgb '#666666' title '2 x random'";
  gp << "\nunset logscale y\n";
  return {"fig7_partial_moves.png", gp.str()};
}

// Not in the paper: swaps per point over every size: the limit 3 of random
// orders, and the growth of sorted ones in both set-ups.
Figure swaps_per_point_figure(const ExperimentResults& results) {
  const WorkloadResults& sorted = results.of(PaperWorkload::sorted);
  std::ostringstream gp;
  gp << "set title 'Edge swaps per inserted point, every size run'\n"
     << "set xlabel 'n'\nset ylabel 'total edge swaps / n'\nset key top left\nset logscale x\n"
     << "set xrange [*:*]\nset autoscale y\n"
     << "plot 'uniform.dat' using 1:9 with linespoints pt 7 title 'uniform', \\\n"
     << "     'gaussian.dat' using 1:9 with linespoints pt 5 title 'gaussian', \\\n"
     << "     'sorted.dat' using 1:9 with linespoints pt 9 title 'sorted', \\\n";
  if (sorted.paper_setup)
    gp << "     '" << data_file_name(*sorted.paper_setup)
       << "' using 1:9 with linespoints pt 8 title \"sorted, paper's set-up\", \\\n";
  gp << "     3 dt 2 lc rgb '#666666' title '3 (Euler)'\n"
     << "unset logscale x\n";
  return {"swaps_per_point_all_sizes.png", gp.str()};
}

// --- The dynamic experiments (not in the paper) -----------------------------------

std::string deletion_data_name(const DeletionSeries& series) {
  return "deletion_" + std::string(workload_key(series.workload)) + ".dat";
}
std::string variant_suffix(bool reorganize) { return reorganize ? "reorganize" : "no_reorganize"; }
std::string steady_data_name(const SteadyStateRun& run) { return "steady_state_" + variant_suffix(run.reorganize) + ".dat"; }
std::string pathological_data_name(const PathologicalRun& run) { return "pathological_" + pathological_key(run) + ".dat"; }

void write_deletion_data(std::ostream& out, const DeletionSeries& series) {
  out << "# " << workload_key(series.workload) << ", deletion of every point in random order, written by tin experiments\n"
      << "# 1 n  2 log10 n  3 swaps/deletion mean  4 sd (pooled)  5 swaps/insertion mean  6 sd (pooled)\n"
      << "# 7 moves/re-insertion mean  8 sd (pooled)  9 moves/insertion mean  10 sd (pooled)\n"
      << "# 11 total deletion swaps mean  12 sd (seeds)  13 reorganizations (summed over seeds)\n";
  for (const DeletionSeriesPoint& p : series.points)
    out << p.n << ' ' << format_double(std::log10(double(p.n))) << ' ' << format_double(p.swaps_of_each_deletion.mean())
        << ' ' << format_double(p.swaps_of_each_deletion.standard_deviation()) << ' '
        << format_double(p.swaps_of_each_insertion.mean()) << ' '
        << format_double(p.swaps_of_each_insertion.standard_deviation()) << ' '
        << format_double(p.moves_of_each_reinsertion.mean()) << ' '
        << format_double(p.moves_of_each_reinsertion.standard_deviation()) << ' '
        << format_double(p.moves_of_each_insertion.mean()) << ' '
        << format_double(p.moves_of_each_insertion.standard_deviation()) << ' '
        << format_double(p.deletion_swaps_total.mean()) << ' '
        << format_double(p.deletion_swaps_total.standard_deviation()) << ' ' << p.reorganizations << '\n';
}

void write_steady_data(std::ostream& out, const SteadyStateRun& run) {
  out << "# steady state " << (run.reorganize ? "with" : "without") << " reorganization, n = " << run.active_points
      << ", " << run.requests << " requests, written by tin experiments\n"
      << "# 1 requests  2 requests / n  3 live points  4 DAG nodes  5 DAG nodes per live point\n"
      << "# 6 moves per insertion (window mean)  7 deepest location of the window  8 dag_depth so far\n"
      << "# 9 reorganizations so far\n";
  for (const SteadyStateSample& s : run.samples)
    out << s.requests << ' ' << format_double(double(s.requests) / double(run.active_points)) << ' ' << s.live_points
        << ' ' << s.dag_nodes << ' ' << format_double(s.dag_nodes_per_live_point()) << ' '
        << format_double(s.moves_per_insertion) << ' ' << s.window_max_moves << ' ' << s.dag_depth_so_far << ' '
        << s.reorganizations << '\n';
}

void write_pathological_data(std::ostream& out, const PathologicalRun& run) {
  out << "# pathological sequence " << pathological_title(run) << ", n = "
      << run.base_points << ", N = " << run.repetitions << ", written by tin experiments\n"
      << "# 1 repetition  2 moves of q's insertion  3 requests since the last reorganization  4 DAG nodes\n";
  for (std::size_t i = 0; i < run.moves.size(); ++i)
    out << i + 1 << ' ' << run.moves[i] << ' ' << run.requests_since_reorganization[i] << ' ' << run.dag_nodes[i]
        << '\n';
}

Figure deletion_swaps_figure(const ExperimentResults& results) {
  std::ostringstream gp;
  gp << "set title 'Deletion (not in the paper): edge swaps per deletion and per insertion'\n"
     << "set xlabel 'n (every point deleted in random order; insertion: the build of the same points)'\n"
     << "set ylabel 'edge swaps per point (mean, sd over all points)'\nset key bottom right\nset logscale x\n"
     << "set xrange [*:*]\nset yrange [0:5]\nplot ";
  const char* colours[] = {"#1f4e9a", "#d95f02"};
  for (std::size_t i = 0; i < results.deletion.size(); ++i) {
    const std::string data = deletion_data_name(results.deletion[i].series);
    const std::string key(workload_key(results.deletion[i].series.workload));
    const double shift = 1.0 + 0.03 * double(2 * i);
    gp << (i ? ", \\\n     " : "") << "'" << data << "' using ($1*" << format_double(shift)
       << "):3:4 with yerrorbars pt 7 lc rgb '" << colours[i % 2] << "' title '" << key << ", deletion', \\\n"
       << "     '' using ($1*" << format_double(shift + 0.03) << "):5:6 with yerrorbars pt 6 lc rgb '"
       << colours[i % 2] << "' title '" << key << ", insertion'";
  }
  gp << ", \\\n     3 dt 2 lc rgb '#666666' title '3 (Euler)'\nunset logscale x\n";
  return {"fig8a_deletion_swaps.png", gp.str()};
}

Figure deletion_moves_figure(const ExperimentResults& results) {
  std::ostringstream gp;
  gp << "set title 'Deletion (not in the paper): DAG point moves of re-inserting p into D(P - p)'\n"
     << "set xlabel 'log10 n'\nset ylabel 'point moves per point (mean, sd over all points)'\nset key top left\n"
     << "set xrange [*:*]\nset yrange [0:*]\nplot ";
  const char* colours[] = {"#1f4e9a", "#d95f02"};
  for (std::size_t i = 0; i < results.deletion.size(); ++i) {
    const std::string data = deletion_data_name(results.deletion[i].series);
    const std::string key(workload_key(results.deletion[i].series.workload));
    const double shift = 0.02 * double(2 * i);
    gp << (i ? ", \\\n     " : "") << "'" << data << "' using ($2+" << format_double(shift)
       << "):7:8 with yerrorbars pt 7 lc rgb '" << colours[i % 2] << "' title '" << key
       << ", re-insertion after deletion', \\\n"
       << "     '' using ($2+" << format_double(shift + 0.02) << "):9:10 with yerrorbars pt 6 lc rgb '"
       << colours[i % 2] << "' title '" << key << ", insertion (the build)'";
  }
  gp << "\n";
  return {"fig8b_deletion_moves.png", gp.str()};
}

std::string variant_title(bool reorganize) { return reorganize ? "with reorganization" : "without reorganization"; }

Figure steady_figure(const ExperimentResults& results, bool moves) {
  const std::uint64_t n = results.steady_state.empty() ? 0 : results.steady_state.front().active_points;
  std::ostringstream gp;
  gp << "set title 'Steady state (n = " << n << ", alternating random deletion and uniform insertion): "
     << (moves ? "point moves per insertion" : "history DAG size") << "'\n"
     << "set xlabel 'requests / n'\nset ylabel '"
     << (moves ? "point moves per insertion (window mean; thin: deepest of the window)" : "DAG nodes per live point")
     << "'\nset key top left\nset xrange [0:*]\nset yrange [0:*]\nplot ";
  const char* colours[] = {"#1b9e77", "#d95f02"};
  for (std::size_t i = 0; i < results.steady_state.size(); ++i) {
    const SteadyStateRun& run = results.steady_state[i];
    gp << (i ? ", \\\n     " : "") << "'" << steady_data_name(run) << "' using 2:" << (moves ? 6 : 5)
       << " with linespoints pt 7 ps 0.6 lw 2 lc rgb '" << colours[i % 2] << "' title '" << variant_title(run.reorganize)
       << "'";
    if (moves)
      gp << ", \\\n     '' using 2:7 with lines lw 1 dt 3 lc rgb '" << colours[i % 2] << "' title '"
         << variant_title(run.reorganize) << ", deepest'";
  }
  gp << "\n";
  return {moves ? "fig9b_steady_state_moves.png" : "fig9a_steady_state_dag_size.png", gp.str()};
}

Figure pathological_figure(const ExperimentResults& results) {
  const PathologicalRun* first = results.pathological.empty() ? nullptr : &results.pathological.front();
  const char* colours[] = {"#1b9e77", "#d95f02", "#7570b3"};
  // Top: every run; bottom: the runs with reorganization alone (the paper's
  // sawtooth and the reverted DAG's flat line) on a log scale.
  std::ostringstream gp;
  gp << "set multiplot layout 2,1 title 'Section 3 pathological sequence: one point inserted and deleted N times (n = "
     << (first ? first->base_points : 0) << ")'\nunset title\n"
     << "set xlabel 'repetition'\nset ylabel 'moves of the insertion (DAG levels)'\nset key top left\n"
     << "set xrange [0:*]\nset yrange [0:*]\nplot ";
  for (std::size_t i = 0; i < results.pathological.size(); ++i) {
    const PathologicalRun& run = results.pathological[i];
    gp << (i ? ", \\\n     " : "") << "'" << pathological_data_name(run) << "' using 1:2 with lines lw 2 lc rgb '"
       << colours[i % 3] << "' title '" << pathological_title(run) << "'";
  }
  gp << "\n";
  bool first_zoomed = true;
  for (std::size_t i = 0; i < results.pathological.size(); ++i) {
    const PathologicalRun& run = results.pathological[i];
    if (!run.reorganize) continue;
    // Log scale: the sawtooth reaches about 2n, the reverted DAG stays near log n.
    gp << (first_zoomed ? "set logscale y\nset yrange [1:*]\nplot " : ", \\\n     ") << "'" << pathological_data_name(run)
       << "' using 1:2 with lines lw 2 lc rgb '" << colours[i % 3] << "' title '" << pathological_title(run)
       << " (log scale)'";
    first_zoomed = false;
  }
  if (!first_zoomed) gp << "\n";
  gp << "unset multiplot\n";
  return {"fig10_pathological_moves.png", gp.str()};
}

std::vector<Figure> all_figures(const ExperimentResults& results) {
  std::vector<Figure> figures;
  const std::pair<PaperWorkload, const char*> numbered[] = {
      {PaperWorkload::uniform, "4"}, {PaperWorkload::gaussian, "5"}, {PaperWorkload::sorted, "6"}};
  for (const auto& [workload, number] : numbered) {
    figures.push_back(swaps_figure(results.of(workload), number));
    figures.push_back(moves_figure(results.of(workload), number));
  }
  figures.push_back(partial_figure(results.of(PaperWorkload::partial)));
  figures.push_back(swaps_per_point_figure(results));
  if (!results.deletion.empty()) {
    figures.push_back(deletion_swaps_figure(results));
    figures.push_back(deletion_moves_figure(results));
  }
  if (!results.steady_state.empty()) {
    figures.push_back(steady_figure(results, /*moves=*/false));
    figures.push_back(steady_figure(results, /*moves=*/true));
  }
  if (!results.pathological.empty()) figures.push_back(pathological_figure(results));
  return figures;
}

void write_script(std::ostream& gp, const std::vector<Figure>& figures) {
  gp << "# The figures of tin experiments (Kao-Mount-Saalfeld, Section 5, Figs. 4-7; Figs. 8-10:\n"
     << "# deletion, steady state and the pathological sequence, which the paper did not measure).\n"
     << "# Redraw with: gnuplot figures.gp (in this directory). PNGs are drawn under\n"
     << "# temporary names; tin experiments renames them when gnuplot succeeds.\n"
     << "if (strstrt(GPVAL_TERMINALS, 'pngcairo') > 0) {\n"
     << "  set terminal pngcairo size 900,650 enhanced font 'sans,11'\n"
     << "} else {\n"
     << "  set terminal png size 900,650\n"
     << "}\n"
     << "set grid\nset bars small\n";
  for (const Figure& figure : figures) {
    gp << "\nset output '" << temporary_name(figure.png) << "'\n" << figure.commands;
  }
  gp << "\nset output\n";
}

std::string shell_quoted(const std::string& text) {
  std::string quoted = "'";
  for (char c : text) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

int shell_status(const std::string& command) {
  const int status = std::system(command.c_str());
  return status != -1 && WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void remove_temporaries(const fs::path& directory, const std::vector<Figure>& figures) {
  std::error_code ignored;
  for (const Figure& figure : figures) fs::remove(directory / temporary_name(figure.png), ignored);
}

}  // namespace

FigureOutcome draw_figures(const ExperimentResults& results, const fs::path& directory) {
  FigureOutcome outcome;
  outcome.requested = true;
  for (const WorkloadResults& workload : results.workloads)
    for (const Series* series : {&workload.insertion, workload.paper_setup ? &*workload.paper_setup : nullptr})
      if (series)
        tin::io::write_file_atomically(directory / data_file_name(*series),
                                       [&](std::ostream& out) { write_data(out, *series); });
  for (const DeletionResults& deletion : results.deletion)
    tin::io::write_file_atomically(directory / deletion_data_name(deletion.series),
                                   [&](std::ostream& out) { write_deletion_data(out, deletion.series); });
  for (const SteadyStateRun& run : results.steady_state)
    tin::io::write_file_atomically(directory / steady_data_name(run),
                                   [&](std::ostream& out) { write_steady_data(out, run); });
  for (const PathologicalRun& run : results.pathological)
    tin::io::write_file_atomically(directory / pathological_data_name(run),
                                   [&](std::ostream& out) { write_pathological_data(out, run); });
  const std::vector<Figure> figures = all_figures(results);
  tin::io::write_file_atomically(directory / "figures.gp", [&](std::ostream& out) { write_script(out, figures); });

  if (shell_status("command -v gnuplot >/dev/null 2>&1") != 0) {
    outcome.problem = "gnuplot not found on the PATH: install gnuplot (Debian: apt-get install gnuplot-nox) "
                      "to draw the figures; the data and " + (directory / "figures.gp").string() + " are written";
    return outcome;
  }
  const int status = shell_status("cd " + shell_quoted(directory.string()) + " && gnuplot figures.gp");
  if (status != 0) {
    remove_temporaries(directory, figures);
    outcome.problem = "gnuplot failed on " + (directory / "figures.gp").string() + " (exit status " +
                      std::to_string(status) + ", its messages are above)";
    return outcome;
  }
  for (const Figure& figure : figures) {
    std::error_code error;
    fs::rename(directory / temporary_name(figure.png), directory / figure.png, error);
    if (error) {
      remove_temporaries(directory, figures);
      outcome.problem = "gnuplot did not produce " + figure.png + ": " + error.message();
      return outcome;
    }
    outcome.files.push_back(figure.png);
  }
  outcome.drawn = true;
  return outcome;
}

}  // namespace tin::cli::experiments
