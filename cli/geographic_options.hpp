// The coordinate-frame options of `tin build` (--lonlat, --utm [ZONE],
// --local, --normalize, --output-coordinates) and the frame step of a build:
// fit the frame to the points read, hand the triangulation the working
// coordinates, and give the output the coordinates the user asked for.
// The frame itself lives in tin_io (geographic_frame.hpp).
#pragma once

#include <cstddef>
#include <filesystem>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "arguments.hpp"
#include "json_writer.hpp"
#include "line_numbers.hpp"
#include "tin_io/geographic_frame.hpp"
#include "tin_io/mesh.hpp"
#include "tin_io/point_table.hpp"

namespace tin::cli {

// The lines of `tin build --help` for these options.
extern const char* const kGeographicUsage;

struct GeographicOptions {
  bool active = false;  // Any of --lonlat, --utm, --local, --normalize.
  io::FrameRequest request;
  io::CoordinateSpace output = io::CoordinateSpace::original;
};

// --utm takes an optional zone: when the argument after it does not look
// like one ("auto", or a word of at most 4 characters starting with a digit,
// or starting with "UPS"), "auto" is inserted, so that Arguments can treat
// --utm as a valued option. "tin build in.txt --utm -o out.ply" is thus
// --utm auto, "--utm 33N" the zone 33N, and "--utm 99Q" an error naming 99Q.
std::vector<std::string> expand_optional_utm_zone(const std::vector<std::string>& raw);
// A command's option names with these options added.
std::set<std::string> with_geographic_valued_options(std::set<std::string> valued);
std::set<std::string> with_geographic_flags(std::set<std::string> flags);
// UsageError for a bad zone, conflicting options, or --output-coordinates
// normalized without a frame that normalizes.
GeographicOptions parse_geographic_options(const Arguments& args);

// The fitted frame and the points in its working space, or nothing when no
// frame option was given. Prints the projection and its distortion on stderr.
std::optional<io::FittedFrame> fit_frame(const GeographicOptions& options, const io::PointTable& points,
                                         const std::string& input);

// Sets mesh vertex k to the point of table row input_of_vertex[k] in the
// space the options ask for: the table's own numbers for `original`, bit for
// bit, else the frame's forward map of them (whose messages name the row's
// line in `lines`).
void set_output_coordinates(io::Mesh& mesh, std::span<const std::size_t> input_of_vertex,
                            const io::PointTable& points, const LineNumbers& lines,
                            const GeographicOptions& options, const io::CoordinateFrame& frame,
                            const std::string& input);

// Where the frame of a TIN is recorded: "OUTPUT.frame" next to it.
std::filesystem::path frame_path_for(const std::filesystem::path& output);

// The frame as a JSON object, for --stats.
void write_frame_json(JsonWriter& json, const io::CoordinateFrame& frame);

}  // namespace tin::cli
