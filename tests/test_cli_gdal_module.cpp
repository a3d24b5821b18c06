// GDAL as a module that tin loads on first use (io/src/gdal_module.hpp): a
// command that touches no GDAL format does not load GDAL at all (the dynamic
// loader's own trace, LD_DEBUG=libs, is the witness, and a GDAL format in
// the same trace shows that it would see GDAL), the GDAL formats still work
// through the CLI, and without the module they fail with the documented
// message while every other format keeps working; a module of another
// interface version, or a file that is no module, is refused with its reason.
#include <gtest/gtest.h>

#include <string>

#include "cli_fixture.hpp"
#include "gdal_module_interface.hpp"

namespace {

namespace fs = std::filesystem;
using cli_fixture::Cli;
using cli_fixture::Outcome;

// The module is found the usual way (a TIN_GDAL_MODULE of the caller's is
// not inherited: empty means unset).
const std::string found = "TIN_GDAL_MODULE=";
const std::string traced = found + " LD_DEBUG=libs";

class GdalModule : public Cli {
 protected:
  // Five points, their TIN as OFF, and a GeoTIFF of it.
  void SetUp() override {
    Cli::SetUp();
    points_ = file("p.xyz", "0 0 1\n4 0 2\n0 4 3\n4 4 4\n2 1.5 5\n");
    tin_ = dir_ / "t.off";
    ASSERT_EQ(run("build " + points_.string() + " -o " + tin_.string() + " --quiet", found).exit_code, 0);
    raster_ = dir_ / "d.tif";
    const Outcome r = run("rasterize " + tin_.string() + " -o " + raster_.string() + " --cell 1 --quiet", found);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  // TIN_GDAL_MODULE set to `module`.
  static std::string without(const fs::path& module) { return "TIN_GDAL_MODULE=" + module.string(); }
  static bool loads_gdal(const Outcome& r) { return r.err.find("libgdal.so") != std::string::npos; }

  fs::path points_, tin_, raster_;
};

TEST_F(GdalModule, CommandsWithoutGdalFormatsDoNotLoadGdal) {
  // The witness first: the trace of a GeoTIFF read names libgdal.
  const Outcome tif = run("build " + raster_.string() + " -o " + (dir_ / "r.off").string(), traced);
  ASSERT_EQ(tif.exit_code, 0) << tif.err;
  ASSERT_TRUE(loads_gdal(tif)) << tif.err;
  ASSERT_NE(tif.err.find("calling init: "), std::string::npos);

  const Outcome help = run("--help", traced);
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_FALSE(loads_gdal(help)) << help.err;
  EXPECT_NE(help.err.find("calling init: "), std::string::npos) << "LD_DEBUG gave no trace";
  for (const std::string& command :
       {"build " + points_.string() + " -o " + (dir_ / "b.ply").string(),
        "convert " + tin_.string() + " -o " + (dir_ / "c.xml").string(), "info " + tin_.string(),
        "session create " + (dir_ / "site.gpkg").string() + " --from " + points_.string(),
        "session add " + (dir_ / "site.gpkg").string() + " 6 1 3 7", "session info " + (dir_ / "site.gpkg").string()}) {
    const Outcome r = run(command, traced);
    EXPECT_EQ(r.exit_code, 0) << command << "\n" << r.err;
    EXPECT_FALSE(loads_gdal(r)) << command;
  }
}

TEST_F(GdalModule, GdalFormatsWorkThroughTheModule) {
  // 4 x 4 cells of 1 m over the 4 m square: every cell centre is a point.
  const fs::path gpkg = dir_ / "r.gpkg", asc = dir_ / "r.asc";
  Outcome r = run("build " + raster_.string() + " -o " + gpkg.string(), found);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("wrote " + gpkg.string() + ": 16 vertices, 18 triangles"), std::string::npos) << r.err;
  r = run("info " + gpkg.string(), found);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("points:            16\n"), std::string::npos) << r.out;
  r = run("rasterize " + gpkg.string() + " -o " + asc.string() + " --cell 0.5 --quiet", found);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(fs::exists(asc));
}

