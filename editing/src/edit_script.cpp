#include "tin_editing/edit_script.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>

namespace tin::editing {
namespace {

// A line's words, as many as a command can have (add ID X Y Z), and whether
// more follow: a line with more is malformed whatever its verb, so the rest
// need not be kept. On the stack, because a script has a million lines.
struct Words {
  static constexpr std::size_t kMost = 5;
  std::array<std::string_view, kMost> word;
  std::size_t kept = 0;
  bool more = false;
  // The count, or kMost + 1 for any line with more words.
  std::size_t size() const { return kept + (more ? 1 : 0); }
  std::string_view operator[](std::size_t i) const { return word[i]; }
};

Words split_words(std::string_view line) {
  Words words;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && (line[i] == ' ' || line[i] == '\t')) ++i;
    const std::size_t start = i;
    while (i < line.size() && line[i] != ' ' && line[i] != '\t') ++i;
    if (i == start) continue;
    if (words.kept == Words::kMost) {
      words.more = true;
      break;
    }
    words.word[words.kept++] = line.substr(start, i - start);
  }
  return words;
}

std::string_view trimmed(std::string_view text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string_view::npos) return {};
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace

EditScriptError::EditScriptError(std::size_t line_number, std::string why)
    : std::runtime_error(std::to_string(line_number) + ": " + why), line(line_number), reason(std::move(why)) {}

std::vector<EditCommand> parse_edit_script(std::string_view script, std::size_t first_line) {
  std::vector<EditCommand> commands;
  // At most one command a line: one allocation, and no moves of the commands
  // (with their strings) as the vector grows.
  commands.reserve(static_cast<std::size_t>(std::count(script.begin(), script.end(), '\n')) + 1);
  std::size_t line = first_line - 1;
  for (std::size_t start = 0; start <= script.size();) {
    const std::size_t end = std::min(script.find('\n', start), script.size());
    ++line;
    std::string_view raw = script.substr(start, end - start);
    start = end + 1;
    const std::string_view text = trimmed(raw.substr(0, raw.find('#')));
    if (text.empty()) continue;
    auto fail = [&](const std::string& reason) { throw EditScriptError(line, reason + " in '" + std::string(text) + "'"); };
    const Words words = split_words(text);
    EditCommand command;
    command.line = line;
    command.text = std::string(text);
    auto number = [&](std::string_view word, const char* what) {
      double value = 0;
      const auto [stop, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error != std::errc() || stop != word.data() + word.size())
        fail(std::string(what) + " '" + std::string(word) + "' is not a number");
      if (!std::isfinite(value)) fail(std::string(what) + " '" + std::string(word) + "' is not finite");
      return value;
    };
    const std::string_view verb = words[0];
    if (verb == "add" || verb == "move") {
      if (words.size() != 5) fail("expected '" + std::string(verb) + " ID X Y Z'");
      command.kind = verb == "add" ? EditCommand::Kind::add : EditCommand::Kind::move;
      command.id = std::string(words[1]);
      command.x = number(words[2], "x");
      command.y = number(words[3], "y");
      command.z = number(words[4], "z");
    } else if (verb == "remove") {
      if (words.size() != 2) fail("expected 'remove ID'");
      command.kind = EditCommand::Kind::remove;
      command.id = std::string(words[1]);
    } else if (verb == "undo" || verb == "redo") {
      if (words.size() > 2) fail("expected '" + std::string(verb) + " [K]'");
      command.kind = verb == "undo" ? EditCommand::Kind::undo : EditCommand::Kind::redo;
      if (words.size() == 2) {
        const std::string_view k = words[1];
        const auto [stop, error] = std::from_chars(k.data(), k.data() + k.size(), command.steps);
        if (error != std::errc() || stop != k.data() + k.size() || command.steps == 0)
          fail("the step count '" + std::string(k) + "' is not a positive whole number");
      }
    } else {
      fail("unknown command '" + std::string(verb) + "' (add, remove, move, undo, redo)");
    }
    commands.push_back(std::move(command));
  }
  return commands;
}

ScriptCounts apply_edit_script(EditableTin& tin, const std::vector<EditCommand>& commands,
                               const RowOfCommand& row_of) {
  ScriptCounts counts;
  for (std::size_t k = 0; k < commands.size(); ++k) {
    const EditCommand& command = commands[k];
    if (k + EditableTin::kKeysAhead < commands.size()) tin.prefetch_key(commands[k + EditableTin::kKeysAhead].id);
    auto fail = [&](const std::string& reason) {
      throw EditScriptError(command.line, reason + " in '" + command.text + "'");
    };
    switch (command.kind) {
      case EditCommand::Kind::add:
      case EditCommand::Kind::move: {
        const bool add = command.kind == EditCommand::Kind::add;
        // The key is checked by the edit itself, first: a look-up by key is
        // a cache miss or two, and a site's a question to its file.
        const KeyedPoint point{command.id, {command.x, command.y}, command.z, row_of ? row_of(command) : command.line};
        const EditResult r = add ? tin.add(point) : tin.move(point);
        if (r.status == EditStatus::key_exists) fail("duplicate id '" + command.id + "'");
        if (r.status == EditStatus::unknown_key) fail("unknown id '" + command.id + "'");
        if (r.status == EditStatus::point_exists) fail("the point is already in the TIN as id '" + r.other_key.str() + "'");
        ++(add ? counts.adds : counts.moves);
        break;
      }
      case EditCommand::Kind::remove:
        if (!tin.remove(command.id)) fail("unknown id '" + command.id + "'");
        ++counts.removes;
        break;
      case EditCommand::Kind::undo:
      case EditCommand::Kind::redo: {
        const bool undo = command.kind == EditCommand::Kind::undo;
        const std::uint64_t available = undo ? tin.version() - tin.oldest_version() : tin.newest_version() - tin.version();
        const char* verb = undo ? "undo" : "redo";
        if (command.steps > available)
          fail(std::string("cannot ") + verb + " " + std::to_string(command.steps) + " versions, only " +
               std::to_string(available) + " to " + verb);
        undo ? tin.undo(command.steps) : tin.redo(command.steps);
        ++(undo ? counts.undos : counts.redos);
        break;
      }
    }
  }
  return counts;
}

}  // namespace tin::editing
