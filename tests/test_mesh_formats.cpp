// The mesh formats beyond OFF/ASCII PLY/OBJ: binary PLY, LandXML 1.2 (checked
// against its structure with an independent XML parser, expat), GeoPackage
// (read back through GDAL itself), rasters and rasterization, the measures
// of `tin info`, and the escaping of unprintable input bytes in messages.
#include <gtest/gtest.h>

#include <expat.h>
#include <gdal_priv.h>
#include <ogrsf_frmts.h>
#include <ogr_spatialref.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "io_test_support.hpp"
#include "mesh_test_support.hpp"
#include "tin_io/atomic_file.hpp"
#include "tin_io/mesh_format.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/mesh_statistics.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/point_input.hpp"
#include "tin_io/raster.hpp"
#include "tin_io/rasterize.hpp"

namespace fs = std::filesystem;
using namespace tin::io;
using namespace tin::io::testing;

namespace {

// A small TIN: the unit square's corners and centre, four triangles
// counter-clockwise, with survey ids and descriptions.
Mesh square_mesh() {
  Mesh mesh;
  mesh.vertices = {{0, 0, 1}, {1, 0, 2}, {1, 1, 3}, {0, 1, 4}, {0.5, 0.5, 5}};
  mesh.triangles = {{0, 1, 4}, {1, 2, 4}, {2, 3, 4}, {3, 0, 4}};
  mesh.vertex_ids = {"101", "102", "103", "104", "200"};
  mesh.vertex_descriptions = {"corner SW", "corner SE", "corner NE", "corner NW", "centre & <top>"};
  return mesh;
}

std::string landxml_error(const std::string& text) {
  return parse_error_of([&] { parse_mesh(text, MeshFormat::landxml, "s.xml"); });
}

// LandXML with a date that does not depend on the clock.
class Reproducible : public ::testing::Test {
 protected:
  void SetUp() override { ::setenv("SOURCE_DATE_EPOCH", "1700000000", 1); }
  void TearDown() override { ::unsetenv("SOURCE_DATE_EPOCH"); }
};

}  // namespace

// ---- PLY, binary -------------------------------------------------------------

TEST(PlyBinary, IsTheDefaultAndHasTheExpectedLayout) {
  TempDir dir;
  const Mesh mesh = square_mesh();
  write_mesh(dir / "m.ply", mesh.view());
  const std::string bytes = read_bytes(dir / "m.ply");
  const std::string header =
      "ply\nformat binary_little_endian 1.0\nelement vertex 5\nproperty double x\nproperty double y\n"
      "property double z\nelement face 4\nproperty list uchar int vertex_indices\nend_header\n";
  ASSERT_TRUE(bytes.starts_with(header));
  ASSERT_EQ(bytes.size(), header.size() + 5 * 24 + 4 * 13);
  double x1;
  std::memcpy(&x1, bytes.data() + header.size() + 24, 8);  // vertex 1's x, little-endian on this host
  EXPECT_EQ(x1, 1.0);
  EXPECT_EQ(bytes[header.size() + 5 * 24], '\3');
}

TEST(PlyBinary, RoundTripIsBitIdenticalInBothEncodings) {
  TempDir dir;
  const Mesh original = tricky_mesh();
  for (const MeshFormat format : {MeshFormat::ply, MeshFormat::ply_ascii}) {
    write_mesh(dir / "a.ply", original.view(), format);
    const Mesh back = read_mesh(dir / "a.ply");  // The reader tells the encoding from the header.
    expect_bit_identical(original, back);
    write_mesh(dir / "b.ply", back.view(), format);
    EXPECT_EQ(read_bytes(dir / "a.ply"), read_bytes(dir / "b.ply"));
  }
}

TEST(PlyBinary, ReadsBigEndianAndOtherTypes) {
  // float x y z, uchar list of ushort indices, big-endian.
  std::string text = "ply\nformat binary_big_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                     "property float z\nproperty uchar flags\nelement face 1\n"
                     "property list uchar ushort vertex_indices\nend_header\n";
  const auto be_float = [&](float f) {
    unsigned char b[4];
    std::memcpy(b, &f, 4);
    for (int i = 3; i >= 0; --i) text += static_cast<char>(b[i]);
  };
  for (const auto& v : {std::array<float, 3>{0, 0, 1.5f}, {2, 0, 2.5f}, {0, 3, -1}}) {
    for (float c : v) be_float(c);
    text += '\x7f';
  }
  text += std::string("\3\0\0\0\2\0\1", 7);
  const Mesh m = parse_mesh(text, MeshFormat::ply, "m.ply");
  ASSERT_EQ(m.vertices.size(), 3u);
  EXPECT_EQ(m.vertices[1], (std::array<double, 3>{2, 0, 2.5}));
  EXPECT_EQ(m.vertices[2], (std::array<double, 3>{0, 3, -1}));
  ASSERT_EQ(m.triangles.size(), 1u);
  EXPECT_EQ(m.triangles[0], (std::array<std::uint32_t, 3>{0, 2, 1}));
}

