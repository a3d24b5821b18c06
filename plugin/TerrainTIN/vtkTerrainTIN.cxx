#include "vtkTerrainTIN.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <type_traits>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "vtkAppendFilter.h"
#include "vtkCellArray.h"
#include "vtkCellData.h"
#include "vtkDataArray.h"
#include "vtkDoubleArray.h"
#include "vtkFieldData.h"
#include "vtkInformation.h"
#include "vtkInformationVector.h"
#include "vtkMultiProcessController.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkPointSet.h"
#include "vtkPoints.h"
#include "vtkPolyData.h"
#include "vtkStringArray.h"
#include "vtkTypeInt64Array.h"
#include "vtkUnstructuredGrid.h"

#include "tin_editing/edit_script.hpp"
#include "tin_editing/editable_tin.hpp"
#include "tin_editing/mesh_mirror.hpp"
#include "tin_editing/point_set_sync.hpp"
#include "tin_editing/repeats.hpp"
#include "tin_editing/terrain_attributes.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/geographic_frame.hpp"

namespace
{

using tin::editing::KeyedPoint;

// A growable buffer that a VTK array views without owning it, so that the
// array can shrink and grow by one cell without VTK reallocating (and
// copying) its storage: vtkGenericDataArray reallocates on every shrink.
template <class T, class Array>
struct ViewedBuffer
{
  std::vector<T> values;
  vtkNew<Array> array;
  void Publish(vtkIdType count)
  {
    array->SetArray(values.data(), count, /*save=*/1);
    array->Modified();
  }
};

// The key of a point identified by its coordinates: the bytes of x and y,
// then the occurrence number for repeats, so that every point has a key and
// repeated points become keep-first duplicates.
tin::editing::PointKey CoordinateKey(double x, double y, std::uint32_t occurrence)
{
  char key[48]; // 16 bytes of coordinates, then "#" and up to 10 digits.
  std::memcpy(key, &x, sizeof x);
  std::memcpy(key + sizeof x, &y, sizeof y);
  std::size_t size = 2 * sizeof(double);
  if (occurrence > 0)
  {
    key[size++] = '#';
    size = std::to_chars(key + size, key + sizeof key, occurrence).ptr - key;
  }
  return tin::editing::PointKey(std::string_view(key, size));
}

// The keys of an id array: strings as they are, numbers in their shortest
// decimal form (integers exactly, whatever their width).
class IdKeys
{
public:
  explicit IdKeys(vtkAbstractArray* ids)
    : Strings(vtkStringArray::SafeDownCast(ids))
    , Numbers(vtkDataArray::SafeDownCast(ids))
  {
  }
  bool Usable() const { return this->Strings || this->Numbers; }
  tin::editing::PointKey operator()(vtkIdType i) const
  {
    if (this->Strings)
    {
      return tin::editing::PointKey(this->Strings->GetValue(i));
    }
    char text[32];
    char* end = text;
    const vtkIdType at = i * this->Numbers->GetNumberOfComponents();
    switch (this->Numbers->GetDataType())
    {
      vtkTemplateMacro(end = Format(text, static_cast<const VTK_TT*>(this->Numbers->GetVoidPointer(0))[at]));
      default:
        end = Format(text, this->Numbers->GetComponent(i, 0));
    }
    return tin::editing::PointKey(std::string_view(text, end - text));
  }

private:
  template <class T>
  static char* Format(char (&text)[32], T value)
  {
    if constexpr (std::is_floating_point_v<T>)
    {
      return std::to_chars(text, text + sizeof text, static_cast<double>(value)).ptr;
    }
    else
    {
      return std::to_chars(text, text + sizeof text, value).ptr;
    }
  }
  vtkStringArray* Strings;
  vtkDataArray* Numbers;
};

} // namespace

struct vtkTerrainTIN::Internals
{
  std::unique_ptr<tin::editing::EditableTin> Tin;
  std::unique_ptr<tin::editing::PointSetSync> Sync;
  tin::editing::MeshMirror Mirror;

  // Output rows: one per vertex the TIN has had since the last rebuild.
  vtkNew<vtkPoints> RowPoints;
  vtkNew<vtkPointData> RowData;
  vtkPointSet* CurrentInput = nullptr; // During a sync: where new rows copy from.

  vtkNew<vtkCellArray> Cells;
  ViewedBuffer<vtkTypeInt64, vtkTypeInt64Array> Offsets;
  ViewedBuffer<vtkTypeInt64, vtkTypeInt64Array> Connectivity;
  ViewedBuffer<double, vtkDoubleArray> Slope;
  ViewedBuffer<double, vtkDoubleArray> Aspect;