TEST_F(GdalModule, WithoutTheModuleGdalFormatsFailAndOthersWork) {
  const fs::path missing = dir_ / "missing" / "libtin_io_gdal.so";
  const std::string reason = ") could not be loaded: " + missing.string() +
                             ": cannot open shared object file: No such file or directory\n";
  const std::string module = "the GDAL module (" + missing.string();

  Outcome r = run("build " + raster_.string() + " -o " + (dir_ / "r.off").string(), without(missing));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + raster_.string() + ": reading a raster needs GDAL, and " + module + reason);
  EXPECT_FALSE(fs::exists(dir_ / "r.off"));

  const fs::path layer = file("spots.geojson", R"({"type": "FeatureCollection", "features": []})");
  r = run("build " + layer.string() + " -o " + (dir_ / "l.off").string(), without(missing));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + layer.string() + ": reading a vector layer needs GDAL, and " + module + reason);

  const fs::path gpkg = dir_ / "t.gpkg";
  r = run("convert " + tin_.string() + " -o " + gpkg.string(), without(missing));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin convert: " + gpkg.string() + ": writing a GeoPackage needs GDAL, and " + module + reason);

  const fs::path tif = dir_ / "u.tif";
  r = run("rasterize " + tin_.string() + " -o " + tif.string() + " --cell 1 --quiet", without(missing));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin rasterize: " + tif.string() + ": writing a GeoTIFF needs GDAL, and " + module + reason);

  // Nothing was left behind: no output, no temporary.
  std::size_t entries = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir_)) ++entries;
  EXPECT_EQ(entries, 6u);  // p.xyz t.off d.tif spots.geojson stdout.txt stderr.txt

  // Every other format works without GDAL.
  r = run("build " + points_.string() + " -o " + (dir_ / "x.ply").string(), without(missing));
  EXPECT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("5 vertices, 4 triangles"), std::string::npos) << r.err;
  r = run("convert " + tin_.string() + " -o " + (dir_ / "x.xml").string(), without(missing));
  EXPECT_EQ(r.exit_code, 0) << r.err;
}

TEST_F(GdalModule, AFileThatIsNoModuleIsReportedWithTheLoadersReason) {
  const fs::path bogus = file("bogus.so", std::string(256, 'x'));
  const Outcome r = run("info " + (dir_ / "none.gpkg").string(), without(bogus));
  EXPECT_EQ(r.exit_code, 1);
  const std::string expected = "tin info: " + (dir_ / "none.gpkg").string() +
                               ": reading a GeoPackage needs GDAL, and the GDAL module (" + bogus.string() +
                               ") could not be loaded: " + bogus.string() + ": invalid ELF header\n";
  EXPECT_EQ(r.err, expected);
}

TEST_F(GdalModule, AModuleOfAnotherVersionOrWithoutTheEntryIsRefused) {
  const fs::path stale = TIN_STALE_MODULE, without_entry = TIN_MODULE_WITHOUT_ENTRY;
  const std::string doing = ": reading a raster needs GDAL, and the GDAL module (";
  const auto version = tin::io::detail::gdal_module_interface_version;
  Outcome r = run("build " + raster_.string() + " -o " + (dir_ / "r.off").string(), without(stale));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + raster_.string() + doing + stale.string() +
                       ") could not be loaded: it has interface version " + std::to_string(version + 1) +
                       ", this tin needs version " + std::to_string(version) + "\n");
  r = run("build " + raster_.string() + " -o " + (dir_ / "r.off").string(), without(without_entry));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_EQ(r.err, "tin build: " + raster_.string() + doing + without_entry.string() + ") could not be loaded: " +
                       without_entry.string() + ": undefined symbol: tin_io_gdal_table\n");
  EXPECT_FALSE(fs::exists(dir_ / "r.off"));
}

}  // namespace