TEST(PlyBinary, TruncationAndBadRecordsAreExactErrors) {
  TempDir dir;
  write_mesh(dir / "m.ply", square_mesh().view());
  const std::string bytes = read_bytes(dir / "m.ply");
  const std::size_t header = bytes.find("end_header\n") + 11;
  const auto error = [](const std::string& text) {
    return parse_error_of([&] { parse_mesh(text, MeshFormat::ply, "m.ply"); });
  };
  // Cut inside vertex 3.
  std::string cut = bytes.substr(0, header + 3 * 24 + 5);
  EXPECT_EQ(error(cut), "m.ply: unexpected end of file at byte " + std::to_string(cut.size()) +
                            ": expected 5 'vertex' records, found 3");
  // Cut inside the faces.
  cut = bytes.substr(0, bytes.size() - 2);
  EXPECT_EQ(error(cut), "m.ply: unexpected end of file at byte " + std::to_string(cut.size()) +
                            ": expected 4 'face' records, found 3");
  EXPECT_EQ(error(bytes + "x"), "m.ply: byte " + std::to_string(bytes.size()) +
                                    ": unexpected content after the last element");
  std::string bad_index = bytes;
  bad_index[header + 5 * 24 + 1] = 9;  // face 0's first index: 9 of 5 vertices
  EXPECT_EQ(error(bad_index), "m.ply: byte " + std::to_string(header + 5 * 24) +
                                  ": vertex index 9 is out of range (5 vertices)");
  std::string quad = bytes;
  quad[header + 5 * 24] = 4;
  EXPECT_EQ(error(quad), "m.ply: byte " + std::to_string(header + 5 * 24) +
                             ": face with 4 vertices; only triangles are supported");
  std::string nan = bytes;
  const double not_a_number = std::nan("");
  std::memcpy(nan.data() + header + 24 + 16, &not_a_number, 8);  // vertex 1's z
  EXPECT_EQ(error(nan), "m.ply: byte " + std::to_string(header + 24) + ": vertex 1 has a non-finite z coordinate");
}

// ---- LandXML ----------------------------------------------------------------

namespace {

// The element tree of a document as expat sees it: each element's path
// ("LandXML/Surfaces/Surface"), attributes and text.
struct XmlElement {
  std::string path;
  std::map<std::string, std::string> attributes;
  std::string text;
};

struct ExpatDocument {
  std::vector<XmlElement> elements;
  std::vector<std::size_t> open;
  std::string error;

  static ExpatDocument parse(const std::string& text) {
    ExpatDocument doc;
    XML_Parser parser = XML_ParserCreate("UTF-8");
    XML_SetUserData(parser, &doc);
    XML_SetElementHandler(
        parser,
        [](void* data, const XML_Char* name, const XML_Char** attributes) {
          auto& d = *static_cast<ExpatDocument*>(data);
          XmlElement e;
          e.path = d.open.empty() ? name : d.elements[d.open.back()].path + "/" + name;
          for (int i = 0; attributes[i]; i += 2) e.attributes[attributes[i]] = attributes[i + 1];
          d.open.push_back(d.elements.size());
          d.elements.push_back(std::move(e));
        },
        [](void* data, const XML_Char*) { static_cast<ExpatDocument*>(data)->open.pop_back(); });
    XML_SetCharacterDataHandler(parser, [](void* data, const XML_Char* s, int n) {
      auto& d = *static_cast<ExpatDocument*>(data);
      if (!d.open.empty()) d.elements[d.open.back()].text.append(s, static_cast<std::size_t>(n));
    });
    if (XML_Parse(parser, text.data(), static_cast<int>(text.size()), 1) == XML_STATUS_ERROR)
      doc.error = XML_ErrorString(XML_GetErrorCode(parser));
    XML_ParserFree(parser);
    return doc;
  }
  std::vector<const XmlElement*> all(const std::string& path) const {
    std::vector<const XmlElement*> found;
    for (const auto& e : elements)
      if (e.path == path) found.push_back(&e);
    return found;
  }
};

}  // namespace

