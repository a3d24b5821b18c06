// tin rasterize TIN -o DEM --cell SIZE: the TIN interpolated on a grid.
#include <cstdio>
#include <filesystem>
#include <stdexcept>
#include <string>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "progress.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/raster.hpp"
#include "tin_io/rasterize.hpp"

namespace tin::cli {

const char* const kRasterizeUsage =
    "usage: tin rasterize TIN -o DEM --cell SIZE [options]\n"
    "  TIN                   .off, .ply, .obj, .xml (LandXML), .gpkg\n"
    "  -o, --output FILE     the grid: .asc (ESRI ASCII grid) or .tif/.tiff (GeoTIFF, Float64)\n"
    "                        (written to a temporary file, then renamed)\n"
    "  --cell SIZE           cell size in the units of x and y (square cells)\n"
    "  --format NAME         aaigrid or gtiff, whatever the extension\n"
    "  --input-format NAME   the TIN's format whatever its extension\n"
    "  --nodata VALUE        the value of cells outside the TIN (default -9999)\n"
    "  --crs TEXT            the coordinate reference system (EPSG:32633, WKT, ...), replacing the TIN's\n"
    "  --quiet               no progress bar and no messages\n"
    "Each cell gets the TIN's linear interpolation at its centre; the grid's north-west corner\n"
    "is the TIN's (min x, max y). Cells outside the TIN's hull are nodata.\n"
    "exit status: 0 done, 1 bad input or failed output, 2 bad command line\n";

int rasterize_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kRasterizeUsage, stdout);
    return 0;
  }
  const Arguments args(raw, {"output", "cell", "format", "input-format", "nodata", "crs"}, {"quiet"});
  if (args.positional().size() != 1) throw UsageError(std::string("expected one TIN\n") + kRasterizeUsage);
  const auto output_arg = args.value("output");
  if (!output_arg) throw UsageError(std::string("missing -o OUTPUT\n") + kRasterizeUsage);
  const auto cell_arg = args.value("cell");
  if (!cell_arg) throw UsageError(std::string("missing --cell SIZE\n") + kRasterizeUsage);
  const double cell = parse_number("cell", *cell_arg);
  if (!(cell > 0)) throw UsageError("--cell takes a positive size, not '" + *cell_arg + "'");
  const double nodata = args.value("nodata") ? parse_number("nodata", *args.value("nodata")) : -9999.0;
  const std::filesystem::path input = args.positional()[0], output = *output_arg;
  std::optional<io::RasterFormat> format;
  if (const auto name = args.value("format")) {
    format = io::raster_format_from_name(*name);
    if (!format) throw UsageError("unknown raster format '" + *name + "' (supported: aaigrid, gtiff)");
  } else {
    format = io::raster_format_from_path(output);
    if (!format)
      throw UsageError("cannot tell the raster format of '" + output.string() + "' (supported: " +
                       std::string(io::supported_raster_extensions()) + ")");
  }
  const bool quiet = args.flag("quiet");

  io::Mesh mesh = io::read_mesh(input, input_mesh_format(input, args.value("input-format")));
  if (const auto crs = args.value("crs")) mesh.crs_wkt = *crs;
  io::Raster raster;
  {
    Progress progress("rasterize", quiet);
    try {
      raster = io::rasterize(mesh.view(), cell, nodata,
                             [&](std::size_t done, std::size_t total) { progress.update(done, total); });
    } catch (const std::invalid_argument& e) {
      throw io::ParseError(input.string(), 0, e.what());  // e.g. too many cells for this TIN's extent
    }
  }
  io::write_raster(output, raster, *format);
  if (!quiet)
    std::fprintf(stderr, "tin rasterize: wrote %s: %zu columns, %zu rows, cell %s\n", output.string().c_str(),
                 raster.columns, raster.rows, cell_arg->c_str());
  return 0;
}

}  // namespace tin::cli
