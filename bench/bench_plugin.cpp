// tin-bench-plugin: the VTK filter vtkTerrainTIN against vtkDelaunay2D (the
// triangulator ParaView users have) on the same points in one run, and the
// latency of one point edit on a large TIN through the editing API, through
// a changed input and by a rebuild, plus the crossover where rebuilding a
// changed input beats editing it (the filter's RebuildFraction), and a
// selection of a tenth of the points removed one RemovePoint() at a time
// against one RemovePoints().
//
//   tin-bench-plugin [--quick] [--json PATH]
//
// --quick: 10^4 points for the comparison and 10^5 for the edits (seconds);
// the default adds vtkDelaunay2D at 10^5 (about 20 s) and edits at 10^6.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "vtkCellArray.h"
#include "vtkDelaunay2D.h"
#include "vtkFieldData.h"
#include "vtkIdList.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTerrainTIN.h"

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

vtkSmartPointer<vtkPolyData> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < vtkIdType(n); ++i) points->SetPoint(i, unit(random), unit(random), unit(random) * 0.1);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  return data;
}

vtkSmartPointer<vtkPolyData> grid_points(int side) {
  vtkNew<vtkPoints> points;
  points->SetDataTypeToDouble();
  for (int i = 0; i < side; ++i)
    for (int j = 0; j < side; ++j) points->InsertNextPoint(i, j, (i * 7 + j * 3) % 11);
  auto data = vtkSmartPointer<vtkPolyData>::New();
  data->SetPoints(points);
  return data;
}

// Points that at least one triangle uses.
vtkIdType used_points(vtkPolyData* mesh) {
  std::vector<char> used(mesh->GetNumberOfPoints(), 0);
  vtkIdType n = 0;
  vtkCellArray* polys = mesh->GetPolys();
  vtkNew<vtkIdList> ids;
  for (vtkIdType c = 0; c < polys->GetNumberOfCells(); ++c) {
    polys->GetCellAtId(c, ids);
    for (vtkIdType k = 0; k < ids->GetNumberOfIds(); ++k)
      if (!used[ids->GetId(k)]) used[ids->GetId(k)] = 1, ++n;
  }
  return n;
}

struct Json {
  std::string text = "{\n";
  void add(const std::string& key, double value) {
    char buffer[64];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    text += "  \"" + key + "\": " + buffer + ",\n";
  }
  std::string close() { return text.substr(0, text.size() - 2) + "\n}\n"; }
};

void compare_with_delaunay2d(const std::string& name, vtkPolyData* input, Json& json) {
  vtkNew<vtkTerrainTIN> ours;
  ours->SetInputData(input);
  ours->SetComputeSlopeAspect(false);  // vtkDelaunay2D computes none.
  auto start = Clock::now();
  ours->Update();
  const double ours_s = seconds_since(start);
  vtkNew<vtkDelaunay2D> theirs;
  theirs->SetInputData(input);
  start = Clock::now();
  theirs->Update();
  const double theirs_s = seconds_since(start);
  const vtkIdType n = input->GetNumberOfPoints();
  const vtkIdType our_cells = ours->GetOutput()->GetNumberOfCells();
  const vtkIdType their_cells = theirs->GetOutput()->GetNumberOfCells();
  std::printf("%-12s vtkTerrainTIN %8.3f s  vtkDelaunay2D %8.3f s  ratio %7.1fx | triangles %lld vs %lld, "
              "points used %lld vs %lld of %lld\n",
              name.c_str(), ours_s, theirs_s, theirs_s / ours_s, (long long)our_cells, (long long)their_cells,
              (long long)used_points(ours->GetOutput()), (long long)used_points(theirs->GetOutput()), (long long)n);
  json.add(name + "_ours_s", ours_s);
  json.add(name + "_delaunay2d_s", theirs_s);
  json.add(name + "_ratio", theirs_s / ours_s);
  json.add(name + "_ours_triangles", double(our_cells));
  json.add(name + "_delaunay2d_triangles", double(their_cells));
  json.add(name + "_delaunay2d_points_used", double(used_points(theirs->GetOutput())));
}

