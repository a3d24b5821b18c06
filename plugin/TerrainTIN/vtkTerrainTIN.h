/**
 * @class   vtkTerrainTIN
 * @brief   a terrain TIN kept exactly Delaunay while points are added and removed
 *
 * vtkTerrainTIN triangulates the points of any vtkPointSet in the x-y plane
 * and keeps the triangulation between executions. When the input changes,
 * it works out which points appeared, disappeared or moved (by an id array,
 * else by their exact coordinates) and applies only those insertions and
 * removals; it rebuilds only when an option that changes the result changes
 * or when the edit outnumbers RebuildFraction of the points. An editing API
 * (AddPoint, RemovePoint, MovePoint, Undo, Redo, RestoreVersion, the edit
 * script) changes the TIN without touching the input.
 *
 * The output is exactly the Delaunay triangulation of the points (exact
 * predicates; cocircular and collinear points, which DEM grids are full of,
 * are resolved by a symbolic perturbation, so the result is unique), with its
 * own convex hull and no points lost to a tolerance. Points with the same x
 * and y as an earlier one are left out of the triangles (keep-first, reported
 * in the field data) or rejected (DuplicatePolicy = error).
 *
 * Output points: one row per vertex the TIN has had since the last rebuild.
 * After a rebuild row i is input point i with its point data; each later
 * vertex (an added or moved point) gets a new row, so rows never change and
 * undo only rewires triangles. Points not in the TIN (duplicates, removed
 * points) are rows no triangle uses, as with vtkDelaunay2D's duplicates.
 * Cell data: Slope and Aspect in degrees (ComputeSlopeAspect). Field data:
 * the statistics (TIN_Version, TIN_Points, TIN_Triangles, TIN_EdgeSwaps,
 * TIN_PointMoves, TIN_LastAdded, TIN_LastRemoved, TIN_LastMoved,
 * TIN_LastRebuilt, TIN_WaitingDuplicates, TIN_OldestVersion, TIN_NewestVersion).
 *
 * The geometry lives in the tin core (Kao, Mount, Saalfeld, "Dynamic
 * Maintenance of Delaunay Triangulations"); this class is its adapter.
 *
 * Under MPI the points of all ranks are gathered to rank 0, which builds
 * the TIN; the other ranks output nothing.
 */
#ifndef vtkTerrainTIN_h
#define vtkTerrainTIN_h

#include <memory>
#include <string>

#include "vtkPolyDataAlgorithm.h"

class vtkPolyData;
class vtkStringArray;
#include "vtkTerrainTINModule.h"  // For export macro

class VTKTERRAINTIN_EXPORT vtkTerrainTIN : public vtkPolyDataAlgorithm
{
public:
  static vtkTerrainTIN* New();
  vtkTypeMacro(vtkTerrainTIN, vtkPolyDataAlgorithm);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum LocateMethods
  {
    HISTORY_DAG = 0, ///< Guibas-Knuth-Sharir history DAG (the paper's): O(log n) expected per edit.
    WALK = 1, ///< Spatial-order build, then walks from a grid of vertices near each edit (default, fastest).
    BUCKETING = 2 ///< Conflict lists for the build, then walking.
  };
  enum CoordinateSystems
  {
    PROJECTED = 0,   ///< x, y are plane coordinates (metres, feet), used as they are (default).
    NORMALIZED = 1,  ///< Plane coordinates, triangulated in the unit square (well-conditioned).
    LONLAT_TRANSVERSE_MERCATOR = 2, ///< WGS84 longitude, latitude (degrees): transverse Mercator centred on the data.
    LONLAT_UTM = 3,  ///< Longitude, latitude: UTM/UPS (UTMZone, or the data's standard zone).
    LONLAT_LOCAL = 4 ///< Longitude, latitude, height: the local tangent plane at the data's centre.
  };
  enum OutputSpaces
  {
    ORIGINAL = 0, ///< The input's own coordinates, bit for bit (default).
    PROJECTED_SPACE = 1, ///< Projected coordinates (metres) for longitude/latitude input.
    NORMALIZED_SPACE = 2 ///< The unit square the TIN is triangulated in (float32 rendering stays exact).
  };
  enum DuplicatePolicies
  {
    KEEP_FIRST = 0, ///< The first of points with equal x, y is triangulated; the others are reported.
    DUPLICATE_ERROR = 1
  };

  ///@{
  /**
   * The point array holding the elevation; empty (default) or
   * "(z coordinate)" (ParaView's entry for none): the z coordinate.
   */
  void SetElevationArrayName(const char* name);
  vtkGetCharFromStdStringMacro(ElevationArrayName);
  ///@}

  ///@{
  /**
   * The point array (integer or string) that identifies points across
   * updates, e.g. survey point numbers; empty (default) or "(exact x and y)"
   * (ParaView's entry for none): points are identified by their exact x and y.
   */
  void SetIdArrayName(const char* name);
  vtkGetCharFromStdStringMacro(IdArrayName);
  ///@}

  ///@{
  /**
   * Point location, default WALK (see LocateMethods). Every method gives the
   * same TIN; they differ in speed and in the statistics.
   */
  vtkSetClampMacro(LocateMethod, int, HISTORY_DAG, BUCKETING);
  vtkGetMacro(LocateMethod, int);
  ///@}

  ///@{
  /**
   * Rebuild the history DAG when the edits since the last rebuild outnumber
   * the points (Kao-Mount-Saalfeld, Section 4), default on.
   */
  vtkSetMacro(Reorganize, bool);
  vtkGetMacro(Reorganize, bool);
  vtkBooleanMacro(Reorganize, bool);
  ///@}

