// Writing a TIN: the output of `tin build`, `tin replay` and `tin convert`.
//
// Vertices are written {x, y, z} in this order: x easting (longitude-like),
// y northing (latitude-like), z elevation -- except in LandXML, whose points
// are "northing easting elevation". Triangles are written as given (tin
// emits them counter-clockwise seen from above, i.e. normals point up).
//
// Formats, chosen by the extension of the path or by name (mesh_format.hpp):
//   .off  ASCII OFF: "OFF", then "nv nt 0", then "x y z" per vertex, then
//         "3 i j k" per triangle (0-based).
//   .ply  PLY 1.0 with "element vertex nv" (property double x, y, z) and
//         "element face nt" (property list uchar int vertex_indices).
//         MeshFormat::ply: "format binary_little_endian 1.0", 24 bytes per
//         vertex and 13 per triangle (the default: a third of the size and no
//         number formatting). MeshFormat::ply_ascii: "format ascii 1.0", then
//         "x y z" per vertex and "3 i j k" per triangle (0-based).
//   .obj  Wavefront OBJ: "v x y z" per vertex, "f i j k" per triangle
//         (1-based, as OBJ requires).
//   .xml  LandXML 1.2: <LandXML xmlns="http://www.landxml.org/schema/LandXML-1.2"
//         version="1.2" date=... time=...> (date and time now in UTC, or from
//         SOURCE_DATE_EPOCH when set, for reproducible files), <Units><Metric
//         linearUnit="meter" areaUnit="squareMeter" volumeUnit="cubicMeter" .../>,
//         <CoordinateSystem ogcWktCode="..."/> when the CRS is known,
//         <Application name="tin"/>, and <Surfaces><Surface name="STEM">
//         <Definition surfType="TIN"><Pnts><P id="ID">N E Z</P>...</Pnts>
//         <Faces><F>ID ID ID</F>...</Faces>. P ids are the vertex ids when all
//         are unique positive integers, else 1..nv in vertex order; faces name
//         their corners by those ids, counter-clockwise with x = easting (as
//         Civil 3D writes them: the order of the numbers inside <P> does not
//         change the winding, which is a property of the (E, N) plane).
//         With descriptions, a <CgPoints> block before <Surfaces> holds
//         <CgPoint name="ID" desc="DESCRIPTION">N E Z</CgPoint> per vertex (a
//         TIN's <P> has no place for a description).
//   .gpkg OGC GeoPackage through GDAL: layer "points" (3D Point; fields id,
//         elevation, description; feature i+1 is vertex i) and layer
//         "triangles" (3D Polygon, one triangle per feature as a closed ring
//         of 4 points; fields vertex_a, vertex_b, vertex_c = the corners'
//         point feature ids). Plain PolygonZ rather than GDAL's TIN/Triangle
//         types, which need a GeoPackage extension that validators reject and
//         many readers cannot open. Both layers carry the CRS when known,
//         else GeoPackage's "Undefined Cartesian SRS" (srs_id -1).
// Every text line ends in "\n". Coordinates use format_double (shortest text
// that reads back to the same double), so write -> read -> write is
// byte-identical for OFF, PLY (both encodings), OBJ and LandXML (with a fixed
// SOURCE_DATE_EPOCH); GeoPackage keeps every double exactly.
//
// The file is replaced atomically (write_file_atomically, or
// write_file_atomically_by_name for GDAL): on failure the target is
// untouched. Errors are WriteError, what() one of:
//   PATH: unknown mesh format extension '.stl' (supported: .off, .ply, .obj, .xml, .gpkg)
//   PATH: missing mesh format extension (supported: .off, .ply, .obj, .xml, .gpkg)
//   PATH: vertex 3 has a non-finite coordinate
//   PATH: triangle 5 refers to vertex 12, but there are only 10 vertices
//   PATH: 4 vertex ids for 10 vertices            (also "vertex descriptions")
//   PATH: too many vertices for PLY 'int' indices
//   PATH: the coordinate reference system is not understood by GDAL   (.gpkg)
//   PATH: cannot create GeoPackage: <GDAL's message>                   (.gpkg)
//   PATH: writing a GeoPackage needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON
//         (.gpkg: GDAL is a module loaded on first use, see io/src/gdal_module.hpp)
//   and the failures listed in atomic_file.hpp.
// The mesh is checked before anything is created on disk.
#pragma once

#include <filesystem>

#include "tin_io/mesh.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_source.hpp"

namespace tin::io {

void write_mesh(const std::filesystem::path& path, const MeshView& mesh);
// With an explicit format, whatever the extension.
void write_mesh(const std::filesystem::path& path, const MeshView& mesh, MeshFormat format);
// From a source that hands out the mesh in blocks (mesh_source.hpp): OFF, PLY
// and OBJ are written block by block, with no copy of the mesh; LandXML and
// GeoPackage from a copy (their writers take the whole mesh). The bytes, the
// checks and the messages are those of the MeshView overload for the same
// mesh without ids, descriptions and CRS, but the source is read once: its
// elements are checked as they are written, and a bad one removes the
// temporary file (the target is untouched either way).
void write_mesh(const std::filesystem::path& path, const MeshSource& mesh, MeshFormat format);

}  // namespace tin::io
