// vtkTerrainTIN, the VTK filter: its output against CGAL's Delaunay
// triangulation, an input edited many times against fresh builds (and the
// statistics showing the work was incremental), the editing API with undo,
// and bad inputs that must leave the previous output in place.
#include <gtest/gtest.h>

#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <array>
#include <random>
#include <set>
#include <string>

#include "vtkCellArray.h"
#include "vtkCellArrayIterator.h"
#include "vtkCellData.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkIdTypeArray.h"
#include "vtkNew.h"
#include "vtkPointData.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkSmartPointer.h"
#include "vtkStringArray.h"
#include "vtkTerrainTIN.h"

#include "tin_io/geographic_frame.hpp"

namespace {

using XY = std::pair<double, double>;
using Triangle = std::array<XY, 3>;

Triangle canonical(Triangle t) {
  std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
  return t;
}

std::set<Triangle> triangles_of(vtkPolyData* mesh) {
  std::set<Triangle> result;
  vtkCellArray* polys = mesh->GetPolys();
  if (!polys) return result;
  const auto iterator = vtk::TakeSmartPointer(polys->NewIterator());
  for (iterator->GoToFirstCell(); !iterator->IsDoneWithTraversal(); iterator->GoToNextCell()) {
    vtkIdType n;
    const vtkIdType* ids;
    iterator->GetCurrentCell(n, ids);
    EXPECT_EQ(n, 3);
    Triangle t;
    for (int k = 0; k < 3; ++k) {
      double p[3];
      mesh->GetPoint(ids[k], p);
      t[k] = {p[0], p[1]};
    }
    result.insert(canonical(t));
  }
  return result;
}

std::set<Triangle> cgal_triangles(const std::vector<std::array<double, 3>>& points) {
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  CGAL::Delaunay_triangulation_2<Kernel> dt;
  for (const auto& p : points) dt.insert(Kernel::Point_2(p[0], p[1]));
  std::set<Triangle> result;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = {f->vertex(k)->point().x(), f->vertex(k)->point().y()};
    result.insert(canonical(t));
  }
  return result;
}

// A point set as a vtkPolyData, with an elevation array and, when asked, ids.
vtkSmartPointer<vtkPolyData> point_set(const std::vector<std::array<double, 3>>& points,
                                       const std::vector<std::string>& ids = {}) {
  auto data = vtkSmartPointer<vtkPolyData>::New();
  vtkNew<vtkPoints> xyz;
  xyz->SetDataTypeToDouble();
  vtkNew<vtkDoubleArray> elevation;
  elevation->SetName("Elevation");
  vtkNew<vtkStringArray> names;
  names->SetName("PointNumber");
  for (std::size_t i = 0; i < points.size(); ++i) {
    xyz->InsertNextPoint(points[i].data());
    elevation->InsertNextValue(points[i][2]);
    if (!ids.empty()) names->InsertNextValue(ids[i]);
  }
  data->SetPoints(xyz);
  data->GetPointData()->AddArray(elevation);
  if (!ids.empty()) data->GetPointData()->AddArray(names);
  return data;
}

double field(vtkPolyData* mesh, const char* name) {
  vtkDataArray* array = mesh->GetFieldData()->GetArray(name);
  return array ? array->GetTuple1(0) : -1;
}

std::vector<std::array<double, 3>> uniform_points(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 random(seed);
  std::uniform_real_distribution<double> unit(0.0, 1000.0);
  std::vector<std::array<double, 3>> points(n);
  for (auto& p : points) p = {unit(random), unit(random), unit(random) / 10};
  return points;
}

std::set<Triangle> fresh_output(vtkPolyData* input) {
  vtkNew<vtkTerrainTIN> fresh;
  fresh->SetInputData(input);
  fresh->Update();
  return triangles_of(fresh->GetOutput());
}

