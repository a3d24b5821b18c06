// Edit scripts: the text form of edits to a keyed TIN, shared by `tin
// replay`, the VTK filter's "edit script" property and the survey sessions.
// One command a line, '#' starts a comment:
//   add ID X Y Z    insert a point named ID (a survey point number or name)
//   remove ID       remove the point named ID
//   move ID X Y Z   give ID new coordinates and elevation (one version)
//   undo [K]        step K versions back (default 1)
//   redo [K]        step K versions forward (default 1)
// Coordinates: x (easting-like), then y (northing-like), then z (elevation).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "tin_editing/editable_tin.hpp"

namespace tin::editing {

struct EditCommand {
  enum class Kind : std::uint8_t { add, remove, move, undo, redo };
  Kind kind = Kind::add;
  std::string id;              // add, remove, move
  double x = 0, y = 0, z = 0;  // add, move
  // add, move: the coordinates as written, when a caller maps x, y, z into
  // another space before applying (the VTK filter's geographic input).
  std::array<double, 3> original{};
  std::uint64_t steps = 1;     // undo, redo
  std::size_t line = 0;        // 1-based line in the script
  std::string text;            // The line as written (comment and blanks trimmed), for messages.
};

// A line that cannot be parsed or applied. what() is "LINE: REASON"; callers
// that know the script's file put its name in front.
struct EditScriptError : std::runtime_error {
  std::size_t line;
  std::string reason;  // Ends with " in 'TEXT'" quoting the line.
  EditScriptError(std::size_t line, std::string reason);
};

// Parses a whole script. Reasons (each followed by " in 'TEXT'"):
//   expected 'add ID X Y Z'          (likewise 'remove ID', 'move ID X Y Z', 'undo [K]')
//   x 'abc' is not a number           (likewise y, z)
//   x 'nan' is not finite
//   the step count '0' is not a positive whole number
//   unknown command 'drop' (add, remove, move, undo, redo)
// `first_line` numbers the text's first line (a script parsed in pieces).
std::vector<EditCommand> parse_edit_script(std::string_view text, std::size_t first_line = 1);

// Counts of what apply_edit_script() did.
struct ScriptCounts {
  std::uint64_t adds = 0, removes = 0, moves = 0, undos = 0, redos = 0;
};

// Applies the commands in order, each edit one version. A command that
// cannot be applied throws EditScriptError for its line, with the edits of
// the lines before it applied; reasons:
//   duplicate id 'ID'
//   the point is already in the TIN as id 'OTHER'
//   unknown id 'ID'
//   cannot undo 3 versions, only 2 to undo        (likewise redo)
// `row_of` gives the row of each point an add or a move makes (an adapter
// appends it to its arrays); without it the row is the command's line.
using RowOfCommand = std::function<std::uint64_t(const EditCommand&)>;
ScriptCounts apply_edit_script(EditableTin& tin, const std::vector<EditCommand>& commands,
                               const RowOfCommand& row_of = {});

}  // namespace tin::editing