TEST_F(Reproducible, LandXmlHasTheStructureOfLandXml12) {
  TempDir dir;
  Mesh mesh = square_mesh();
  mesh.crs_wkt = "EPSG:32633";
  write_mesh(dir / "ground.xml", mesh.view());
  const ExpatDocument doc = ExpatDocument::parse(read_bytes(dir / "ground.xml"));
  ASSERT_EQ(doc.error, "");
  ASSERT_FALSE(doc.elements.empty());
  const XmlElement& root = doc.elements[0];
  EXPECT_EQ(root.path, "LandXML");
  EXPECT_EQ(root.attributes.at("xmlns"), "http://www.landxml.org/schema/LandXML-1.2");
  EXPECT_EQ(root.attributes.at("version"), "1.2");
  EXPECT_EQ(root.attributes.at("date"), "2023-11-14");
  EXPECT_EQ(root.attributes.at("time"), "22:13:20");
  const auto metric = doc.all("LandXML/Units/Metric");
  ASSERT_EQ(metric.size(), 1u);
  EXPECT_EQ(metric[0]->attributes.at("linearUnit"), "meter");
  EXPECT_EQ(metric[0]->attributes.at("areaUnit"), "squareMeter");
  EXPECT_EQ(metric[0]->attributes.at("volumeUnit"), "cubicMeter");
  const auto crs = doc.all("LandXML/CoordinateSystem");
  ASSERT_EQ(crs.size(), 1u);
  EXPECT_EQ(crs[0]->attributes.at("ogcWktCode"), "EPSG:32633");
  const auto surface = doc.all("LandXML/Surfaces/Surface");
  ASSERT_EQ(surface.size(), 1u);
  EXPECT_EQ(surface[0]->attributes.at("name"), "ground");
  const auto definition = doc.all("LandXML/Surfaces/Surface/Definition");
  ASSERT_EQ(definition.size(), 1u);
  EXPECT_EQ(definition[0]->attributes.at("surfType"), "TIN");
  const auto points = doc.all("LandXML/Surfaces/Surface/Definition/Pnts/P");
  const auto faces = doc.all("LandXML/Surfaces/Surface/Definition/Faces/F");
  ASSERT_EQ(points.size(), 5u);
  ASSERT_EQ(faces.size(), 4u);
  // The ids as given, the text northing easting elevation: vertex 1 is
  // easting 1, northing 0.
  EXPECT_EQ(points[1]->attributes.at("id"), "102");
  EXPECT_EQ(points[1]->text, "0 1 2");
  // Faces by point id, in the TIN's (counter-clockwise in E, N) order.
  EXPECT_EQ(faces[0]->text, "101 102 200");
  // The descriptions, as survey points named by the same ids.
  const auto survey = doc.all("LandXML/CgPoints/CgPoint");
  ASSERT_EQ(survey.size(), 5u);
  EXPECT_EQ(survey[4]->attributes.at("name"), "200");
  EXPECT_EQ(survey[4]->attributes.at("desc"), "centre & <top>");
  EXPECT_EQ(survey[4]->text, "0.5 0.5 5");
  // Nothing but these elements.
  for (const auto& e : doc.elements)
    EXPECT_TRUE(e.path == "LandXML" || e.path.starts_with("LandXML/Units") || e.path == "LandXML/CoordinateSystem" ||
                e.path == "LandXML/Application" || e.path.starts_with("LandXML/CgPoints") ||
                e.path.starts_with("LandXML/Surfaces"))
        << e.path;
  // And back: ids, descriptions and CRS.
  const Mesh back = read_mesh(dir / "ground.xml");
  EXPECT_EQ(back.vertex_ids, mesh.vertex_ids);
  EXPECT_EQ(back.vertex_descriptions, mesh.vertex_descriptions);
  EXPECT_EQ(back.crs_wkt, "EPSG:32633");
  EXPECT_EQ(back.triangles, mesh.triangles);
}

TEST_F(Reproducible, LandXmlRoundTripIsBitIdenticalAndByteIdentical) {
  TempDir dir;
  Mesh original = tricky_mesh();
  original.crs_wkt = "PROJCS[\"x & y\",UNIT[\"metre\",1]]";
  write_mesh(dir / "a.xml", original.view());
  const Mesh back = read_mesh(dir / "a.xml");
  expect_bit_identical(original, back);
  EXPECT_EQ(back.crs_wkt, original.crs_wkt);
  ASSERT_EQ(back.vertex_ids.size(), original.vertices.size());
  EXPECT_EQ(back.vertex_ids[0], "1");  // Numbered when the mesh has no ids.
  Mesh renamed = back;
  write_mesh(dir / "a.xml", renamed.view());  // Same file name: same surface name.
  const std::string first = read_bytes(dir / "a.xml");
  write_mesh(dir / "a.xml", read_mesh(dir / "a.xml").view());
  EXPECT_EQ(read_bytes(dir / "a.xml"), first);
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"a.xml"}));
}