  // How input coordinates become the TIN's (fitted when the TIN is built),
  // and the space of the output rows.
  tin::io::CoordinateFrame Frame;
  tin::io::CoordinateSpace OutputSpace = tin::io::CoordinateSpace::original;
  double HorizontalUnit = 1.0; // Projected length of one working unit, for the slope.

  vtkMTimeType InputTime = 0;
  std::string Configuration; // The options a TIN was built with.
  std::string AppliedScript;
  std::size_t AppliedScriptLines = 0; // Its line count.
  tin::editing::SyncReport LastSync;
  std::string LastOperation = "none";

  Internals()
  {
    this->RowPoints->SetDataTypeToDouble();
    this->Slope.array->SetName("Slope");
    this->Aspect.array->SetName("Aspect");
  }

  bool Built() const { return this->Tin != nullptr; }

  // What the last update did, for the TIN_Last* statistics.
  void Record(const char* operation, std::size_t added, std::size_t removed, std::size_t moved)
  {
    this->LastOperation = operation;
    this->LastSync = tin::editing::SyncReport{};
    this->LastSync.added = added;
    this->LastSync.removed = removed;
    this->LastSync.moved = moved;
  }

  // A row's coordinates: the input's own, or mapped into the output space.
  void OutputPoint(const double original[3], double row[3]) const
  {
    if (this->OutputSpace == tin::io::CoordinateSpace::original)
    {
      std::copy(original, original + 3, row);
      return;
    }
    const auto p = this->Frame.forward({ original[0], original[1], original[2] }, this->OutputSpace);
    row[0] = p.x, row[1] = p.y, row[2] = p.z;
  }

