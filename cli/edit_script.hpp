// Edit script files for `tin replay`: the format of tin_editing/edit_script.hpp
// (add, remove, move, undo, redo; one command a line, '#' comments), read
// from a file with the file's name in every message.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "tin_editing/edit_script.hpp"

namespace tin::cli {

using editing::EditCommand;

// Parses a whole script; a malformed line is io::ParseError "PATH:LINE:
// REASON in 'TEXT'" (reasons in tin_editing/edit_script.hpp). The file is
// only read, whole; "PATH: cannot open: REASON" and "PATH: cannot read:
// REASON" when it cannot be (io::read_whole_file).
std::vector<EditCommand> read_edit_script(const std::filesystem::path& path);
// The same for text in memory; name_for_errors takes the place of PATH (the
// fuzz target feeds it arbitrary bytes).
std::vector<EditCommand> parse_edit_script(std::string_view text, const std::string& name_for_errors);

}  // namespace tin::cli