TEST(LandXml, IdsThatAreNotPositiveIntegersAreRenumbered) {
  TempDir dir;
  Mesh mesh = square_mesh();
  mesh.vertex_ids = {"A1", "102", "103", "104", "200"};
  write_mesh(dir / "s.xml", mesh.view());
  const Mesh back = read_mesh(dir / "s.xml");
  EXPECT_EQ(back.vertex_ids, (std::vector<std::string>{"1", "2", "3", "4", "5"}));
  EXPECT_EQ(back.triangles, mesh.triangles);
}

TEST(LandXml, ReaderHonoursInvisibleFacesAnyIntegerIdsAndXmlSyntax) {
  const std::string text =
      "\xEF\xBB\xBF<?xml version=\"1.0\"?>\r\n"
      "<!-- a hand-made surface -->\n"
      "<LandXML xmlns=\"http://www.landxml.org/schema/LandXML-1.2\" version=\"1.2\">\n"
      "  <Units><Imperial linearUnit='USSurveyFoot'/></Units>\n"
      "  <CoordinateSystem epsgCode=\"2263\"/>\n"
      "  <Surfaces>\n"
      "    <Surface name=\"a &amp; b\">\n"
      "      <Definition surfType=\"TIN\">\n"
      "        <Faces>\n"
      "          <F>-5 0 7</F>\n"
      "          <F i=\"1\">0 7 12</F>\n"
      "          <F i=\"0\"><![CDATA[7 12]]> -5</F>\n"
      "        </Faces>\n"
      "        <Pnts>\n"
      "          <P id=\"-5\">10 20 1.5</P>\n"
      "          <P id=\"0\" name=\"x\"> 10 21 <!-- east --> 2 </P>\n"
      "          <P id=\"7\">11&#x20;20.5 3</P>\n"
      "          <P id=\"12\">11.5 22 4</P>\n"
      "        </Pnts>\n"
      "      </Definition>\n"
      "    </Surface>\n"
      "    <Surface name=\"second\"><Definition surfType=\"TIN\"><Pnts><P id=\"1\">0 0 0</P></Pnts></Definition></Surface>\n"
      "  </Surfaces>\n"
      "</LandXML>\n";
  const Mesh m = parse_mesh(text, MeshFormat::landxml, "s.xml");
  ASSERT_EQ(m.vertices.size(), 4u);  // The first surface only.
  EXPECT_EQ(m.vertices[0], (std::array<double, 3>{20, 10, 1.5}));  // x = easting
  EXPECT_EQ(m.vertices[1], (std::array<double, 3>{21, 10, 2}));
  EXPECT_EQ(m.vertices[2], (std::array<double, 3>{20.5, 11, 3}));
  EXPECT_EQ(m.vertex_ids, (std::vector<std::string>{"-5", "0", "7", "12"}));
  EXPECT_EQ(m.triangles, (std::vector<std::array<std::uint32_t, 3>>{{0, 1, 2}, {2, 3, 0}}));
  EXPECT_EQ(m.crs_wkt, "EPSG:2263");
}