TEST(TerrainTINFilter, OutputIsCGALsDelaunayTriangulation) {
  const auto points = uniform_points(5000, 1);
  const auto input = point_set(points);
  for (int method : {vtkTerrainTIN::HISTORY_DAG, vtkTerrainTIN::WALK, vtkTerrainTIN::BUCKETING}) {
    vtkNew<vtkTerrainTIN> filter;
    filter->SetLocateMethod(method);
    filter->SetInputData(input);
    filter->Update();
    vtkPolyData* out = filter->GetOutput();
    EXPECT_EQ(triangles_of(out), cgal_triangles(points));
    // The input's points and data pass through: row i is input point i.
    ASSERT_EQ(out->GetNumberOfPoints(), vtkIdType(points.size()));
    for (vtkIdType i = 0; i < out->GetNumberOfPoints(); i += 97) {
      double p[3];
      out->GetPoint(i, p);
      EXPECT_EQ(p[0], points[i][0]);
      EXPECT_EQ(p[2], points[i][2]);
    }
    ASSERT_NE(out->GetPointData()->GetArray("Elevation"), nullptr);
    ASSERT_NE(out->GetCellData()->GetArray("Slope"), nullptr);
    EXPECT_EQ(out->GetCellData()->GetArray("Slope")->GetNumberOfTuples(), out->GetNumberOfCells());
    EXPECT_EQ(field(out, "TIN_Points"), 5000);
    EXPECT_EQ(field(out, "TIN_LastRebuilt"), 1);
    EXPECT_TRUE(filter->ValidateTIN());
  }
}

TEST(TerrainTINFilter, GridKeepsTheWholeHullAndEveryPoint) {
  std::vector<std::array<double, 3>> grid;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 30; ++j) grid.push_back({double(i), double(j), double(i * j % 7)});
  vtkNew<vtkTerrainTIN> filter;
  filter->SetInputData(point_set(grid));
  filter->Update();
  // 2n - 2 - h triangles: every point used, the hull complete.
  const vtkIdType n = 1200, hull = 2 * (40 + 30) - 4;
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 2 * n - 2 - hull);
  EXPECT_TRUE(filter->ValidateTIN());
}

TEST(TerrainTINFilter, EditedInputGivesFreshBuildsIncrementally) {
  for (bool with_ids : {true, false}) {
    std::mt19937_64 random(9);
    std::vector<std::array<double, 3>> points = uniform_points(3000, 2);
    std::vector<std::string> ids;
    for (std::size_t i = 0; i < points.size(); ++i) ids.push_back("P" + std::to_string(i));
    std::size_t next_id = points.size();
    vtkNew<vtkTerrainTIN> filter;
    if (with_ids) filter->SetIdArrayName("PointNumber");
    filter->SetInputData(point_set(points, ids));
    filter->Update();
    for (int round = 0; round < 40; ++round) {
      // Append, remove and move a few points (moves keep the id, change x, y, z).
      std::uniform_int_distribution<std::size_t> any(0, points.size() - 1);
      for (int k = 0; k < 3; ++k) {
        const auto fresh = uniform_points(1, 1000 + round * 10 + k)[0];
        points.push_back(fresh);
        ids.push_back("P" + std::to_string(next_id++));
      }
      const std::size_t gone = any(random);
      points.erase(points.begin() + gone);
      ids.erase(ids.begin() + gone);
      points[any(random)] = uniform_points(1, 5000 + round)[0];
      const auto input = point_set(points, ids);
      filter->SetInputData(input);
      filter->Update();
      vtkPolyData* out = filter->GetOutput();
      ASSERT_EQ(triangles_of(out), fresh_output(input)) << "round " << round;
      EXPECT_EQ(field(out, "TIN_LastRebuilt"), 0);
      if (with_ids) {
        EXPECT_EQ(field(out, "TIN_LastAdded"), 3);
        EXPECT_EQ(field(out, "TIN_LastRemoved"), 1);
        EXPECT_EQ(field(out, "TIN_LastMoved"), 1);
      } else {
        // Without ids a moved point is one removed and one added.
        EXPECT_EQ(field(out, "TIN_LastAdded"), 4);
        EXPECT_EQ(field(out, "TIN_LastRemoved"), 2);
      }
      EXPECT_EQ(field(out, "TIN_Points"), double(points.size()));
    }
    EXPECT_TRUE(filter->ValidateTIN());
    EXPECT_EQ(filter->GetVersion(), 40);
  }
}