  // A build numbers the rows as the input does: row i is input point i.
  void StartRowsFromInput()
  {
    vtkPoints* source = this->CurrentInput->GetPoints();
    const vtkIdType n = this->CurrentInput->GetNumberOfPoints();
    this->RowPoints->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n && source; ++i)
    {
      double row[3];
      this->OutputPoint(source->GetPoint(i), row);
      this->RowPoints->SetPoint(i, row);
    }
    this->RowData->DeepCopy(this->CurrentInput->GetPointData());
  }

  // Appends a row for a point of the current input, copying its data.
  vtkIdType AppendInputRow(vtkIdType from)
  {
    double coordinates[3];
    this->OutputPoint(this->CurrentInput->GetPoint(from), coordinates);
    const vtkIdType row = this->RowPoints->InsertNextPoint(coordinates);
    vtkPointData* source = this->CurrentInput->GetPointData();
    for (int a = 0; a < this->RowData->GetNumberOfArrays(); ++a)
    {
      vtkAbstractArray* target = this->RowData->GetAbstractArray(a);
      vtkAbstractArray* match = source->GetAbstractArray(target->GetName());
      if (match && match->GetDataType() == target->GetDataType() &&
        match->GetNumberOfComponents() == target->GetNumberOfComponents())
      {
        target->InsertTuple(row, from, match);
      }
      else
      {
        this->AppendDefault(target, row, "", 0.0, "", "");
      }
    }
    return row;
  }

  // Appends a row for a point made by the editing API: its id goes into the
  // id array and its elevation into the elevation array, other arrays get
  // NaN (floating point), 0 or "".
  vtkIdType AppendEditedRow(const std::string& id, double x, double y, double z, const std::string& idArray,
    const std::string& elevationArray)
  {
    const double original[3] = { x, y, z };
    double coordinates[3];
    this->OutputPoint(original, coordinates);
    const vtkIdType row = this->RowPoints->InsertNextPoint(coordinates);
    for (int a = 0; a < this->RowData->GetNumberOfArrays(); ++a)
    {
      this->AppendDefault(this->RowData->GetAbstractArray(a), row, id, z, idArray, elevationArray);
    }
    return row;
  }

  void AppendDefault(vtkAbstractArray* target, vtkIdType row, const std::string& id, double z,
    const std::string& idArray, const std::string& elevationArray)
  {
    const char* name = target->GetName() ? target->GetName() : "";
    if (auto* strings = vtkStringArray::SafeDownCast(target))
    {
      strings->InsertValue(row, !idArray.empty() && idArray == name ? id : std::string());
      return;
    }
    auto* numbers = vtkDataArray::SafeDownCast(target);
    if (!numbers)
    {
      target->SetNumberOfTuples(row + 1);
      return;
    }
    const bool floating = numbers->GetDataType() == VTK_FLOAT || numbers->GetDataType() == VTK_DOUBLE;
    double value = floating ? std::numeric_limits<double>::quiet_NaN() : 0.0;
    if (!elevationArray.empty() && elevationArray == name)
    {
      value = z;
    }
    else if (!idArray.empty() && idArray == name)
    {
      double parsed = 0;
      const auto [end, error] = std::from_chars(id.data(), id.data() + id.size(), parsed);
      if (error == std::errc() && end == id.data() + id.size())
      {
        value = parsed;
      }
    }
    std::vector<double> tuple(numbers->GetNumberOfComponents(), value);
    numbers->InsertTuple(row, tuple.data());
  }

  // An edited point in the TIN's coordinates; false (with the reason) for a
  // point the frame cannot map (a latitude beyond 90 degrees, say).
  bool ToWorking(double x, double y, double z, KeyedPoint& point, std::string& problem) const
  {
    try
    {
      const auto p = this->Frame.forward({ x, y, z }, this->Frame.working_space());
      point.xy = { p.x, p.y };
      point.z = p.z;
      return true;
    }
    catch (const tin::io::ParseError& e)
    {
      problem = e.reason;
      return false;
    }
  }

  // Writes the TIN's triangles into the output arrays: only the cells the
  // edits since the last flush touched, unless the list was rebuilt.
  void FlushCells(bool slopeAspect)
  {
    const auto dirty = this->Mirror.take_dirty();
    const std::size_t count = this->Mirror.size();
    const tin::Triangulation& tin = this->Tin->triangulation();
    auto& offsets = this->Offsets.values;
    if (offsets.empty())
    {
      offsets.push_back(0);
    }
    while (offsets.size() < count + 1)
    {
      offsets.push_back(static_cast<vtkTypeInt64>(3 * offsets.size()));
    }
    this->Connectivity.values.resize(std::max(this->Connectivity.values.size(), 3 * count));
    if (slopeAspect)
    {
      this->Slope.values.resize(std::max(this->Slope.values.size(), count));
      this->Aspect.values.resize(std::max(this->Aspect.values.size(), count));
    }
    auto write = [&](std::size_t c) {
      const auto& cell = this->Mirror.cell(c);
      for (int k = 0; k < 3; ++k)
      {
        this->Connectivity.values[3 * c + k] = static_cast<vtkTypeInt64>(this->Tin->row_of(cell[k]));
      }
      if (slopeAspect)
      {
        const double unit = this->HorizontalUnit;
        auto projected = [&](tin::VertexId v) {
          return tin::Point2{ tin.point(v).x * unit, tin.point(v).y * unit };
        };
        const auto attributes = tin::editing::slope_aspect(
          { projected(cell[0]), projected(cell[1]), projected(cell[2]) },
          { tin.elevation(cell[0]), tin.elevation(cell[1]), tin.elevation(cell[2]) });
        this->Slope.values[c] = attributes.slope_degrees;
        this->Aspect.values[c] = attributes.aspect_degrees;
      }
    };
    if (dirty.everything)
    {
      for (std::size_t c = 0; c < count; ++c)
      {
        write(c);
      }
    }
    else
    {
      for (std::uint32_t c : dirty.cells)
      {
        if (c < count)
        {
          write(c);
        }
      }
    }
    this->Offsets.Publish(static_cast<vtkIdType>(count + 1));
    this->Connectivity.Publish(static_cast<vtkIdType>(3 * count));
    this->Cells->SetData(this->Offsets.array, this->Connectivity.array);
    if (slopeAspect)
    {
      this->Slope.Publish(static_cast<vtkIdType>(count));
      this->Aspect.Publish(static_cast<vtkIdType>(count));
    }
  }
};

vtkStandardNewMacro(vtkTerrainTIN);

vtkTerrainTIN::vtkTerrainTIN()
  : Internal(new Internals)
{
}

vtkTerrainTIN::~vtkTerrainTIN() = default;

int vtkTerrainTIN::FillInputPortInformation(int, vtkInformation* info)
{
  info->Set(vtkAlgorithm::INPUT_REQUIRED_DATA_TYPE(), "vtkPointSet");
  return 1;
}

namespace
{
// ParaView's array lists name "no array" by these entries (TerrainTIN.xml).
std::string ArrayNameOrNone(const char* name, const char* noneEntry)
{
  return !name || std::strcmp(name, noneEntry) == 0 ? std::string() : std::string(name);
}
} // namespace

void vtkTerrainTIN::SetElevationArrayName(const char* name)
{
  const std::string value = ArrayNameOrNone(name, "(z coordinate)");
  if (value != this->ElevationArrayName)
  {
    this->ElevationArrayName = value;
    this->Modified();
  }
}