TEST(LandXml, MalformedXmlIsReportedWithItsLine) {
  const std::string head = "<LandXML>\n<Surfaces>\n<Surface>\n<Definition surfType=\"TIN\">\n";
  const std::string tail = "</Definition>\n</Surface>\n</Surfaces>\n</LandXML>\n";
  EXPECT_EQ(landxml_error(""), "s.xml: malformed XML: no root element");
  EXPECT_EQ(landxml_error("<LandXML>\n<Units>\n</LandXML>\n"),
            "s.xml:3: malformed XML: end tag 'LandXML' does not match start tag 'Units' (line 2)");
  EXPECT_EQ(landxml_error("<LandXML>\n<Units>\n"),
            "s.xml:3: malformed XML: unexpected end of file: element 'Units' (line 2) is not closed");
  EXPECT_EQ(landxml_error("<LandXML>\n<P id=1>"),
            "s.xml:2: malformed XML: the value of attribute 'id' of 'P' is not quoted");
  EXPECT_EQ(landxml_error("<LandXML a=\"1\" a=\"2\"/>"), "s.xml:1: malformed XML: duplicate attribute 'a' of 'LandXML'");
  EXPECT_EQ(landxml_error("<LandXML>\n\n<P id=\"1\">1 &nbsp; 2</P></LandXML>"),
            "s.xml:3: malformed XML: unknown entity '&nbsp;'");
  EXPECT_EQ(landxml_error("<LandXML></LandXML>\n<LandXML/>"), "s.xml:2: malformed XML: a second root element 'LandXML'");
  EXPECT_EQ(landxml_error("<LandXML/>\ntrailing"), "s.xml:2: malformed XML: text outside the root element: 'trailing'");
  EXPECT_EQ(landxml_error("<!DOCTYPE x>\n<LandXML/>"), "s.xml:1: malformed XML: DOCTYPE declarations are not supported");
  EXPECT_EQ(landxml_error("<LandXML>\n<!-- open"), "s.xml:2: malformed XML: unterminated comment");
  EXPECT_EQ(landxml_error("<LandXML>\n<P\nid=\"1\"\n>x</P>\n<F"), "s.xml:5: malformed XML: unexpected end of file inside a tag");
  EXPECT_EQ(landxml_error("<LandXML>\n< P/></LandXML>"),
            "s.xml:2: malformed XML: expected an element name after '<', found ' '");
  EXPECT_EQ(landxml_error("<LandXML>\n<P id=\"1\"x=\"2\"/></LandXML>"),
            "s.xml:2: malformed XML: expected '>' or '/>' in tag 'P', found 'x'");
  // LandXML content.
  EXPECT_EQ(landxml_error("<Survey/>"), "s.xml:1: root element is 'Survey', expected 'LandXML'");
  EXPECT_EQ(landxml_error("<LandXML>\n</LandXML>"), "s.xml: no <Surface> in the LandXML file");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 2</P>\n</Pnts>\n" + tail),
            "s.xml:6: expected 3 numbers (northing easting elevation) in <P>, found 2");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 abc 2</P>\n</Pnts>\n" + tail), "s.xml:6: 'abc' is not a number");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 2 nan</P>\n</Pnts>\n" + tail),
            "s.xml:6: elevation 'nan' is not finite");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P>1 2 3</P>\n</Pnts>\n" + tail), "s.xml:6: <P> without an 'id' attribute");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1.5\">1 2 3</P>\n</Pnts>\n" + tail),
            "s.xml:6: '1.5' is not a valid point id");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 2 3</P>\n<P id=\"1\">1 2 3</P>\n</Pnts>\n" + tail),
            "s.xml:7: duplicate point id 1 (first on line 6)");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 2 3</P>\n</Pnts>\n<Faces>\n<F>1 1</F>\n</Faces>\n" + tail),
            "s.xml:9: expected 3 point ids in <F>, found 2");
  EXPECT_EQ(landxml_error(head + "<Pnts>\n<P id=\"1\">1 2 3</P>\n</Pnts>\n<Faces>\n<F>1 1 4</F>\n</Faces>\n" + tail),
            "s.xml:9: face refers to point id 4, which is not in <Pnts>");
  EXPECT_EQ(landxml_error("<LandXML><Surfaces><Surface>\n<Definition surfType=\"grid\"/></Surface></Surfaces></LandXML>"),
            "s.xml:2: surface type 'grid' is not supported (only 'TIN')");
}

// ---- GeoPackage ---------------------------------------------------------------

namespace {

struct DatasetCloser {
  void operator()(GDALDataset* d) const { GDALClose(d); }
};

std::unique_ptr<GDALDataset, DatasetCloser> open_vector(const fs::path& path) {
  GDALAllRegister();
  return std::unique_ptr<GDALDataset, DatasetCloser>(
      GDALDataset::Open(path.c_str(), GDAL_OF_VECTOR | GDAL_OF_READONLY, nullptr, nullptr, nullptr));
}

}  // namespace

