// Internal: a small, strict XML 1.0 pull tokenizer for the LandXML reader.
// It checks well-formedness (names, quoted attributes, no duplicate
// attributes, matching end tags, one root element, nothing but white space,
// comments and processing instructions outside it, known entities) and
// reports every violation as ParseError "PATH:LINE: malformed XML: REASON".
// Not supported, and refused: DOCTYPE declarations (so no external or custom
// entities). Namespaces are not interpreted: a name is the text as written.
// Encoding: the text is taken as UTF-8 (ASCII being a subset); character
// references (&#N; &#xN;) are encoded as UTF-8.
//
// Messages (REASON), exactly:
//   unexpected end of file inside a tag
//   expected an element name after '<', found 'X'
//   expected '=' after attribute 'A' of 'E'
//   the value of attribute 'A' of 'E' is not quoted
//   '<' in the value of attribute 'A' of 'E'
//   duplicate attribute 'A' of 'E'
//   expected '>' or '/>' in tag 'E', found 'X'
//   end tag 'F' does not match start tag 'E' (line N)
//   end tag 'F' without a start tag
//   unexpected end of file: element 'E' (line N) is not closed
//   unknown entity '&X;'
//   '&' not followed by a name and ';'
//   character reference '&#X;' is not a valid character
//   unterminated comment
//   unterminated CDATA section
//   unterminated processing instruction
//   text outside the root element: 'X'
//   a second root element 'E'
//   DOCTYPE declarations are not supported
//   no root element            (PATH: malformed XML: no root element)
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace tin::io::detail {

struct XmlAttribute {
  std::string_view name;
  std::string value;  // entities replaced
};

class XmlTokenizer {
 public:
  enum class Event { start_element, end_element, text, end_of_document };

  XmlTokenizer(std::string_view text, const std::string& name_for_errors);

  // The next event. An empty element "<E/>" gives start_element then
  // end_element. Text (character data, CDATA) comes in one or more pieces
  // inside elements, never outside the root.
  Event next();

  // Of the last start_element or end_element.
  std::string_view name() const { return name_; }
  // Of the last start_element.
  const std::vector<XmlAttribute>& attributes() const { return attributes_; }
  const XmlAttribute* attribute(std::string_view name) const;
  // Of the last text event, entities replaced.
  std::string_view text() const { return text_; }
  // 1-based line where the last event started.
  std::size_t line() const { return event_line_; }
  const std::string& file_name() const { return file_name_; }

  [[noreturn]] void fail(std::string reason) const;  // "malformed XML: REASON" at line()
  [[noreturn]] void fail_here(std::string reason) const;  // at the current position

 private:
  void advance(std::size_t n);
  bool at_end() const { return position_ >= source_.size(); }
  char peek(std::size_t ahead = 0) const {
    return position_ + ahead < source_.size() ? source_[position_ + ahead] : '\0';
  }
  void skip_until(std::string_view terminator, const char* unterminated_reason);
  std::string_view read_name();
  void skip_blanks();
  Event start_tag();
  Event end_tag();
  void decode(std::string_view raw, std::string& out);
  std::string shown(std::string_view s) const;

  std::string_view source_;
  const std::string& file_name_;
  std::size_t position_ = 0;
  std::size_t line_ = 1;
  std::size_t event_line_ = 1;
  struct Open {
    std::string_view name;
    std::size_t line;
  };
  std::vector<Open> open_;
  bool root_seen_ = false;
  bool pending_end_ = false;  // after "<E/>"
  std::string_view name_;
  std::vector<XmlAttribute> attributes_;
  std::string_view text_;
  std::string decoded_;
};

}  // namespace tin::io::detail
