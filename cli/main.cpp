// tin: build and edit terrain TINs that stay exactly Delaunay.
#include <cstdio>
#include <exception>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "commands.hpp"

namespace {

constexpr const char* kUsage =
    "usage: tin COMMAND [ARGS]\n"
    "commands:\n"
    "  build        triangulate a point file into a TIN (.off, .ply, .obj, .xml, .gpkg)\n"
    "  replay       apply an edit script (add, remove, undo, redo) and write the TIN\n"
    "  session      edit a survey site kept in one GeoPackage file (add, remove, move, undo, log, ...)\n"
    "  convert      a TIN from one format to another\n"
    "  info         points, triangles, extent, areas, minimum angle and hull length of a TIN\n"
    "  verify       check a TIN against CGAL's Delaunay triangulation of its points\n"
    "  rasterize    the TIN interpolated on a grid (.asc, .tif)\n"
    "  experiments  rerun the paper's Section 5 experiments and more (report, JSON, figures)\n"
    "run 'tin COMMAND --help' for the options of a command\n"
    "messages and progress go to standard error, data to standard output only when asked\n"
    "exit status: 0 done, 1 bad input or failed output (the message names file and line),\n"
    "             2 bad command line, 3 'tin verify': the TIN is not the Delaunay triangulation,\n"
    "             'tin session': the site is locked by another edit\n";

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h") {
    std::fputs(kUsage, args.empty() ? stderr : stdout);
    return args.empty() ? 2 : 0;
  }
  const std::string command = args[0];
  args.erase(args.begin());
  try {
    if (command == "build") return tin::cli::build_command(args);
    if (command == "replay") return tin::cli::replay_command(args);
    if (command == "session") return tin::cli::session_command(args);
    if (command == "experiments") return tin::cli::experiments_command(args);
    if (command == "convert") return tin::cli::convert_command(args);
    if (command == "info") return tin::cli::info_command(args);
    if (command == "verify") return tin::cli::verify_command(args);
    if (command == "rasterize") return tin::cli::rasterize_command(args);
    std::fprintf(stderr, "tin: unknown command '%s'\n%s", command.c_str(), kUsage);
    return 2;
  } catch (const tin::cli::UsageError& e) {
    std::fprintf(stderr, "tin %s: %s\n", command.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tin %s: %s\n", command.c_str(), e.what());
    return 1;
  }
}
