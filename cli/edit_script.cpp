#include "edit_script.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <sstream>

#include "tin_io/errors.hpp"

namespace tin::cli {
namespace {

std::vector<std::string> split_words(const std::string& line) {
  std::vector<std::string> words;
  std::istringstream in(line);
  for (std::string word; in >> word;) words.push_back(word);
  return words;
}

std::string trimmed(const std::string& text) {
  const auto begin = text.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  return text.substr(begin, text.find_last_not_of(" \t\r") - begin + 1);
}

}  // namespace

std::vector<EditCommand> read_edit_script(const std::filesystem::path& path) {
  std::ifstream in(path);
  if (!in) throw io::ParseError(path.string(), 0, "cannot open");
  return parse_edit_script(in, path.string());
}

std::vector<EditCommand> parse_edit_script(std::istream& in, const std::string& name) {
  std::vector<EditCommand> commands;
  std::string raw;
  for (std::size_t line = 1; std::getline(in, raw); ++line) {
    const std::string text = trimmed(raw.substr(0, raw.find('#')));
    if (text.empty()) continue;
    auto fail = [&](const std::string& reason) {
      throw io::ParseError(name, line, reason + " in '" + text + "'");
    };
    const std::vector<std::string> words = split_words(text);
    // Only other white space (a vertical tab, a form feed): a blank line too.
    // (Found by fuzz_edit_script: words[0] was read from an empty vector.)
    if (words.empty()) continue;
    EditCommand command;
    command.line = line;
    command.text = text;
    auto number = [&](const std::string& word, const char* what) {
      double value = 0;
      const auto [end, error] = std::from_chars(word.data(), word.data() + word.size(), value);
      if (error != std::errc() || end != word.data() + word.size())
        fail(std::string(what) + " '" + word + "' is not a number");
      if (!std::isfinite(value)) fail(std::string(what) + " '" + word + "' is not finite");
      return value;
    };
    const std::string& verb = words[0];
    if (verb == "add") {
      if (words.size() != 5) fail("expected 'add ID X Y Z'");
      command.kind = EditCommand::Kind::add;
      command.id = words[1];
      command.x = number(words[2], "x");
      command.y = number(words[3], "y");
      command.z = number(words[4], "z");
    } else if (verb == "remove") {
      if (words.size() != 2) fail("expected 'remove ID'");
      command.kind = EditCommand::Kind::remove;
      command.id = words[1];
    } else if (verb == "undo" || verb == "redo") {
      if (words.size() > 2) fail("expected '" + verb + " [K]'");
      command.kind = verb == "undo" ? EditCommand::Kind::undo : EditCommand::Kind::redo;
      if (words.size() == 2) {
        const std::string& k = words[1];
        const auto [end, error] = std::from_chars(k.data(), k.data() + k.size(), command.steps);
        if (error != std::errc() || end != k.data() + k.size() || command.steps == 0)
          fail("the step count '" + k + "' is not a positive whole number");
      }
    } else {
      fail("unknown command '" + verb + "' (add, remove, undo, redo)");
    }
    commands.push_back(std::move(command));
  }
  if (in.bad()) throw io::ParseError(name, 0, "cannot read");
  return commands;
}

}  // namespace tin::cli