TEST(TerrainTINFilter, EditingAPIWithUndoRedoAndRestore) {
  auto points = uniform_points(2000, 3);
  vtkNew<vtkTerrainTIN> filter;
  filter->SetIdArrayName("PointNumber");
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) ids.push_back(std::to_string(i));
  filter->SetInputData(point_set(points, ids));
  EXPECT_FALSE(filter->AddPoint("x", 1, 1, 1));  // No TIN before the first update.
  filter->Update();
  const auto original = triangles_of(filter->GetOutput());
  const vtkIdType start = filter->GetVersion();

  ASSERT_TRUE(filter->AddPoint("new", 500.5, 500.25, 7));
  filter->Update();
  EXPECT_EQ(field(filter->GetOutput(), "TIN_LastAdded"), 1);
  EXPECT_EQ(field(filter->GetOutput(), "TIN_LastRebuilt"), 0);
  ASSERT_TRUE(filter->RemovePoint("17"));
  ASSERT_TRUE(filter->MovePoint("18", 1.5, 2.5, 3));
  filter->Update();
  EXPECT_EQ(field(filter->GetOutput(), "TIN_LastMoved"), 1);
  auto edited = points;
  edited.push_back({500.5, 500.25, 7});
  edited[18] = {1.5, 2.5, 3};
  edited.erase(edited.begin() + 17);
  EXPECT_EQ(triangles_of(filter->GetOutput()), cgal_triangles(edited));
  EXPECT_EQ(filter->GetVersion(), start + 3);

  EXPECT_FALSE(filter->AddPoint("new", 1, 2, 3));         // The id is taken.
  EXPECT_FALSE(filter->AddPoint("other", 500.5, 500.25, 1));  // The point is taken.
  EXPECT_FALSE(filter->RemovePoint("nope"));
  EXPECT_EQ(filter->GetVersion(), start + 3);

  ASSERT_TRUE(filter->Undo());
  ASSERT_TRUE(filter->Undo());
  ASSERT_TRUE(filter->Undo());
  filter->Update();
  EXPECT_EQ(triangles_of(filter->GetOutput()), original);
  EXPECT_FALSE(filter->Undo());
  ASSERT_TRUE(filter->RestoreVersion(start + 3));
  filter->Update();
  EXPECT_EQ(triangles_of(filter->GetOutput()), cgal_triangles(edited));
  ASSERT_TRUE(filter->Undo());
  ASSERT_TRUE(filter->Redo());
  EXPECT_FALSE(filter->Redo());
  EXPECT_FALSE(filter->RestoreVersion(start + 4));
  EXPECT_TRUE(filter->ValidateTIN());
}

// A selection removed at once: one version, the TIN of the points left; an
// unknown or repeated id changes nothing.
TEST(TerrainTINFilter, RemovePointsIsOneVersionAndABadIdChangesNothing) {
  auto points = uniform_points(3000, 8);
  vtkNew<vtkTerrainTIN> filter;
  filter->SetIdArrayName("PointNumber");
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) ids.push_back(std::to_string(i));
  filter->SetInputData(point_set(points, ids));
  vtkNew<vtkStringArray> none_yet;
  none_yet->InsertNextValue("1");
  EXPECT_FALSE(filter->RemovePoints(none_yet));  // No TIN before the first update.
  filter->Update();
  const auto original = triangles_of(filter->GetOutput());
  const vtkIdType start = filter->GetVersion();

  vtkNew<vtkStringArray> selection;
  std::vector<bool> gone(points.size(), false);
  std::mt19937_64 random(4);
  while (selection->GetNumberOfValues() < 400) {
    const std::size_t i = random() % points.size();
    if (!gone[i]) gone[i] = true, selection->InsertNextValue(ids[i]);
  }
  vtkNew<vtkStringArray> unknown, repeated;
  for (vtkIdType k = 0; k < 10; ++k) unknown->InsertNextValue(selection->GetValue(k)), repeated->InsertNextValue(selection->GetValue(k));
  unknown->InsertNextValue("nope");
  repeated->InsertNextValue(selection->GetValue(3));
  EXPECT_FALSE(filter->RemovePoints(unknown));
  EXPECT_FALSE(filter->RemovePoints(repeated));
  EXPECT_EQ(filter->GetVersion(), start);
  EXPECT_EQ(filter->GetNumberOfTINPoints(), vtkIdType(points.size()));

  ASSERT_TRUE(filter->RemovePoints(selection));
  filter->Update();
  EXPECT_EQ(filter->GetVersion(), start + 1);
  EXPECT_EQ(field(filter->GetOutput(), "TIN_LastRemoved"), 400);
  EXPECT_EQ(field(filter->GetOutput(), "TIN_LastRebuilt"), 0);
  std::vector<std::array<double, 3>> left;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (!gone[i]) left.push_back(points[i]);
  EXPECT_EQ(triangles_of(filter->GetOutput()), cgal_triangles(left));
  EXPECT_TRUE(filter->ValidateTIN());
  ASSERT_TRUE(filter->Undo());
  filter->Update();
  EXPECT_EQ(triangles_of(filter->GetOutput()), original);
}