TEST(GeoPackage, ReadBackThroughGdalWithIdsDescriptionsAndCrs) {
  TempDir dir;
  Mesh mesh = square_mesh();
  mesh.vertices[4] = {0.1 + 0.2, 1.0 / 3.0, 5e-324};  // Values that only survive as exact doubles.
  mesh.crs_wkt = "EPSG:32633";
  write_mesh(dir / "t.gpkg", mesh.view());
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"t.gpkg"}));  // No temporary left.

  const auto dataset = open_vector(dir / "t.gpkg");
  ASSERT_TRUE(dataset);
  EXPECT_STREQ(dataset->GetDriver()->GetDescription(), "GPKG");
  OGRLayer* points = dataset->GetLayerByName("points");
  OGRLayer* triangles = dataset->GetLayerByName("triangles");
  ASSERT_TRUE(points && triangles);
  EXPECT_EQ(points->GetGeomType(), wkbPoint25D);
  EXPECT_EQ(triangles->GetGeomType(), wkbPolygon25D);  // Not GDAL's TIN or Triangle types.
  EXPECT_EQ(points->GetFeatureCount(), 5);
  EXPECT_EQ(triangles->GetFeatureCount(), 4);
  OGRSpatialReference utm;
  utm.importFromEPSG(32633);
  ASSERT_TRUE(points->GetSpatialRef());
  EXPECT_TRUE(points->GetSpatialRef()->IsSame(&utm));
  EXPECT_TRUE(triangles->GetSpatialRef()->IsSame(&utm));

  std::size_t i = 0;
  for (auto& feature : *points) {
    const OGRPoint* p = feature->GetGeometryRef()->toPoint();
    EXPECT_EQ(std::bit_cast<std::uint64_t>(p->getX()), std::bit_cast<std::uint64_t>(mesh.vertices[i][0]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(p->getY()), std::bit_cast<std::uint64_t>(mesh.vertices[i][1]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(p->getZ()), std::bit_cast<std::uint64_t>(mesh.vertices[i][2]));
    EXPECT_EQ(std::bit_cast<std::uint64_t>(feature->GetFieldAsDouble("elevation")), std::bit_cast<std::uint64_t>(mesh.vertices[i][2]));
    EXPECT_EQ(std::string(feature->GetFieldAsString("id")), mesh.vertex_ids[i]);
    EXPECT_EQ(std::string(feature->GetFieldAsString("description")), mesh.vertex_descriptions[i]);
    ++i;
  }
  std::size_t t = 0;
  for (auto& feature : *triangles) {
    const OGRLinearRing* ring = feature->GetGeometryRef()->toPolygon()->getExteriorRing();
    ASSERT_EQ(ring->getNumPoints(), 4);  // Closed.
    for (int k = 0; k < 4; ++k) {
      const auto& v = mesh.vertices[mesh.triangles[t][static_cast<std::size_t>(k % 3)]];
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ring->getX(k)), std::bit_cast<std::uint64_t>(v[0]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ring->getY(k)), std::bit_cast<std::uint64_t>(v[1]));
      EXPECT_EQ(std::bit_cast<std::uint64_t>(ring->getZ(k)), std::bit_cast<std::uint64_t>(v[2]));
    }
    EXPECT_EQ(feature->GetFieldAsInteger64("vertex_a"), mesh.triangles[t][0] + 1);
    ++t;
  }

  // And through tin's own reader.
  const Mesh back = read_mesh(dir / "t.gpkg");
  expect_bit_identical(mesh, back);
  EXPECT_EQ(back.vertex_ids, mesh.vertex_ids);
  EXPECT_EQ(back.vertex_descriptions, mesh.vertex_descriptions);
  OGRSpatialReference read_crs;
  ASSERT_EQ(read_crs.SetFromUserInput(back.crs_wkt.c_str()), OGRERR_NONE);
  EXPECT_TRUE(read_crs.IsSame(&utm));
}

TEST(GeoPackage, WithoutCrsIsUndefinedCartesian) {
  TempDir dir;
  Mesh mesh = tricky_mesh();
  mesh.triangles.clear();  // tricky_mesh's random triangles may repeat corners' x, y: keep to points
  mesh.vertices.resize(40);
  write_mesh(dir / "t.gpkg", mesh.view());
  const auto dataset = open_vector(dir / "t.gpkg");
  ASSERT_TRUE(dataset);
  const OGRSpatialReference* srs = dataset->GetLayerByName("points")->GetSpatialRef();
  ASSERT_TRUE(srs);
  EXPECT_STREQ(srs->GetName(), "Undefined Cartesian SRS");
  const Mesh back = read_mesh(dir / "t.gpkg");
  expect_bit_identical(mesh, back);
  EXPECT_EQ(back.crs_wkt, "");
  EXPECT_TRUE(back.vertex_ids.empty());
}

TEST(GeoPackage, FailuresLeaveNothingBehind) {
  TempDir dir;
  EXPECT_TRUE(write_error_of([&] { write_mesh(dir / "no" / "t.gpkg", square_mesh().view()); })
                  .starts_with((dir / "no" / "t.gpkg").string() + ": cannot create temporary directory"));
  Mesh bad_crs = square_mesh();
  bad_crs.crs_wkt = "not a CRS";
  EXPECT_EQ(write_error_of([&] { write_mesh(dir / "t.gpkg", bad_crs.view()); }),
            (dir / "t.gpkg").string() + ": the coordinate reference system is not understood by GDAL");
  EXPECT_TRUE(dir.entries().empty());
  dir.write("junk.gpkg", "not a database\n");
  EXPECT_TRUE(parse_error_of([&] { read_mesh(dir / "junk.gpkg"); })
                  .starts_with((dir / "junk.gpkg").string() + ": cannot open as GeoPackage: "));
  EXPECT_EQ(parse_error_of([&] { read_mesh(dir / "none.gpkg"); }),
            (dir / "none.gpkg").string() + ": cannot open: No such file or directory");
}

