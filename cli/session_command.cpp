// tin session VERB SITE ...: survey editing sessions kept in one GeoPackage
// site file. Every verb is a call of tin_session's Session; this file only
// reads the command line and prints what the call returned.
#include <charconv>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "command_options.hpp"
#include "commands.hpp"
#include "geographic_options.hpp"
#include "point_input_options.hpp"
#include "tin_io/errors.hpp"
#include "tin_io/mesh_writer.hpp"
#include "tin_io/point_input.hpp"
#include "tin_io/whole_file.hpp"
#include "tin_session/session.hpp"
#include "tin_session/site_error.hpp"

namespace tin::cli {

const char* const kSessionUsage =
    "usage: tin session VERB SITE.gpkg [ARGS] [options]\n"
    "verbs that change the site (each one transaction, one version):\n"
    "  create SITE [--from POINTS...] [--lonlat|--utm [ZONE]|--local] [--format ...]\n"
    "                          a new site, optionally with the points of files (PNEZD, XYZ, LAS, ...)\n"
    "  add SITE ID X Y Z [--desc TEXT]     a new point\n"
    "  remove SITE ID                      remove a point (a blunder)\n"
    "  move SITE ID X Y Z [--desc TEXT]    correct a point's coordinates and elevation\n"
    "  apply SITE SCRIPT       an edit script (add, remove, move, undo, redo; see tin replay) as one\n"
    "                          version; a bad line rejects the whole script\n"
    "  import SITE POINTS... [--update]    a day's shots; ids in the site already are an error unless\n"
    "                          --update (then they are moved)\n"
    "  disable SITE VERSION    switch one version's edit off, as a new version\n"
    "  enable SITE VERSION     switch it on again, as a new version\n"
    "  undo SITE [K]           go K versions back (default 1); redo SITE [K] forward again\n"
    "  restore SITE VERSION    make VERSION current (an edit after it drops the later versions)\n"
    "verbs that only look:\n"
    "  log SITE                the versions: time, command, points added/removed/moved ('*' current)\n"
    "  diff SITE V1 V2         points added, removed and moved from V1 to V2, triangles changed\n"
    "  export SITE -o OUTPUT [--version V]   the TIN as .off, .ply or .obj\n"
    "  info SITE               points, triangles, versions, frame and CRS\n"
    "options:\n"
    "  --wait                  wait for another process's edit to finish instead of failing after 2 s\n"
    "exit codes: 0 done, 1 bad input or edit (nothing changed), 2 bad command line,\n"
    "            3 site is locked by another edit\n"
    "coordinate frame options (create):\n"
    "  --lonlat, --utm [ZONE], --local, --normalize   as in 'tin build --help': the frame is fitted to\n"
    "                          the --from points, kept in the site and used for every later point;\n"
    "                          the layers keep the user's own coordinates (EPSG:4326 for lon/lat)\n";

namespace {

double number(const std::string& text, const char* what) {
  double value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw UsageError(std::string(what) + " '" + text + "' is not a number");
  if (!std::isfinite(value)) throw UsageError(std::string(what) + " '" + text + "' is not finite");
  return value;
}

std::uint64_t whole(const std::string& text, const char* what) {
  std::uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw UsageError(std::string(what) + " '" + text + "' is not a whole number");
  return value;
}

void expect_positionals(const Arguments& args, std::size_t low, std::size_t high, const char* form) {
  const std::size_t n = args.positional().size();
  if (n < low || n > high) throw UsageError(std::string("expected 'tin session ") + form + "'");
}

std::string plural(std::uint64_t n, const char* word) {
  return std::to_string(n) + " " + word + (n == 1 ? "" : "s");
}

void report(const char* verb, const session::EditSummary& s) {
  for (const std::string& warning : s.warnings) std::fprintf(stderr, "tin session %s: %s\n", verb, warning.c_str());
  std::fprintf(stderr, "tin session %s: version %llu: %s added, %llu removed, %llu moved; triangles %llu removed, %llu added\n",
               verb, static_cast<unsigned long long>(s.version), plural(s.added, "point").c_str(),
               static_cast<unsigned long long>(s.removed), static_cast<unsigned long long>(s.moved),
               static_cast<unsigned long long>(s.triangles_removed),
               static_cast<unsigned long long>(s.triangles_added));
}

io::PointTable read_inputs(const std::vector<std::string>& inputs, const Arguments& args) {
  const io::PointReadOptions options = point_read_options(args);
  for (const std::string& input : inputs) io::resolve_point_format(input, options);
  io::PointTable table;
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    io::PointTable more = io::read_point_table(inputs[k], options);
    if (k == 0)
      table = std::move(more);
    else
      io::append_points(table, std::move(more));
  }
  return table;
}

// The command as typed, without the site's own name.
std::string history_text(const std::string& verb, const std::vector<std::string>& raw, const std::string& site) {
  std::string text = verb;
  bool site_skipped = false;
  for (const std::string& word : raw) {
    if (!site_skipped && word == site) {
      site_skipped = true;
      continue;
    }
    text += " " + word;
  }
  return text;
}

int run(const std::string& verb, const std::vector<std::string>& raw) {
  std::set<std::string> valued = point_input_option_names();
  valued.insert({"from", "desc", "output", "version"});
  const bool creating = verb == "create";
  const Arguments args(creating ? expand_optional_utm_zone(raw) : raw,
                       creating ? with_geographic_valued_options(valued) : valued,
                       creating ? with_geographic_flags({"wait", "update"}) : std::set<std::string>{"wait", "update"});
  if (args.positional().empty()) throw UsageError("expected a SITE file\n" + std::string(kSessionUsage));
  const std::string site = args.positional()[0];
  const std::vector<std::string>& p = args.positional();
  const std::string command = history_text(verb, raw, site);

  if (creating) {
    const GeographicOptions geographic = parse_geographic_options(args);
    if (args.value("output-coordinates"))
      throw UsageError("--output-coordinates does not apply to a site (its layers keep the points' own coordinates)");
    std::vector<std::string> inputs;
    if (args.value("from")) inputs.push_back(*args.value("from"));
    inputs.insert(inputs.end(), p.begin() + 1, p.end());
    if (!args.value("from") && p.size() > 1) throw UsageError("point files follow --from");
    session::CreateRequest request;
    const io::PointTable table = inputs.empty() ? io::PointTable{} : read_inputs(inputs, args);
    if (!inputs.empty()) request.points = &table, request.points_name = inputs.front();
    if (geographic.active) request.frame = geographic.request;
    request.command = command;
    report("create", session::Session::create(site, request));
    return 0;
  }

  session::Session s(site, args.flag("wait"));
  if (s.upgraded_layout())
    std::fprintf(stderr, "tin session: %s: upgraded from layout %lld to %lld; the old file is kept as %s\n",
                 site.c_str(), static_cast<long long>(*s.upgraded_layout()), static_cast<long long>(session::kLayoutVersion),
                 session::Site::upgrade_backup(site).string().c_str());
  if (verb == "add" || verb == "move") {
    expect_positionals(args, 5, 5, verb == "add" ? "add SITE ID X Y Z" : "move SITE ID X Y Z");
    const session::SurveyPoint point{p[1], number(p[2], "x"), number(p[3], "y"), number(p[4], "z"), args.value("desc")};
    report(verb.c_str(), verb == "add" ? s.add(point, command) : s.move(point, command));
  } else if (verb == "remove") {
    expect_positionals(args, 2, 2, "remove SITE ID");
    report("remove", s.remove(p[1], command));
  } else if (verb == "apply") {
    expect_positionals(args, 2, 2, "apply SITE SCRIPT");
    report("apply", s.apply(io::read_whole_file(p[1]), p[1], command));
  } else if (verb == "import") {
    expect_positionals(args, 2, 1000000, "import SITE POINTS...");
    const std::vector<std::string> inputs(p.begin() + 1, p.end());
    report("import", s.import(read_inputs(inputs, args), inputs.front(), args.flag("update"), command));
  } else if (verb == "disable" || verb == "enable" || verb == "restore") {
    expect_positionals(args, 2, 2, (verb + " SITE VERSION").c_str());
    const std::uint64_t v = whole(p[1], "VERSION");
    report(verb.c_str(), verb == "disable" ? s.disable(v, command) : verb == "enable" ? s.enable(v, command) : s.restore(v));
  } else if (verb == "undo" || verb == "redo") {
    expect_positionals(args, 1, 2, (verb + " SITE [K]").c_str());
    const std::uint64_t k = p.size() == 2 ? whole(p[1], "K") : 1;
    if (k == 0) throw UsageError("K must be at least 1");
    report(verb.c_str(), verb == "undo" ? s.undo(k) : s.redo(k));
  } else if (verb == "log") {
    expect_positionals(args, 1, 1, "log SITE");
    const session::SiteState state = s.state();
    std::printf("  version  time                      added removed  moved  command\n");
    for (const session::VersionRecord& r : s.log())
      std::printf("%c %7llu  %-24s %6llu %7llu %6llu  %s\n", r.version == state.current ? '*' : ' ',
                  static_cast<unsigned long long>(r.version), r.time.c_str(), static_cast<unsigned long long>(r.added),
                  static_cast<unsigned long long>(r.removed), static_cast<unsigned long long>(r.moved),
                  r.command.c_str());
  } else if (verb == "diff") {
    expect_positionals(args, 3, 3, "diff SITE V1 V2");
    const session::VersionDiff d = s.diff(whole(p[1], "V1"), whole(p[2], "V2"));
    for (const std::string& id : d.added) std::printf("+ %s\n", id.c_str());
    for (const std::string& id : d.removed) std::printf("- %s\n", id.c_str());
    for (const std::string& id : d.moved) std::printf("~ %s\n", id.c_str());
    std::printf("points: %zu added, %zu removed, %zu moved; triangles: %llu removed, %llu added\n", d.added.size(),
                d.removed.size(), d.moved.size(), static_cast<unsigned long long>(d.triangles_removed),
                static_cast<unsigned long long>(d.triangles_added));
  } else if (verb == "export") {
    expect_positionals(args, 1, 1, "export SITE -o OUTPUT [--version V]");
    const auto output = args.value("output");
    if (!output) throw UsageError("missing -o OUTPUT");
    const io::MeshFormat format = output_format(*output);
    std::optional<std::uint64_t> version;
    if (args.value("version")) version = whole(*args.value("version"), "--version");
    const io::Mesh mesh = s.mesh(version);
    io::write_mesh(*output, mesh.view(), format);
    std::fprintf(stderr, "tin session export: wrote %s: %zu vertices, %zu triangles\n", output->c_str(),
                 mesh.vertices.size(), mesh.triangles.size());
  } else if (verb == "info") {
    expect_positionals(args, 1, 1, "info SITE");
    const session::SiteInfo i = s.info();
    std::printf("site: %s\npoints: %llu\ntriangles: %llu\nversion: %llu of %llu\nframe: %s\ncrs: %d %s\nlayout: %lld\n",
                site.c_str(), static_cast<unsigned long long>(i.points), static_cast<unsigned long long>(i.triangles),
                static_cast<unsigned long long>(i.current), static_cast<unsigned long long>(i.newest), i.frame.c_str(),
                i.crs.srs_id,
                i.crs.srs_id == -1 ? "(undefined Cartesian)" : i.crs.srs_id == 4326 ? "(WGS 84)" : i.crs.name.c_str(),
                static_cast<long long>(i.layout_version));
  } else {
    throw UsageError("unknown verb '" + verb + "'\n" + kSessionUsage);
  }
  return 0;
}

}  // namespace

int session_command(const std::vector<std::string>& raw) {
  if (raw.empty() || raw[0] == "--help" || raw[0] == "-h") {
    std::fputs(kSessionUsage, raw.empty() ? stderr : stdout);
    std::fputs("point input options (create, import):\n", raw.empty() ? stderr : stdout);
    std::fputs(kPointInputUsage, raw.empty() ? stderr : stdout);
    return raw.empty() ? 2 : 0;
  }
  const std::string verb = raw[0];
  try {
    return run(verb, std::vector<std::string>(raw.begin() + 1, raw.end()));
  } catch (const session::SiteError& e) {
    std::fprintf(stderr, "tin session %s: %s\n", verb.c_str(), e.what());
    return e.kind == session::SiteError::Kind::locked ? 3 : 1;
  } catch (const UsageError& e) {
    std::fprintf(stderr, "tin session %s: %s\n", verb.c_str(), e.what());
    return 2;
  } catch (const std::exception& e) {  // A point file or an output that failed (io's errors).
    std::fprintf(stderr, "tin session %s: %s\n", verb.c_str(), e.what());
    return 1;
  }
}

}  // namespace tin::cli