TEST(TerrainTINFilter, EditScriptAppliesOnceAndABadLineChangesNothing) {
  auto points = uniform_points(500, 4);
  vtkNew<vtkTerrainTIN> filter;
  filter->SetInputData(point_set(points));
  filter->SetEditScript("add A 10 10 1\nadd B 20 20 2\n");
  filter->Update();
  EXPECT_EQ(field(filter->GetOutput(), "TIN_Points"), 502);
  filter->Modified();
  filter->Update();  // The same script again: nothing new.
  EXPECT_EQ(field(filter->GetOutput(), "TIN_Points"), 502);
  // Lines appended to the applied script apply on their own.
  filter->SetEditScript("add A 10 10 1\nadd B 20 20 2\nremove A\n");
  filter->Update();
  EXPECT_EQ(field(filter->GetOutput(), "TIN_Points"), 501);
  const auto before = triangles_of(filter->GetOutput());
  const vtkIdType version = filter->GetVersion();
  filter->SetEditScript("add C 30 30 3\nremove nobody\n");
  filter->Update();
  EXPECT_EQ(filter->GetVersion(), version);
  EXPECT_EQ(triangles_of(filter->GetOutput()), before);
}

TEST(TerrainTINFilter, BadInputKeepsThePreviousOutput) {
  auto points = uniform_points(800, 5);
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < points.size(); ++i) ids.push_back(std::to_string(i));
  vtkNew<vtkTerrainTIN> filter;
  filter->SetIdArrayName("PointNumber");
  filter->SetInputData(point_set(points, ids));
  filter->Update();
  const auto good = triangles_of(filter->GetOutput());
  ASSERT_EQ(good.size(), filter->GetOutput()->GetNumberOfCells());
  const vtkIdType version = filter->GetVersion();

  auto nan_points = points;
  nan_points[5][1] = std::nan("");
  auto duplicate_ids = ids;
  duplicate_ids[7] = duplicate_ids[3];
  const std::vector<vtkSmartPointer<vtkPolyData>> bad{point_set(nan_points, ids), point_set(points, duplicate_ids),
                                                      point_set(points)};  // The last lacks the id array.
  for (const auto& input : bad) {
    filter->SetInputData(input);
    filter->Update();  // Reports an error (vtkErrorMacro) and fails the request.
    EXPECT_EQ(triangles_of(filter->GetOutput()), good);
    EXPECT_EQ(filter->GetVersion(), version);
  }
  EXPECT_EQ(filter->GetErrorCode(), 0);  // The filter's own state is sound.
}

TEST(TerrainTINFilter, DuplicatesKeepTheFirstOrFail) {
  std::vector<std::array<double, 3>> points{{0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}, {1, 0, 9}};
  vtkNew<vtkTerrainTIN> filter;
  filter->SetInputData(point_set(points));
  filter->Update();
  EXPECT_EQ(field(filter->GetOutput(), "TIN_WaitingDuplicates"), 1);
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 2);
  vtkNew<vtkTerrainTIN> strict;
  strict->SetDuplicatePolicy(vtkTerrainTIN::DUPLICATE_ERROR);
  strict->SetInputData(point_set(points));
  strict->Update();
  EXPECT_EQ(strict->GetOutput()->GetNumberOfCells(), 0);
}