// ---- rasters ------------------------------------------------------------------

namespace {

double plane(double x, double y) { return 0.75 * x - 0.5 * y + 12.25; }

// Irregular points on a plane inside a convex heptagon, triangulated as a fan
// from the centre plus inner points attached... kept simple: a fan over the
// hull and its centre, so that cells on shared edges occur too.
Mesh planar_tin() {
  Mesh mesh;
  const double cx = 503.3, cy = 4127.9;
  mesh.vertices.push_back({cx, cy, plane(cx, cy)});
  const int n = 7;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n + 0.1, r = 40 + 7 * (k % 3);
    const double x = cx + r * std::cos(a), y = cy + r * std::sin(a);
    mesh.vertices.push_back({x, y, plane(x, y)});
  }
  for (std::uint32_t k = 0; k < n; ++k) mesh.triangles.push_back({0, 1 + k, 1 + (k + 1) % n});
  return mesh;
}

// Whether (x, y) is inside the convex polygon given counter-clockwise.
bool inside(const Mesh& mesh, double x, double y) {
  for (std::size_t k = 1; k < mesh.vertices.size(); ++k) {
    const auto& p = mesh.vertices[k];
    const auto& q = mesh.vertices[k + 1 < mesh.vertices.size() ? k + 1 : 1];
    if ((q[0] - p[0]) * (y - p[1]) - (q[1] - p[1]) * (x - p[0]) < 0) return false;
  }
  return true;
}

void expect_plane_values(const Mesh& mesh, const Raster& r) {
  std::size_t inside_cells = 0, outside_cells = 0;
  for (std::size_t row = 0; row < r.rows; ++row)
    for (std::size_t column = 0; column < r.columns; ++column) {
      const double x = r.centre_x(column), y = r.centre_y(row);
      if (inside(mesh, x, y)) {
        ++inside_cells;
        EXPECT_NEAR(r.at(column, row), plane(x, y), 1e-9) << column << ", " << row;
      } else {
        ++outside_cells;
        EXPECT_EQ(r.at(column, row), r.nodata) << column << ", " << row;
      }
    }
  EXPECT_GT(inside_cells, 100u);
  EXPECT_GT(outside_cells, 100u);
}

}  // namespace

TEST(Rasterize, PlanarTinGivesThePlaneInsideAndNodataOutside) {
  const Mesh mesh = planar_tin();
  std::size_t calls = 0;
  const Raster r = rasterize(mesh.view(), 1.5, -9999, [&](std::size_t, std::size_t) { ++calls; });
  EXPECT_GT(calls, 0u);
  EXPECT_EQ(r.west, std::min_element(mesh.vertices.begin(), mesh.vertices.end(),
                                     [](const auto& a, const auto& b) { return a[0] < b[0]; })->at(0));
  expect_plane_values(mesh, r);
}

TEST(Rasterize, RejectsBadCellSizes) {
  const Mesh mesh = planar_tin();
  EXPECT_THROW(rasterize(mesh.view(), 0), std::invalid_argument);
  EXPECT_THROW(rasterize(mesh.view(), -1), std::invalid_argument);
  EXPECT_THROW(rasterize(mesh.view(), 1e-6), std::invalid_argument);  // 10^15 cells
}

TEST(Raster, GeoTiffAndAsciiGridReadBackThroughGdal) {
  TempDir dir;
  const Mesh mesh = planar_tin();
  Raster r = rasterize(mesh.view(), 2.0);
  r.crs_wkt = "EPSG:32633";
  for (const char* name : {"dem.tif", "dem.asc"}) {
    write_raster(dir / name, r);
    const Raster back = read_raster(dir / name);
    ASSERT_EQ(back.columns, r.columns) << name;
    ASSERT_EQ(back.rows, r.rows) << name;
    EXPECT_EQ(back.nodata, -9999.0) << name;
    EXPECT_NEAR(back.west, r.west, 1e-9) << name;   // The ASCII grid's header has 12 decimals.
    EXPECT_NEAR(back.north, r.north, 1e-9) << name;
    EXPECT_EQ(back.cell_size, 2.0) << name;
    for (std::size_t k = 0; k < r.values.size(); ++k) ASSERT_EQ(back.values[k], r.values[k]) << name << " cell " << k;
    OGRSpatialReference utm, read_crs;
    utm.importFromEPSG(32633);
    ASSERT_EQ(read_crs.SetFromUserInput(back.crs_wkt.c_str()), OGRERR_NONE) << name;
    EXPECT_TRUE(read_crs.IsSame(&utm)) << name;
    expect_plane_values(mesh, back);
  }
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"dem.asc", "dem.prj", "dem.tif"}));
  EXPECT_EQ(write_error_of([&] { write_raster(dir / "dem.png", r); }),
            (dir / "dem.png").string() + ": unknown raster format extension '.png' (supported: .asc, .tif, .tiff)");
}

