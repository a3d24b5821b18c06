// The options that say how to read point inputs, shared by `tin build` and
// `tin replay --base`: --format, --columns, --class, --elevation-field,
// --id-field. The reading itself is io/'s (tin_io/point_input.hpp).
#pragma once

#include <set>
#include <string>

#include "arguments.hpp"
#include "tin_io/point_input.hpp"

namespace tin::cli {

// The option names, to pass to Arguments as valued options.
std::set<std::string> point_input_option_names();

// The usage lines of these options.
extern const char* const kPointInputUsage;

// Throws UsageError for a bad value (an unknown format, a class beyond 255,
// a malformed --columns).
io::PointReadOptions point_read_options(const Arguments& args);

}  // namespace tin::cli