void vtkTerrainTIN::SetIdArrayName(const char* name)
{
  const std::string value = ArrayNameOrNone(name, "(exact x and y)");
  if (value != this->IdArrayName)
  {
    this->IdArrayName = value;
    this->Modified();
  }
}

void vtkTerrainTIN::SetEditScript(const char* script)
{
  const std::string text = script ? script : "";
  if (text != this->EditScript)
  {
    this->EditScript = text;
    this->Modified();
  }
}

namespace
{
// The points of the input as keyed points, or the reason they cannot be.
struct InputPoints
{
  std::vector<KeyedPoint> points;
  std::string problem;
};

InputPoints ReadInput(vtkPointSet* input, const std::string& idName, const std::string& elevationName,
  bool duplicatesAreErrors)
{
  InputPoints result;
  const vtkIdType n = input->GetNumberOfPoints();
  vtkAbstractArray* ids = nullptr;
  vtkDataArray* elevation = nullptr;
  if (!idName.empty())
  {
    ids = input->GetPointData()->GetAbstractArray(idName.c_str());
    if (!ids || !IdKeys(ids).Usable())
    {
      result.problem = "the input has no point array '" + idName + "' for the ids";
      return result;
    }
  }
  if (!elevationName.empty())
  {
    elevation = input->GetPointData()->GetArray(elevationName.c_str());
    if (!elevation)
    {
      result.problem = "the input has no numeric point array '" + elevationName + "' for the elevation";
      return result;
    }
  }
  std::vector<tin::Point2> xy(n);
  std::vector<double> z(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    double p[3];
    input->GetPoint(i, p);
    xy[i] = { p[0], p[1] };
    z[i] = elevation ? elevation->GetComponent(i, 0) : p[2];
  }
  const std::vector<std::uint32_t> occurrence = tin::editing::occurrence_numbers(xy);
  if (duplicatesAreErrors)
  {
    for (vtkIdType i = 0; i < n; ++i)
    {
      if (occurrence[i] > 0)
      {
        vtkIdType first = 0;
        while (!(xy[first] == xy[i]))
        {
          ++first;
        }
        result.problem = "points " + std::to_string(first) + " and " + std::to_string(i) +
          " have the same x and y (DuplicatePolicy is error)";
        return result;
      }
    }
  }
  const IdKeys idKeys(ids);
  result.points.resize(n);
  for (vtkIdType i = 0; i < n; ++i)
  {
    KeyedPoint& point = result.points[i];
    point.xy = xy[i];
    point.z = z[i];
    point.row = static_cast<std::uint64_t>(i);
    point.key = ids ? idKeys(i) : CoordinateKey(xy[i].x, xy[i].y, occurrence[i]);
  }
  if (ids)
  {
    result.problem = tin::editing::PointSetSync::find_problem(result.points);
  }
  else
  {
    // Coordinate keys are unique by construction; only finiteness is left.
    for (const KeyedPoint& p : result.points)
    {
      if (!std::isfinite(p.xy.x) || !std::isfinite(p.xy.y) || !std::isfinite(p.z))
      {
        result.problem = "point " + std::to_string(p.row) + " has a non-finite coordinate or elevation";
        break;
      }
    }
  }
  return result;
}

// What the CoordinateSystem property asks of the geographic frame.
bool FrameRequestFor(int system, const std::string& zone, tin::io::FrameRequest& request, std::string& problem)
{
  request = tin::io::FrameRequest();
  switch (system)
  {
    case vtkTerrainTIN::NORMALIZED:
      request.normalize = true;
      break;
    case vtkTerrainTIN::LONLAT_TRANSVERSE_MERCATOR:
      request.geographic = true;
      request.projection = tin::io::ProjectionKind::transverse_mercator;
      break;
    case vtkTerrainTIN::LONLAT_UTM:
      request.geographic = true;
      request.projection = tin::io::ProjectionKind::utm;
      if (!zone.empty())
      {
        request.utm_zone = tin::io::parse_utm_zone(zone);
        if (!request.utm_zone)
        {
          problem = "UTMZone '" + zone + "' is not a UTM zone (1N to 60S, UPSN, UPSS)";
          return false;
        }
      }
      break;
    case vtkTerrainTIN::LONLAT_LOCAL:
      request.geographic = true;
      request.projection = tin::io::ProjectionKind::local_cartesian;
      break;
    default:
      break;
  }
  return true;
}

} // namespace