// ---- tin info's measures ------------------------------------------------------

TEST(MeshStatistics, SquareWithASlope) {
  Mesh mesh;
  mesh.vertices = {{0, 0, 0}, {2, 0, 0}, {2, 2, 2}, {0, 2, 2}};  // Rises 1 per unit of y.
  mesh.triangles = {{0, 1, 2}, {0, 2, 3}};
  const MeshStatistics s = mesh_statistics(mesh.view());
  EXPECT_EQ(s.vertices, 4u);
  EXPECT_EQ(s.triangles, 2u);
  EXPECT_EQ(s.min_xy, (std::array<double, 2>{0, 0}));
  EXPECT_EQ(s.max_xy, (std::array<double, 2>{2, 2}));
  EXPECT_EQ(s.max_z, 2.0);
  EXPECT_DOUBLE_EQ(s.planimetric_area, 4.0);
  EXPECT_DOUBLE_EQ(s.surface_area, 4.0 * std::sqrt(2.0));
  EXPECT_DOUBLE_EQ(s.minimum_angle_degrees, 45.0);
  EXPECT_EQ(s.boundary_edges, 4u);
  EXPECT_DOUBLE_EQ(s.hull_length, 8.0);
}

// ---- unprintable bytes in messages ---------------------------------------------

namespace {

// True when the message holds no control byte and is well-formed UTF-8.
bool printable_message(const std::string& m) {
  for (std::size_t i = 0; i < m.size();) {
    const auto c = static_cast<unsigned char>(m[i]);
    if (c < 0x20 || c == 0x7f) return false;
    if (c < 0x80) {
      ++i;
      continue;
    }
    const std::size_t n = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC2 ? 2 : 0;
    if (n == 0 || i + n > m.size()) return false;
    for (std::size_t k = 1; k < n; ++k)
      if ((static_cast<unsigned char>(m[i + k]) & 0xC0) != 0x80) return false;
    i += n;
  }
  return true;
}

}  // namespace

TEST(Printable, BinaryGarbageNeverReachesTheMessageRaw) {
  TempDir dir;
  std::mt19937 random(7);
  for (int trial = 0; trial < 20; ++trial) {
    std::string garbage(200, '\0');
    for (char& c : garbage) c = static_cast<char>(random());
    for (const char* name : {"g.xyz", "g.off", "g.ply", "g.obj", "g.xml"}) {
      const std::string prefix = std::string(name) == "g.off" ? "OFF\n" : std::string(name) == "g.ply" ? "ply\nformat ascii 1.0\n" : "";
      dir.write(name, prefix + garbage);
      const std::string message = std::string(name) == "g.xyz" ? parse_error_of([&] { read_point_table(dir / name); })
                                                               : parse_error_of([&] { read_mesh(dir / name); });
      ASSERT_NE(message, "<no exception>") << name;
      EXPECT_TRUE(printable_message(message)) << name << ": " << message;
    }
  }
  dir.write("g.xyz", "1 2 3\n\x01\xff\xc3\xa9t\xe2\x82 4 5\n");
  EXPECT_EQ(parse_error_of([&] { read_point_table(dir / "g.xyz"); }),
            (dir / "g.xyz").string() + ":2: '\\x01\\xff\xc3\xa9t\\xe2\\x82' is not a number");
}

TEST(Printable, EveryParseErrorReasonIsEscapedOnce) {
  const ParseError raw("f.txt", 3, std::string("bad byte \x1b[31m\xff here"));
  EXPECT_STREQ(raw.what(), "f.txt:3: bad byte \\x1b[31m\\xff here");
  EXPECT_EQ(raw.reason, "bad byte \\x1b[31m\\xff here");
  const ParseError escaped("f.txt", 3, raw.reason);  // Already escaped: unchanged.
  EXPECT_EQ(escaped.reason, raw.reason);
  const ParseError accents("f.txt", 0, "point 'Hôtel de Ville' \xe2\x86\x92 ok");
  EXPECT_STREQ(accents.what(), "f.txt: point 'Hôtel de Ville' \xe2\x86\x92 ok");
}
