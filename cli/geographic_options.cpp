#include "geographic_options.hpp"

#include <cctype>
#include <cstdio>

namespace tin::cli {

const char* const kGeographicUsage =
    "  --lonlat           x, y are WGS84 longitude and latitude in degrees (-180..180, 0..360, or across\n"
    "                     the antimeridian): projected by a transverse Mercator centred on the data and\n"
    "                     normalized to the unit square; the frame is written to OUTPUT.frame\n"
    "  --utm [ZONE]       UTM/UPS instead (implies --lonlat): ZONE like 33N, 33S, UPSN, UPSS, or auto\n"
    "                     (the default) for the standard zone of the data's centre, UPS near the poles\n"
    "  --local            the tangent plane (east, north) at the data's centre instead, heights used\n"
    "                     (implies --lonlat; not conformal)\n"
    "  --normalize        projected input: triangulate in the unit square too (written to OUTPUT.frame)\n"
    "  --output-coordinates SPACE  original (default: the input's numbers, bit for bit), projected\n"
    "                     or normalized\n";

namespace {

// A zone, or meant to be one: "auto", "33N", also "99Q" or "33" (which
// parse_geographic_options then refuses with a reason), "UPSN".
bool looks_like_zone(const std::string& text) {
  if (text == "auto" || io::parse_utm_zone(text)) return true;
  const bool ups = text.size() >= 3 && (text.compare(0, 3, "UPS") == 0 || text.compare(0, 3, "ups") == 0);
  return ups || (!text.empty() && text.size() <= 4 && std::isdigit(static_cast<unsigned char>(text[0])));
}

}  // namespace

std::vector<std::string> expand_optional_utm_zone(const std::vector<std::string>& raw) {
  std::vector<std::string> expanded;
  for (std::size_t i = 0; i < raw.size(); ++i) {
    expanded.push_back(raw[i]);
    if (raw[i] != "--utm") continue;
    const bool zone_follows = i + 1 < raw.size() && looks_like_zone(raw[i + 1]);
    if (!zone_follows) expanded.push_back("auto");
  }
  return expanded;
}

std::set<std::string> with_geographic_valued_options(std::set<std::string> valued) {
  valued.insert({"utm", "output-coordinates"});
  return valued;
}

std::set<std::string> with_geographic_flags(std::set<std::string> flags) {
  flags.insert({"lonlat", "local", "normalize"});
  return flags;
}

GeographicOptions parse_geographic_options(const Arguments& args) {
  GeographicOptions options;
  const auto utm = args.value("utm");
  if (utm && args.flag("local")) throw UsageError("--utm and --local exclude each other");
  options.request.geographic = args.flag("lonlat") || utm || args.flag("local");
  options.request.normalize = args.flag("normalize");
  options.active = options.request.geographic || options.request.normalize;
  if (utm) {
    options.request.projection = io::ProjectionKind::utm;
    if (*utm != "auto") {
      options.request.utm_zone = io::parse_utm_zone(*utm);
      if (!options.request.utm_zone)
        throw UsageError("--utm takes a zone like 33N, 33S, UPSN or UPSS, or auto, not '" + *utm + "'");
    }
  } else if (args.flag("local")) {
    options.request.projection = io::ProjectionKind::local_cartesian;
  }
  if (const auto space = args.value("output-coordinates")) {
    const auto parsed = io::coordinate_space_from_name(*space);
    if (!parsed)
      throw UsageError("--output-coordinates takes original, projected or normalized, not '" + *space + "'");
    options.output = *parsed;
  }
  if (options.output == io::CoordinateSpace::normalized && !options.active)
    throw UsageError("--output-coordinates normalized needs --lonlat, --utm, --local or --normalize");
  return options;
}

std::optional<io::FittedFrame> fit_frame(const GeographicOptions& options, const io::PointTable& points,
                                         const std::string& input) {
  if (!options.active) return std::nullopt;
  io::FittedFrame fitted = io::CoordinateFrame::fit(options.request, points, input);
  std::fprintf(stderr, "tin build: frame: %s\n", fitted.frame.description().c_str());
  return fitted;
}

void set_output_coordinates(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                            const io::PointTable& points, const LineNumbers& lines,
                            const GeographicOptions& options, const io::CoordinateFrame& frame,
                            const std::string& input) {
  for (std::size_t k = 0; k < input_of_vertex.size(); ++k) {
    const std::size_t i = input_of_vertex[k];
    const io::FramePoint p =
        frame.forward({points.x[i], points.y[i], points.z[i]}, options.output, {input, lines[i]});
    mesh.vertices[k] = {p.x, p.y, p.z};
  }
}

std::filesystem::path frame_path_for(const std::filesystem::path& output) {
  std::filesystem::path path = output;
  path += ".frame";
  return path;
}

void write_frame_json(JsonWriter& json, const io::CoordinateFrame& frame) {
  json.begin_object();
  if (const auto& projection = frame.projection()) {
    json.field("projection", io::projection_name(projection->kind()));
    switch (projection->kind()) {
      case io::ProjectionKind::transverse_mercator:
        json.field("central_meridian_deg", projection->central_meridian_deg());
        break;
      case io::ProjectionKind::utm: json.field("utm_zone", io::format_utm_zone(projection->utm_zone())); break;
      case io::ProjectionKind::local_cartesian:
        json.field("origin_longitude_deg", projection->origin().longitude_deg)
            .field("origin_latitude_deg", projection->origin().latitude_deg)
            .field("origin_height_m", projection->origin().height_m);
        break;
    }
    json.field("scale_min", frame.scale_range().minimum)
        .field("scale_max", frame.scale_range().maximum)
        .field("max_distortion_ppm", frame.scale_range().max_distortion() * 1e6);
  } else {
    json.key("projection").null();
  }
  if (const auto& square = frame.unit_square()) {
    json.key("unit_square")
        .begin_object()
        .field("origin_x", square->origin_x())
        .field("origin_y", square->origin_y())
        .field("side", square->side())
        .end_object();
  }
  json.end_object();
}

}  // namespace tin::cli