int vtkTerrainTIN::RequestData(
  vtkInformation*, vtkInformationVector** inputVector, vtkInformationVector* outputVector)
{
  Internals& in = *this->Internal;
  vtkPolyData* output = vtkPolyData::GetData(outputVector, 0);
  vtkPointSet* input = vtkPointSet::GetData(inputVector[0], 0);
  if (!input)
  {
    vtkErrorMacro("the input is not a vtkPointSet");
    return 0;
  }

  // Under MPI, rank 0 triangulates the points of every rank.
  vtkSmartPointer<vtkUnstructuredGrid> gathered;
  bool inputChanged = input->GetMTime() != in.InputTime;
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  if (controller && controller->GetNumberOfProcesses() > 1)
  {
    std::vector<vtkSmartPointer<vtkDataObject>> pieces;
    controller->Gather(input, pieces, 0);
    if (controller->GetLocalProcessId() != 0)
    {
      return 1;
    }
    vtkNew<vtkAppendFilter> append;
    for (const auto& piece : pieces)
    {
      append->AddInputData(piece);
    }
    append->Update();
    gathered = append->GetOutput();
    input = gathered;
    inputChanged = true; // A gathered set is new every time; the sync finds what really changed.
  }

  const std::string configuration = this->ElevationArrayName + '\n' + this->IdArrayName + '\n' +
    std::to_string(this->LocateMethod) + std::to_string(this->Reorganize) +
    std::to_string(this->DuplicatePolicy) + std::to_string(this->ComputeSlopeAspect) + '\n' +
    std::to_string(this->MaxVersions) + '\n' + std::to_string(this->CoordinateSystem) + this->UTMZone + '\n' +
    std::to_string(this->OutputCoordinates);
  const bool rebuild = !in.Built() || configuration != in.Configuration;
  auto fail = [&](const std::string& message) {
    vtkErrorMacro(<< message);
    this->WriteOutput(output); // The previous TIN stays the output.
    return 0;
  };

  if (rebuild || inputChanged)
  {
    InputPoints points = ReadInput(input, this->IdArrayName, this->ElevationArrayName,
      this->DuplicatePolicy == DUPLICATE_ERROR);
    if (!points.problem.empty())
    {
      return fail(points.problem);
    }
    // The TIN's coordinates: a frame fitted when the TIN is built, then kept
    // for every later point (points outside the fitted extent map too).
    tin::io::CoordinateFrame frame = in.Frame;
    try
    {
      if (rebuild)
      {
        frame = tin::io::CoordinateFrame();
        tin::io::FrameRequest request;
        if (!FrameRequestFor(this->CoordinateSystem, this->UTMZone, request, points.problem))
        {
          return fail(points.problem);
        }
        if (request.geographic || request.normalize)
        {
          tin::io::PointTable table;
          table.x.resize(points.points.size());
          table.y.resize(points.points.size());
          table.z.resize(points.points.size());
          table.source_line.resize(points.points.size());
          for (std::size_t i = 0; i < points.points.size(); ++i)
          {
            const KeyedPoint& p = points.points[i];
            table.x[i] = p.xy.x, table.y[i] = p.xy.y, table.z[i] = p.z, table.source_line[i] = p.row;
          }
          if (!table.empty())
          {
            const tin::io::FittedFrame fitted = tin::io::CoordinateFrame::fit(request, table, "input");
            frame = fitted.frame;
            for (std::size_t i = 0; i < points.points.size(); ++i)
            {
              points.points[i].xy = { fitted.working.x[i], fitted.working.y[i] };
              points.points[i].z = fitted.working.z[i];
            }
          }
        }
      }
      else if (frame.geographic() || frame.normalized())
      {
        for (KeyedPoint& p : points.points)
        {
          const auto working = frame.forward({ p.xy.x, p.xy.y, p.z }, frame.working_space(),
            { "input", p.row });
          p.xy = { working.x, working.y };
          p.z = working.z;
        }
      }
    }
    catch (const tin::io::ParseError& e)
    {
      return fail("input point " + std::to_string(e.line) + ": " + e.reason);
    }
    this->UpdateProgress(0.1);
    if (this->GetAbortExecute())
    {
      return fail("aborted before the TIN changed");
    }
    if (rebuild)
    {
      in.Frame = frame;
      in.HorizontalUnit = frame.unit_square() ? frame.unit_square()->side() : 1.0;
      in.OutputSpace = this->OutputCoordinates == PROJECTED_SPACE ? tin::io::CoordinateSpace::projected
        : this->OutputCoordinates == NORMALIZED_SPACE           ? tin::io::CoordinateSpace::normalized
                                                                : tin::io::CoordinateSpace::original;
      tin::Options options;
      options.locate = this->LocateMethod == WALK ? tin::LocateMethod::walk
        : this->LocateMethod == BUCKETING         ? tin::LocateMethod::bucketing
                                                  : tin::LocateMethod::history_dag;
      options.reorganize = this->Reorganize;
      options.max_versions = static_cast<std::size_t>(std::max<vtkIdType>(this->MaxVersions, 0));
      in.Tin = std::make_unique<tin::editing::EditableTin>(options);
      in.Tin->set_update_observer(&tin::editing::MeshMirror::follow, &in.Mirror);
      in.Sync = std::make_unique<tin::editing::PointSetSync>(*in.Tin, this->RebuildFraction);
      in.Sync->set_row_assigner([&in](const KeyedPoint& p) { return in.AppendInputRow(p.row); });
      in.Sync->set_rebuild_listener([&in] { in.StartRowsFromInput(); });
      // A build reports its progress between 0.1 (input read) and 0.8.
      in.Sync->set_build_progress([this](std::size_t done, std::size_t total) {
        this->UpdateProgress(0.1 + 0.7 * static_cast<double>(done) / static_cast<double>(std::max<std::size_t>(total, 1)));
      });
      in.Configuration = configuration;
    }
    in.Sync->set_rebuild_fraction(this->RebuildFraction);
    in.CurrentInput = input;
    in.LastSync = in.Sync->sync(points.points);
    in.CurrentInput = nullptr;
    in.InputTime = vtkPointSet::GetData(inputVector[0], 0)->GetMTime();
    in.LastOperation = in.LastSync.rebuilt ? "build" : "input";
    if (in.LastSync.waiting_duplicates > 0 && in.LastSync.rebuilt)
    {
      vtkWarningMacro(<< in.LastSync.waiting_duplicates
                      << " points repeat the x and y of an earlier point and are left out of the TIN");
    }
  }
  this->UpdateProgress(0.8);

  if (this->EditScript != in.AppliedScript)
  {
    // Lines appended to the script applied last apply on their own (only
    // they are parsed); any other change applies the whole script.
    std::size_t applied = 0, appliedLines = 0;
    if (!in.AppliedScript.empty() && in.AppliedScript.back() == '\n' &&
      this->EditScript.compare(0, in.AppliedScript.size(), in.AppliedScript) == 0)
    {
      applied = in.AppliedScript.size();
      appliedLines = in.AppliedScriptLines;
    }
    in.AppliedScript = this->EditScript;
    in.AppliedScriptLines = appliedLines +
      static_cast<std::size_t>(std::count(this->EditScript.begin() + applied, this->EditScript.end(), '\n'));
    try
    {
      auto commands = tin::editing::parse_edit_script(
        std::string_view(this->EditScript).substr(applied), appliedLines + 1);
      const vtkIdType before = in.Tin->version();
      try
      {
        for (auto& c : commands)
        {
          if (c.kind == tin::editing::EditCommand::Kind::add || c.kind == tin::editing::EditCommand::Kind::move)
          {
            KeyedPoint working;
            std::string problem;
            if (!in.ToWorking(c.x, c.y, c.z, working, problem))
            {
              throw tin::editing::EditScriptError(c.line, problem + " in '" + c.text + "'");
            }
            c.original = { c.x, c.y, c.z };
            c.x = working.xy.x, c.y = working.xy.y, c.z = working.z;
          }
        }
        const auto counts =
          tin::editing::apply_edit_script(*in.Tin, commands, [&](const tin::editing::EditCommand& c) {
            return static_cast<std::uint64_t>(in.AppendEditedRow(
              c.id, c.original[0], c.original[1], c.original[2], this->IdArrayName, this->ElevationArrayName));
          });
        in.Record("script", counts.adds, counts.removes, counts.moves);
      }
      catch (const tin::editing::EditScriptError&)
      {
        in.Tin->restore(before);
        throw;
      }
    }
    catch (const tin::editing::EditScriptError& e)
    {
      return fail("edit script line " + std::string(e.what()) + "; the script was not applied");
    }
  }

  this->WriteOutput(output);
  this->UpdateProgress(1.0);
  return 1;
}