// One point edit on an n-point TIN, three ways, each followed by Update().
void edit_latency(std::size_t n, Json& json) {
  const auto input = uniform_points(n, 7);
  vtkNew<vtkTerrainTIN> filter;
  filter->SetIdArrayName("");
  filter->SetInputData(input);
  auto start = Clock::now();
  filter->Update();
  const double build_s = seconds_since(start);

  // Through the editing API: add a point, update; remove it, update.
  std::mt19937_64 random(3);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const int edits = 2000;
  start = Clock::now();
  for (int e = 0; e < edits; e += 2) {
    const std::string id = "edit" + std::to_string(e);
    filter->AddPoint(id.c_str(), unit(random), unit(random), 0.5);
    filter->Update();
    filter->RemovePoint(id.c_str());
    filter->Update();
  }
  const double api_s = seconds_since(start) / edits;

  // Through the pipeline: lines appended to the edit script property.
  std::string script;
  start = Clock::now();
  for (int e = 0; e < edits; e += 2) {
    const std::string id = "script" + std::to_string(e);
    script += "add " + id + " " + std::to_string(unit(random)) + " " + std::to_string(unit(random)) + " 0.5\n";
    filter->SetEditScript(script.c_str());
    filter->Update();
    script += "remove " + id + "\n";
    filter->SetEditScript(script.c_str());
    filter->Update();
  }
  const double script_s = seconds_since(start) / edits;

  // Through a changed input: one point moved in the input's array.
  const int input_edits = 10;
  start = Clock::now();
  for (int e = 0; e < input_edits; ++e) {
    input->GetPoints()->SetPoint(e, unit(random), unit(random), 0.5);
    input->GetPoints()->Modified();
    input->Modified();
    filter->Update();
  }
  const double input_s = seconds_since(start) / input_edits;

  std::printf("edits on %zu points: rebuild %.3f s | editing API %.3f ms per edit (with Update) | "
              "edit script %.3f ms per edit | changed input %.1f ms per edit | rebuild / API = %.0fx\n",
              n, build_s, api_s * 1e3, script_s * 1e3, input_s * 1e3, build_s / api_s);
  const std::string key = "edit_" + std::to_string(n);
  json.add(key + "_rebuild_s", build_s);
  json.add(key + "_api_ms", api_s * 1e3);
  json.add(key + "_script_ms", script_s * 1e3);
  json.add(key + "_changed_input_ms", input_s * 1e3);
}