  ///@{
  /**
   * How x and y are read (see CoordinateSystems), default PROJECTED. For
   * longitude/latitude input the points are projected with GeographicLib and
   * triangulated in the projected plane (conformal projections keep the
   * angles that Delaunay maximises); then one power-of-two scale and a
   * translation, fitted to the data when the TIN is built, map them into
   * the unit square. Points added later outside that extent map too.
   */
  vtkSetClampMacro(CoordinateSystem, int, PROJECTED, LONLAT_LOCAL);
  vtkGetMacro(CoordinateSystem, int);
  ///@}

  ///@{
  /**
   * The UTM zone for LONLAT_UTM, e.g. "33N", "33S", "UPSN"; empty (default):
   * the standard zone of the data's centre.
   */
  vtkSetStdStringFromCharMacro(UTMZone);
  vtkGetCharFromStdStringMacro(UTMZone);
  ///@}

  ///@{
  /**
   * The coordinates of the output points (see OutputSpaces), default
   * ORIGINAL. NORMALIZED_SPACE suits float32 rendering of UTM-size numbers.
   */
  vtkSetClampMacro(OutputCoordinates, int, ORIGINAL, NORMALIZED_SPACE);
  vtkGetMacro(OutputCoordinates, int);
  ///@}

  ///@{
  /**
   * KEEP_FIRST (default) or DUPLICATE_ERROR.
   */
  vtkSetClampMacro(DuplicatePolicy, int, KEEP_FIRST, DUPLICATE_ERROR);
  vtkGetMacro(DuplicatePolicy, int);
  ///@}

  ///@{
  /**
   * A changed input with more edits than this fraction of its points is
   * rebuilt instead of edited (default 0.05; see bench/README.md for the
   * measured crossover). A rebuild starts the history afresh.
   */
  vtkSetClampMacro(RebuildFraction, double, 0.0, 1.0);
  vtkGetMacro(RebuildFraction, double);
  ///@}

  ///@{
  /**
   * Add Slope and Aspect cell arrays (degrees), default on.
   */
  vtkSetMacro(ComputeSlopeAspect, bool);
  vtkGetMacro(ComputeSlopeAspect, bool);
  vtkBooleanMacro(ComputeSlopeAspect, bool);
  ///@}

  ///@{
  /**
   * How many versions Undo and RestoreVersion can go back (default 100000).
   */
  vtkSetMacro(MaxVersions, vtkIdType);
  vtkGetMacro(MaxVersions, vtkIdType);
  ///@}

  /**
   * An edit script in the `tin replay` format, one command a line:
   * `add ID X Y Z`, `remove ID`, `move ID X Y Z`, `undo [K]`, `redo [K]`.
   * It is applied once, at the next execution after it changes; a bad line
   * rejects the whole script (the TIN is left as it was) with its line number.
   */
  void SetEditScript(const char* script);
  vtkGetCharFromStdStringMacro(EditScript);

  ///@{
  /**
   * The editing API. Coordinates are in the input's coordinate system. Each
   * call changes the TIN at once (one version) and
   * marks the filter modified, so the next update writes the changed
   * triangles only. They need a TIN: call Update() once first. They return
   * false (with an error) when the edit cannot be done: an unknown or
   * existing id, a point whose x and y another point has.
   */
  bool AddPoint(const char* id, double x, double y, double z);
  bool RemovePoint(const char* id);
  /**
   * Removes the points of `ids` as one version: a selection deleted at once
   * (one undo step; the core fetches each next removal's triangles while it
   * makes the present one). Every id must name a point of the TIN, and none
   * may be listed twice; otherwise nothing changes and it returns false,
   * with an error naming the first bad id.
   */
  bool RemovePoints(vtkStringArray* ids);
  bool MovePoint(const char* id, double x, double y, double z);
  bool Undo();
  bool Redo();
  bool RestoreVersion(vtkIdType version);
  ///@}

  ///@{
  /**
   * Versions: each edit (through the input or the API) makes one.
   */
  vtkIdType GetVersion();
  vtkIdType GetOldestVersion();
  vtkIdType GetNewestVersion();
  ///@}

  /**
   * Points and triangles of the current TIN.
   */
  vtkIdType GetNumberOfTINPoints();
  vtkIdType GetNumberOfTINTriangles();

  /**
   * Checks the TIN's topology and the empty-circle property of every edge
   * with exact predicates (O(n)); false with the problems as errors.
   */
  bool ValidateTIN();

protected:
  vtkTerrainTIN();
  ~vtkTerrainTIN() override;

  int FillInputPortInformation(int port, vtkInformation* info) override;
  int RequestData(vtkInformation*, vtkInformationVector**, vtkInformationVector*) override;
  void WriteOutput(vtkPolyData* output);
  bool EditPoint(bool add, const char* id, double x, double y, double z);

private:
  vtkTerrainTIN(const vtkTerrainTIN&) = delete;
  void operator=(const vtkTerrainTIN&) = delete;

  std::string ElevationArrayName;
  std::string IdArrayName;
  int LocateMethod = WALK;
  bool Reorganize = true;
  int DuplicatePolicy = KEEP_FIRST;
  int CoordinateSystem = PROJECTED;
  std::string UTMZone;
  int OutputCoordinates = ORIGINAL;
  double RebuildFraction = 0.05;
  bool ComputeSlopeAspect = true;
  vtkIdType MaxVersions = 100000;
  std::string EditScript;

  struct Internals;
  std::unique_ptr<Internals> Internal;
};

#endif