// The TIN as the output: the rows, the cells (only those the edits touched
// are rewritten), the slope and aspect, and the statistics.
void vtkTerrainTIN::WriteOutput(vtkPolyData* output)
{
  Internals& in = *this->Internal;
  if (!in.Built())
  {
    return;
  }
  in.FlushCells(this->ComputeSlopeAspect);
  in.RowPoints->Modified(); // Rows may have been appended since the last output.
  output->SetPoints(in.RowPoints);
  output->GetPointData()->ShallowCopy(in.RowData);
  output->SetPolys(in.Cells);
  if (this->ComputeSlopeAspect)
  {
    output->GetCellData()->AddArray(in.Slope.array);
    output->GetCellData()->AddArray(in.Aspect.array);
  }

  const tin::Triangulation& tin = in.Tin->triangulation();
  const tin::Statistics& stats = tin.statistics();
  vtkFieldData* field = output->GetFieldData();
  auto add = [field](const char* name, double value) {
    vtkNew<vtkDoubleArray> array;
    array->SetName(name);
    array->InsertNextValue(value);
    field->AddArray(array);
  };
  add("TIN_Version", static_cast<double>(in.Tin->version()));
  add("TIN_OldestVersion", static_cast<double>(in.Tin->oldest_version()));
  add("TIN_NewestVersion", static_cast<double>(in.Tin->newest_version()));
  add("TIN_Points", static_cast<double>(tin.vertex_count()));
  add("TIN_Triangles", static_cast<double>(in.Mirror.size()));
  add("TIN_EdgeSwaps", static_cast<double>(stats.edge_swaps + stats.deletion_swaps));
  add("TIN_PointMoves", static_cast<double>(stats.point_moves));
  add("TIN_LastAdded", static_cast<double>(in.LastSync.added));
  add("TIN_LastRemoved", static_cast<double>(in.LastSync.removed));
  add("TIN_LastMoved", static_cast<double>(in.LastSync.moved));
  add("TIN_LastRebuilt", in.LastSync.rebuilt ? 1.0 : 0.0);
  add("TIN_WaitingDuplicates", static_cast<double>(in.Sync->waiting_count()));
  vtkNew<vtkStringArray> operation;
  operation->SetName("TIN_LastOperation");
  operation->InsertNextValue(in.LastOperation);
  field->AddArray(operation);
}