// A tenth of an n-point TIN's points, numbered by an id array, removed
// through the editing API: one RemovePoint() each, against one
// RemovePoints() of them all (one version), each then one Update().
void selection_removal(std::size_t n, Json& json) {
  const auto input = uniform_points(n, 13);
  vtkNew<vtkIdTypeArray> numbers;
  numbers->SetName("PointNumber");
  numbers->SetNumberOfValues(static_cast<vtkIdType>(n));
  for (vtkIdType i = 0; i < vtkIdType(n); ++i) numbers->SetValue(i, i);
  input->GetPointData()->AddArray(numbers);
  std::vector<vtkIdType> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = vtkIdType(i);
  std::shuffle(order.begin(), order.end(), std::mt19937_64(5));
  vtkNew<vtkStringArray> ids;
  for (std::size_t k = 0; k < n / 10; ++k) ids->InsertNextValue(std::to_string(order[k]));
  double seconds[2], edit_seconds[2];  // With the Update, and the calls alone.
  vtkIdType points_left[2];
  for (int at_once = 0; at_once < 2; ++at_once) {
    vtkNew<vtkTerrainTIN> filter;
    filter->SetIdArrayName("PointNumber");
    filter->SetInputData(input);
    filter->Update();
    const auto start = Clock::now();
    if (at_once) {
      filter->RemovePoints(ids);
    } else {
      for (vtkIdType k = 0; k < ids->GetNumberOfValues(); ++k) filter->RemovePoint(ids->GetValue(k).c_str());
    }
    edit_seconds[at_once] = seconds_since(start);
    filter->Update();
    seconds[at_once] = seconds_since(start);
    points_left[at_once] = filter->GetNumberOfTINPoints();
  }
  std::printf("a tenth of %zu points removed, then Update(): one RemovePoint each %.3f s (the calls %.3f) | "
              "RemovePoints %.3f s (the call %.3f) | %.2fx (points left %lld and %lld)\n",
              n, seconds[0], edit_seconds[0], seconds[1], edit_seconds[1], seconds[0] / seconds[1],
              (long long)points_left[0], (long long)points_left[1]);
  const std::string key = "remove_tenth_" + std::to_string(n);
  json.add(key + "_one_each_s", seconds[0]);
  json.add(key + "_at_once_s", seconds[1]);
  json.add(key + "_ratio", seconds[0] / seconds[1]);
  json.add(key + "_one_each_calls_s", edit_seconds[0]);
  json.add(key + "_at_once_call_s", edit_seconds[1]);
}

// A changed input with k moved points: edited (RebuildFraction 1) against
// rebuilt (RebuildFraction 0).
void crossover(std::size_t n, Json& json) {
  std::printf("crossover on %zu points (k points of the input moved):\n", n);
  for (double fraction : {0.001, 0.01, 0.03, 0.1, 0.3}) {
    double seconds[2];
    for (int rebuild = 0; rebuild < 2; ++rebuild) {
      const auto input = uniform_points(n, 11);
      vtkNew<vtkTerrainTIN> filter;
      filter->SetRebuildFraction(rebuild ? 0.0 : 1.0);
      filter->SetInputData(input);
      filter->Update();
      std::mt19937_64 random(5);
      std::uniform_real_distribution<double> unit(0.0, 1.0);
      const vtkIdType k = vtkIdType(fraction * double(n));
      for (vtkIdType i = 0; i < k; ++i) input->GetPoints()->SetPoint(i * vtkIdType(n) / k, unit(random), unit(random), 0);
      input->GetPoints()->Modified();
      input->Modified();
      const auto start = Clock::now();
      filter->Update();
      seconds[rebuild] = seconds_since(start);
    }
    std::printf("  k/n = %5.3f: edited %.3f s, rebuilt %.3f s (%s)\n", fraction, seconds[0], seconds[1],
                seconds[0] < seconds[1] ? "editing wins" : "rebuilding wins");
    char key[64];
    std::snprintf(key, sizeof key, "crossover_%zu_%g", n, fraction);
    json.add(std::string(key) + "_edited_s", seconds[0]);
    json.add(std::string(key) + "_rebuilt_s", seconds[1]);
  }
}

}  // namespace

int main(int argc, char** argv) {
  bool quick = false;
  std::string json_path = "bench-plugin.json";
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--quick") quick = true;
    else if (arg == "--json" && i + 1 < argc) json_path = argv[++i];
    else {
      std::fprintf(stderr, "usage: tin-bench-plugin [--quick] [--json PATH]\n");
      return 2;
    }
  }
  Json json;
  compare_with_delaunay2d("uniform-1e4", uniform_points(10000, 1), json);
  compare_with_delaunay2d("grid-100", grid_points(100), json);
  if (!quick) compare_with_delaunay2d("uniform-1e5", uniform_points(100000, 2), json);
  edit_latency(quick ? 100000 : 1000000, json);
  crossover(100000, json);
  selection_removal(quick ? 100000 : 1000000, json);
  std::ofstream(json_path) << json.close();
  std::printf("wrote %s\n", json_path.c_str());
  return 0;
}
