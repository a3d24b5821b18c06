// tin convert IN -o OUT: a TIN from one mesh format to another.
#include <cstdio>
#include <filesystem>
#include <string>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "tin_io/mesh_reader.hpp"
#include "tin_io/mesh_writer.hpp"

namespace tin::cli {

const char* const kConvertUsage =
    "usage: tin convert IN -o OUT [options]\n"
    "  IN                    a TIN: .off, .ply (ASCII or binary), .obj, .xml (LandXML 1.2), .gpkg\n"
    "  -o, --output FILE     the TIN, format by extension: .off .ply .obj .xml .gpkg\n"
    "                        (written to a temporary file, then renamed)\n"
    "  --format NAME         output format whatever the extension:\n"
    "                        off, ply (binary), ply-ascii, obj, landxml, gpkg\n"
    "  --input-format NAME   input format whatever the extension (same names)\n"
    "  --ascii, --ply-ascii  write PLY as ASCII (default: binary little-endian)\n"
    "  --crs TEXT            the coordinate reference system to record (EPSG:32633, WKT, ...),\n"
    "                        replacing the input's; kept by LandXML and GeoPackage\n"
    "  --quiet               no messages on standard error\n"
    "Point ids, descriptions and the CRS pass through where both formats hold them.\n"
    "exit status: 0 done, 1 bad input or failed output, 2 bad command line\n";

int convert_command(const std::vector<std::string>& raw) {
  if (!raw.empty() && (raw[0] == "--help" || raw[0] == "-h")) {
    std::fputs(kConvertUsage, stdout);
    return 0;
  }
  const Arguments args(raw, {"output", "format", "input-format", "crs"}, {"ascii", "ply-ascii", "quiet"});
  if (args.positional().size() != 1) throw UsageError(std::string("expected one input TIN\n") + kConvertUsage);
  const auto output_arg = args.value("output");
  if (!output_arg) throw UsageError(std::string("missing -o OUTPUT\n") + kConvertUsage);
  const std::filesystem::path input = args.positional()[0], output = *output_arg;
  const io::MeshFormat in_format = input_mesh_format(input, args.value("input-format"));
  const io::MeshFormat out_format = output_mesh_format(output, args.value("format"), ascii_requested(args));

  io::Mesh mesh = io::read_mesh(input, in_format);
  if (const auto crs = args.value("crs")) mesh.crs_wkt = *crs;
  io::write_mesh(output, mesh.view(), out_format);
  if (!args.flag("quiet"))
    std::fprintf(stderr, "tin convert: wrote %s (%s): %zu vertices, %zu triangles\n", output.string().c_str(),
                 std::string(io::mesh_format_name(out_format)).c_str(), mesh.vertices.size(), mesh.triangles.size());
  return 0;
}

}  // namespace tin::cli