namespace
{
bool OnOtherRank()
{
  vtkMultiProcessController* controller = vtkMultiProcessController::GetGlobalController();
  return controller && controller->GetNumberOfProcesses() > 1 && controller->GetLocalProcessId() != 0;
}
} // namespace

bool vtkTerrainTIN::AddPoint(const char* id, double x, double y, double z)
{
  return this->EditPoint(/*add=*/true, id, x, y, z);
}

bool vtkTerrainTIN::MovePoint(const char* id, double x, double y, double z)
{
  return this->EditPoint(/*add=*/false, id, x, y, z);
}

// AddPoint and MovePoint: the point gets a new row and goes into the TIN
// in its working coordinates, as one version.
bool vtkTerrainTIN::EditPoint(bool add, const char* id, double x, double y, double z)
{
  if (OnOtherRank())
  {
    return true; // Rank 0 holds the TIN.
  }
  const char* verb = add ? "AddPoint" : "MovePoint";
  Internals& in = *this->Internal;
  if (!in.Built())
  {
    vtkErrorMacro(<< verb << ": there is no TIN yet; update the filter once first");
    return false;
  }
  if (!id || !std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z))
  {
    vtkErrorMacro(<< verb << ": an id and finite coordinates are needed");
    return false;
  }
  const bool known = !in.Tin->vertex_of(tin::editing::PointKey(id)).is_none();
  if (add && known)
  {
    vtkErrorMacro(<< verb << ": id '" << id << "' is in the TIN already");
    return false;
  }
  if (!add && !known)
  {
    vtkErrorMacro(<< verb << ": no point with id '" << id << "' in the TIN");
    return false;
  }
  KeyedPoint point{ id, {}, 0.0, 0 };
  std::string problem;
  if (!in.ToWorking(x, y, z, point, problem))
  {
    vtkErrorMacro(<< verb << ": " << problem);
    return false;
  }
  point.row = static_cast<std::uint64_t>(
    in.AppendEditedRow(id, x, y, z, this->IdArrayName, this->ElevationArrayName));
  const auto result = add ? in.Tin->add(point) : in.Tin->move(point);
  if (!result)
  {
    vtkErrorMacro(<< verb << ": the point (" << x << ", " << y << ") is in the TIN already as id '"
                  << result.other_key << "'");
    return false;
  }
  in.Record(add ? "add" : "move", add ? 1 : 0, 0, add ? 0 : 1);
  this->Modified();
  return true;
}

bool vtkTerrainTIN::RemovePoint(const char* id)
{
  if (OnOtherRank())
  {
    return true;
  }
  Internals& in = *this->Internal;
  if (!in.Built() || !id || !in.Tin->remove(id))
  {
    vtkErrorMacro("RemovePoint: no point with id '" << (id ? id : "") << "' in the TIN");
    return false;
  }
  in.Record("remove", 0, 1, 0);
  this->Modified();
  return true;
}

