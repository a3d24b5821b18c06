// Edit scripts for `tin replay`: one command a line, '#' starts a comment.
//   add ID X Y Z   insert a point with a user id (a survey point number or name)
//   remove ID      remove the point with that id
//   undo [K]       step K versions back (default 1)
//   redo [K]       step K versions forward (default 1)
// Coordinates: x (easting-like) then y (northing-like) then z (elevation).
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <istream>
#include <string>
#include <vector>

namespace tin::cli {

struct EditCommand {
  enum class Kind { add, remove, undo, redo };
  Kind kind;
  std::string id;              // add, remove
  double x = 0, y = 0, z = 0;  // add
  std::uint64_t steps = 1;     // undo, redo
  std::size_t line = 0;        // 1-based line in the script
  std::string text;            // The line as written, for messages.
};

// Parses a whole script; malformed lines are io::ParseError naming the line
// and quoting it. The script file is only read.
std::vector<EditCommand> read_edit_script(const std::filesystem::path& path);
// The same for a script in a stream; name_for_errors takes the place of the
// path in messages (the fuzz target feeds it arbitrary bytes).
std::vector<EditCommand> parse_edit_script(std::istream& in, const std::string& name_for_errors);

}  // namespace tin::cli
