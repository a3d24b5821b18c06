// Reading meshes back: for tests (round trips), for checking tin's output,
// and for tools that start from a mesh.
//
// Axis order of a vertex: {x, y, z} = easting (longitude-like), northing
// (latitude-like), elevation, exactly as stored in the file (LandXML stores
// "northing easting elevation"; the reader swaps them into x, y, z).
//
// Accepted input (the format is chosen by extension, see mesh_format.hpp):
//   .off  "OFF" line; counts "nv nf [ne]"; nv lines "x y z"; nf lines
//         "3 i j k" (0-based). '#' comments and blank lines are ignored.
//   .ply  "ply", "format ascii 1.0" (one element record per line),
//         "format binary_little_endian 1.0" or "format binary_big_endian 1.0",
//         any "comment"/"obj_info" lines, any elements and scalar/list
//         properties of the standard types; the "vertex" element must have
//         x, y, z, and the "face" element (if any) a list "vertex_indices" (or
//         "vertex_index"). Other elements and properties are read over.
//   .obj  "v x y z" and "f a b c" where a reference is "i", "i/t", "i//n" or
//         "i/t/n", 1-based or negative (relative). '#' comments, blank lines
//         and vt, vn, vp, o, g, s, usemtl, mtllib, l, p statements are ignored.
//   .xml  LandXML (any version): the first <Surface> of <Surfaces>, its
//         <Definition> (surfType "TIN" or absent), the <P id="ID">N E Z</P> of
//         <Pnts> in file order (ids any integers, unique; kept as vertex ids),
//         and the <F>ID ID ID</F> of <Faces> (by point id, in any order
//         relative to the points), faces with i="1" (invisible) skipped. The
//         CRS comes from <CoordinateSystem ogcWktCode=...> or epsgCode
//         ("EPSG:N"); descriptions from <CgPoints><CgPoint name="ID" desc=...>
//         whose name is a point id. Other elements are read over; units are not converted.
//         XML is checked by a strict tokenizer (src/xml_tokenizer.hpp lists
//         its messages, all "PATH:LINE: malformed XML: REASON").
//   .gpkg GeoPackage through GDAL, as mesh_writer.hpp writes it: layer
//         "points" (Point Z; fields id and description when present) and layer
//         "triangles" (Polygon Z, closed rings of 4 points whose corners are
//         found among the points by their exact x and y). The CRS of "points",
//         none for GeoPackage's undefined ones.
// Lines may end in "\n" or "\r\n". Only triangles are supported; vertex
// indices must refer to existing vertices; coordinates must be finite.
//
// Errors are ParseError. Besides the number errors of point_reader.hpp
// ("'abc' is not a number", "x coordinate 'nan' is not finite",
// "y coordinate '1e999' is out of double range") and "cannot open"/"cannot
// read", what() is one of:
//   PATH: unknown mesh format extension '.stl' (supported: .off, .ply, .obj, .xml, .gpkg)
//   PATH: missing mesh format extension (supported: .off, .ply, .obj, .xml, .gpkg)
//   PATH: unexpected end of file: expected 10 vertices, found 7
//   PATH: unexpected end of file: expected 5 faces, found 3
//   PATH:LINE: unexpected content after the last face
//   PATH:LINE: expected 3 coordinates (x y z), found 4
//   PATH:LINE: face with 4 vertices; only triangles are supported
//   PATH:LINE: 'x' is not a valid vertex index
//   PATH:LINE: vertex index 12 is out of range (10 vertices)
//   OFF:  PATH: empty file, expected 'OFF' header
//         PATH:LINE: expected 'OFF' header, found 'COFF'
//         PATH:LINE: expected counts (vertices faces [edges]), found 1 values
//         PATH:LINE: 'x' is not a valid count
//         PATH:LINE: expected '3 i j k', found 5 values
//   PLY:  PATH:1: expected 'ply' magic line
//         PATH:LINE: unsupported PLY format 'binary 2.0' (only 'ascii 1.0',
//                    'binary_little_endian 1.0', 'binary_big_endian 1.0')
//         PATH: unexpected end of file in PLY header (no 'end_header')
//         PATH:LINE: malformed PLY header line 'element vertex'
//         PATH:LINE: unknown PLY property type 'float128'
//         PATH:LINE: PLY 'property' before any 'element'
//         PATH: PLY header has no 'vertex' element
//         PATH: PLY 'vertex' element lacks property 'x'
//         PATH: PLY 'face' element lacks a list property 'vertex_indices'
//         PATH:LINE: too few values for element 'vertex'
//         PATH:LINE: too many values for element 'face'
//         PATH: unexpected end of file: expected 10 'vertex' records, found 7
//         PATH:LINE: unexpected content after the last element
//   binary PLY, by byte offset (of the record, or of the end of the file):
//         PATH: unexpected end of file at byte 1234: expected 10 'vertex' records, found 7
//         PATH: byte 400: vertex 3 has a non-finite x coordinate
//         PATH: byte 520: vertex index 12 is out of range (10 vertices)
//         PATH: byte 520: face with 4 vertices; only triangles are supported
//         PATH: byte 540: invalid list length -1
//         PATH: byte 1300: unexpected content after the last element
//   LandXML: PATH:LINE: root element is 'Survey', expected 'LandXML'
//         PATH: no <Surface> in the LandXML file
//         PATH:LINE: surface type 'grid' is not supported (only 'TIN')
//         PATH:LINE: <P> without an 'id' attribute
//         PATH:LINE: '1.5' is not a valid point id
//         PATH:LINE: duplicate point id 1 (first on line 6)
//         PATH:LINE: expected 3 numbers (northing easting elevation) in <P>, found 2
//         PATH:LINE: 'abc' is not a number   (and "elevation 'nan' is not finite",
//                    "easting '1e999' is out of double range")
//         PATH:LINE: expected 3 point ids in <F>, found 2
//         PATH:LINE: face refers to point id 4, which is not in <Pnts>
//   GeoPackage: PATH: cannot open as GeoPackage: <GDAL's message>
//         PATH: expected layers 'points' and 'triangles' (as tin writes them)
//         PATH: layer 'points', feature 3: not a point
//         PATH: layer 'points', feature 3: a second point at the same x and y
//         PATH: layer 'triangles', feature 5: not a polygon
//         PATH: layer 'triangles', feature 5: not a triangle (a closed ring of 4 points)
//         PATH: layer 'triangles', feature 5: a corner that is not in layer 'points'
//         PATH: reading a GeoPackage needs GDAL, and the GDAL module (MODULE) could not be loaded: REASON
//               (GDAL is a module loaded on first use, see io/src/gdal_module.hpp)
// Text quoted from the input is shown through printable() (text_scan.hpp):
// control bytes and bytes that are not UTF-8 appear as \xNN.
//   OBJ:  PATH:LINE: expected 3 coordinates after 'v', found 2
//         PATH:LINE: vertex index 0 is invalid (OBJ indices start at 1)
//         PATH:LINE: face refers to vertex 12, but only 10 vertices are defined so far
//         PATH:LINE: unsupported OBJ statement 'curv'
#pragma once

#include <filesystem>
#include <string>
#include <string_view>

#include "tin_io/mesh.hpp"
#include "tin_io/mesh_format.hpp"

namespace tin::io {

// Throws ParseError (and nothing else).
Mesh read_mesh(const std::filesystem::path& path);
Mesh read_mesh(const std::filesystem::path& path, MeshFormat format);
// Text already in memory; name_for_errors takes the place of PATH.
Mesh parse_mesh(std::string_view text, MeshFormat format, const std::string& name_for_errors);

}  // namespace tin::io