bool vtkTerrainTIN::RemovePoints(vtkStringArray* ids)
{
  if (OnOtherRank())
  {
    return true;
  }
  Internals& in = *this->Internal;
  const vtkIdType count = ids ? ids->GetNumberOfValues() : 0;
  std::vector<tin::editing::PointKey> keys;
  keys.reserve(static_cast<std::size_t>(count));
  std::unordered_set<std::uint32_t> listed;  // The vertices named so far.
  listed.reserve(static_cast<std::size_t>(count));
  for (vtkIdType k = 0; k < count; ++k)
  {
    const std::string& id = ids->GetValue(k);
    const tin::VertexId v = in.Built() ? in.Tin->vertex_of(id) : tin::VertexId::none();
    if (v.is_none())
    {
      vtkErrorMacro("RemovePoints: no point with id '" << id << "' in the TIN");
      return false;
    }
    if (!listed.insert(v.value()).second)
    {
      vtkErrorMacro("RemovePoints: id '" << id << "' is listed twice");
      return false;
    }
    keys.emplace_back(id);
  }
  if (keys.empty())
  {
    return true;
  }
  const std::size_t removed = in.Tin->remove_each(keys);
  in.Record("remove", 0, removed, 0);
  this->Modified();
  return true;
}

bool vtkTerrainTIN::RestoreVersion(vtkIdType version)
{
  if (OnOtherRank())
  {
    return true;
  }
  Internals& in = *this->Internal;
  if (!in.Built() || version < 0 || !in.Tin->restore(static_cast<std::uint64_t>(version)))
  {
    vtkErrorMacro("RestoreVersion: version " << version << " is not kept (versions "
                                             << this->GetOldestVersion() << " to "
                                             << this->GetNewestVersion() << ")");
    return false;
  }
  in.Record("restore", 0, 0, 0);
  this->Modified();
  return true;
}

bool vtkTerrainTIN::Undo()
{
  if (OnOtherRank())
  {
    return true;
  }
  if (this->GetVersion() <= this->GetOldestVersion())
  {
    vtkErrorMacro("Undo: nothing to undo");
    return false;
  }
  return this->RestoreVersion(this->GetVersion() - 1);
}

bool vtkTerrainTIN::Redo()
{
  if (OnOtherRank())
  {
    return true;
  }
  if (this->GetVersion() >= this->GetNewestVersion())
  {
    vtkErrorMacro("Redo: nothing to redo");
    return false;
  }
  return this->RestoreVersion(this->GetVersion() + 1);
}

vtkIdType vtkTerrainTIN::GetVersion()
{
  return this->Internal->Built() ? static_cast<vtkIdType>(this->Internal->Tin->version()) : 0;
}

vtkIdType vtkTerrainTIN::GetOldestVersion()
{
  return this->Internal->Built() ? static_cast<vtkIdType>(this->Internal->Tin->oldest_version()) : 0;
}

vtkIdType vtkTerrainTIN::GetNewestVersion()
{
  return this->Internal->Built() ? static_cast<vtkIdType>(this->Internal->Tin->newest_version()) : 0;
}

vtkIdType vtkTerrainTIN::GetNumberOfTINPoints()
{
  return this->Internal->Built() ? static_cast<vtkIdType>(this->Internal->Tin->size()) : 0;
}

vtkIdType vtkTerrainTIN::GetNumberOfTINTriangles()
{
  return static_cast<vtkIdType>(this->Internal->Mirror.size());
}

bool vtkTerrainTIN::ValidateTIN()
{
  if (!this->Internal->Built())
  {
    return true;
  }
  const tin::ValidationReport report = this->Internal->Tin->triangulation().validate();
  for (const std::string& problem : report.problems)
  {
    vtkErrorMacro(<< problem);
  }
  return report.ok;
}

void vtkTerrainTIN::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "ElevationArrayName: " << this->ElevationArrayName << "\n";
  os << indent << "IdArrayName: " << this->IdArrayName << "\n";
  os << indent << "LocateMethod: " << this->LocateMethod << "\n";
  os << indent << "Reorganize: " << this->Reorganize << "\n";
  os << indent << "DuplicatePolicy: " << this->DuplicatePolicy << "\n";
  os << indent << "RebuildFraction: " << this->RebuildFraction << "\n";
  os << indent << "ComputeSlopeAspect: " << this->ComputeSlopeAspect << "\n";
  os << indent << "MaxVersions: " << this->MaxVersions << "\n";
  os << indent << "Version: " << this->GetVersion() << "\n";
  os << indent << "TIN points: " << this->GetNumberOfTINPoints() << "\n";
  os << indent << "TIN triangles: " << this->GetNumberOfTINTriangles() << "\n";
}