TEST(TerrainTINFilter, LongitudeLatitudeInputIsTriangulatedInTheProjectedPlane) {
  // Across the antimeridian, longitudes written both ways.
  std::mt19937_64 random(21);
  std::uniform_real_distribution<double> lon(179.0, 181.0), lat(-20.0, -18.0);
  std::vector<std::array<double, 3>> points(3000);
  for (auto& p : points) {
    const double l = lon(random);
    p = {l > 180 ? l - 360 : l, lat(random), 100 + lat(random)};
  }
  vtkNew<vtkTerrainTIN> filter;
  filter->SetCoordinateSystem(vtkTerrainTIN::LONLAT_TRANSVERSE_MERCATOR);
  filter->SetInputData(point_set(points));
  filter->Update();
  vtkPolyData* out = filter->GetOutput();
  // The output points are the input's numbers, bit for bit.
  for (vtkIdType i = 0; i < vtkIdType(points.size()); ++i) {
    double p[3];
    out->GetPoint(i, p);
    ASSERT_EQ(p[0], points[i][0]);
    ASSERT_EQ(p[1], points[i][1]);
  }
  // The triangles are CGAL's Delaunay triangulation of the projected points.
  tin::io::PointTable table;
  for (const auto& p : points) table.x.push_back(p[0]), table.y.push_back(p[1]), table.z.push_back(p[2]);
  table.source_line.assign(points.size(), 0);
  tin::io::FrameRequest request;
  request.geographic = true;
  const auto fitted = tin::io::CoordinateFrame::fit(request, table, "test");
  using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Kernel>;
  CGAL::Delaunay_triangulation_2<Kernel, CGAL::Triangulation_data_structure_2<Vb>> dt;
  for (std::size_t i = 0; i < points.size(); ++i)
    dt.insert(Kernel::Point_2(fitted.working.x[i], fitted.working.y[i]))->info() = i;
  std::set<Triangle> expected;
  for (auto f = dt.finite_faces_begin(); f != dt.finite_faces_end(); ++f) {
    Triangle t;
    for (int k = 0; k < 3; ++k) t[k] = {points[f->vertex(k)->info()][0], points[f->vertex(k)->info()][1]};
    expected.insert(canonical(t));
  }
  // Orientation is the projected plane's; compare as unoriented corner sets.
  auto unoriented = [](const std::set<Triangle>& triangles) {
    std::set<std::array<XY, 3>> result;
    for (Triangle t : triangles) {
      std::sort(t.begin(), t.end());
      result.insert(t);
    }
    return result;
  };
  EXPECT_EQ(unoriented(triangles_of(out)), unoriented(expected));
  EXPECT_TRUE(filter->ValidateTIN());

  // An edit in longitude and latitude, and one the frame refuses.
  const vtkIdType before = filter->GetNumberOfTINPoints();
  EXPECT_TRUE(filter->AddPoint("new", -179.75, -19.5, 120));
  EXPECT_FALSE(filter->AddPoint("bad", 180.5, 91.0, 0));
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfTINPoints(), before + 1);
  double p[3];
  filter->GetOutput()->GetPoint(filter->GetOutput()->GetNumberOfPoints() - 1, p);
  EXPECT_EQ(p[0], -179.75);

  // Normalized output: the unit square, for float32 rendering.
  filter->SetOutputCoordinates(vtkTerrainTIN::NORMALIZED_SPACE);
  filter->Update();
  double bounds[6];
  filter->GetOutput()->GetBounds(bounds);
  EXPECT_GE(bounds[0], 0.0);
  EXPECT_LE(bounds[1], 1.0);
  EXPECT_GE(bounds[2], 0.0);
  EXPECT_LE(bounds[3], 1.0);

  // A latitude beyond the pole is refused, and the previous TIN stays.
  const auto good = triangles_of(filter->GetOutput());
  points[4][1] = 95.0;
  filter->SetInputData(point_set(points));
  filter->Update();
  EXPECT_EQ(triangles_of(filter->GetOutput()), good);
}

}  // namespace
