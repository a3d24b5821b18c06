#include "xml_tokenizer.hpp"

#include <algorithm>
#include <charconv>
#include <cstdint>

#include "text_scan.hpp"
#include "tin_io/errors.hpp"

namespace tin::io::detail {
namespace {

bool is_xml_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

bool is_name_start(char c) {
  const auto u = static_cast<unsigned char>(c);
  return (u >= 'A' && u <= 'Z') || (u >= 'a' && u <= 'z') || u == '_' || u == ':' || u >= 0x80;
}

bool is_name_char(char c) { return is_name_start(c) || (c >= '0' && c <= '9') || c == '-' || c == '.'; }

void append_utf8(std::string& out, std::uint32_t cp) {
  if (cp < 0x80) {
    out += static_cast<char>(cp);
  } else if (cp < 0x800) {
    out += static_cast<char>(0xC0 | (cp >> 6));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else if (cp < 0x10000) {
    out += static_cast<char>(0xE0 | (cp >> 12));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (cp >> 18));
    out += static_cast<char>(0x80 | ((cp >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (cp & 0x3F));
  }
}

// XML 1.0's Char production.
bool is_xml_char(std::uint32_t cp) {
  return cp == 0x9 || cp == 0xA || cp == 0xD || (cp >= 0x20 && cp <= 0xD7FF) || (cp >= 0xE000 && cp <= 0xFFFD) ||
         (cp >= 0x10000 && cp <= 0x10FFFF);
}

}  // namespace

XmlTokenizer::XmlTokenizer(std::string_view text, const std::string& name_for_errors)
    : source_(text), file_name_(name_for_errors) {
  if (source_.starts_with("\xEF\xBB\xBF")) position_ = 3;
}

const XmlAttribute* XmlTokenizer::attribute(std::string_view name) const {
  for (const auto& a : attributes_)
    if (a.name == name) return &a;
  return nullptr;
}

void XmlTokenizer::fail(std::string reason) const {
  throw ParseError(file_name_, event_line_, "malformed XML: " + std::move(reason));
}

void XmlTokenizer::fail_here(std::string reason) const {
  throw ParseError(file_name_, line_, "malformed XML: " + std::move(reason));
}

std::string XmlTokenizer::shown(std::string_view s) const { return quote(s); }

void XmlTokenizer::advance(std::size_t n) {
  n = std::min(n, source_.size() - position_);
  line_ += static_cast<std::size_t>(std::count(source_.begin() + static_cast<std::ptrdiff_t>(position_),
                                               source_.begin() + static_cast<std::ptrdiff_t>(position_ + n), '\n'));
  position_ += n;
}

void XmlTokenizer::skip_until(std::string_view terminator, const char* unterminated_reason) {
  const std::size_t end = source_.find(terminator, position_);
  if (end == std::string_view::npos) fail(unterminated_reason);
  advance(end + terminator.size() - position_);
}

void XmlTokenizer::skip_blanks() {
  while (!at_end() && is_xml_blank(peek())) advance(1);
}

std::string_view XmlTokenizer::read_name() {
  const std::size_t start = position_;
  if (at_end() || !is_name_start(peek())) return {};
  while (!at_end() && is_name_char(peek())) ++position_;  // Names hold no newline.
  return source_.substr(start, position_ - start);
}

void XmlTokenizer::decode(std::string_view raw, std::string& out) {
  out.clear();
  std::size_t i = 0;
  while (i < raw.size()) {
    const std::size_t amp = raw.find('&', i);
    out.append(raw.substr(i, amp == std::string_view::npos ? std::string_view::npos : amp - i));
    if (amp == std::string_view::npos) break;
    const std::size_t semicolon = raw.find(';', amp);
    if (semicolon == std::string_view::npos || semicolon - amp > 12) fail("'&' not followed by a name and ';'");
    const std::string_view entity = raw.substr(amp + 1, semicolon - amp - 1);
    if (entity == "lt") out += '<';
    else if (entity == "gt") out += '>';
    else if (entity == "amp") out += '&';
    else if (entity == "quot") out += '"';
    else if (entity == "apos") out += '\'';
    else if (entity.starts_with('#')) {
      const bool hex = entity.size() > 1 && entity[1] == 'x';
      const std::string_view digits = entity.substr(hex ? 2 : 1);
      std::uint32_t cp = 0;
      const auto [end, ec] = std::from_chars(digits.data(), digits.data() + digits.size(), cp, hex ? 16 : 10);
      if (digits.empty() || ec != std::errc{} || end != digits.data() + digits.size() || !is_xml_char(cp))
        fail("character reference " + shown(raw.substr(amp, semicolon - amp + 1)) + " is not a valid character");
      append_utf8(out, cp);
    } else if (entity.empty()) {
      fail("'&' not followed by a name and ';'");
    } else {
      fail("unknown entity " + shown(raw.substr(amp, semicolon - amp + 1)));
    }
    i = semicolon + 1;
  }
}

XmlTokenizer::Event XmlTokenizer::start_tag() {
  // At the name, after '<'.
  name_ = read_name();
  if (name_.empty()) fail("expected an element name after '<', found " + shown(source_.substr(position_, 1)));
  if (open_.empty()) {
    if (root_seen_) fail("a second root element " + shown(name_));
    root_seen_ = true;
  }
  attributes_.clear();
  for (;;) {
    const std::size_t before = position_;
    skip_blanks();
    if (at_end()) fail("unexpected end of file inside a tag");
    if (peek() == '>') {
      advance(1);
      open_.push_back({name_, event_line_});
      return Event::start_element;
    }
    if (peek() == '/' && peek(1) == '>') {
      advance(2);
      pending_end_ = true;
      return Event::start_element;
    }
    const std::string_view attribute_name = position_ > before ? read_name() : std::string_view{};
    if (attribute_name.empty())
      fail_here("expected '>' or '/>' in tag " + shown(name_) + ", found " + shown(source_.substr(position_, 1)));
    skip_blanks();
    if (peek() != '=')
      fail_here("expected '=' after attribute " + shown(attribute_name) + " of " + shown(name_));
    advance(1);
    skip_blanks();
    const char q = peek();
    if (q != '"' && q != '\'')
      fail_here("the value of attribute " + shown(attribute_name) + " of " + shown(name_) + " is not quoted");
    advance(1);
    const std::size_t close = source_.find(q, position_);
    if (close == std::string_view::npos) fail("unexpected end of file inside a tag");
    const std::string_view raw = source_.substr(position_, close - position_);
    if (raw.find('<') != std::string_view::npos)
      fail_here("'<' in the value of attribute " + shown(attribute_name) + " of " + shown(name_));
    for (const auto& a : attributes_)
      if (a.name == attribute_name) fail_here("duplicate attribute " + shown(attribute_name) + " of " + shown(name_));
    XmlAttribute attribute{attribute_name, {}};
    decode(raw, attribute.value);
    attributes_.push_back(std::move(attribute));
    advance(close + 1 - position_);
  }
}

XmlTokenizer::Event XmlTokenizer::end_tag() {
  // At the name, after "</".
  name_ = read_name();
  if (name_.empty()) fail("expected an element name after '<', found " + shown(source_.substr(position_, 1)));
  skip_blanks();
  if (at_end()) fail("unexpected end of file inside a tag");
  if (peek() != '>') fail_here("expected '>' or '/>' in tag " + shown(name_) + ", found " + shown(source_.substr(position_, 1)));
  advance(1);
  if (open_.empty()) fail("end tag " + shown(name_) + " without a start tag");
  if (open_.back().name != name_)
    fail("end tag " + shown(name_) + " does not match start tag " + shown(open_.back().name) + " (line " +
         std::to_string(open_.back().line) + ")");
  open_.pop_back();
  return Event::end_element;
}

XmlTokenizer::Event XmlTokenizer::next() {
  if (pending_end_) {
    pending_end_ = false;
    return Event::end_element;
  }
  for (;;) {
    event_line_ = line_;
    if (at_end()) {
      if (!open_.empty())
        fail_here("unexpected end of file: element " + shown(open_.back().name) + " (line " +
                  std::to_string(open_.back().line) + ") is not closed");
      if (!root_seen_) throw ParseError(file_name_, 0, "malformed XML: no root element");
      return Event::end_of_document;
    }
    if (peek() != '<') {
      const std::size_t end = std::min(source_.find('<', position_), source_.size());
      const std::string_view raw = source_.substr(position_, end - position_);
      advance(end - position_);
      if (open_.empty()) {
        const std::size_t first = raw.find_first_not_of(" \t\r\n");
        if (first == std::string_view::npos) continue;
        event_line_ += static_cast<std::size_t>(std::count(raw.begin(), raw.begin() + static_cast<std::ptrdiff_t>(first), '\n'));
        fail("text outside the root element: " + shown(raw.substr(first)));
      }
      if (raw.find('&') == std::string_view::npos) {
        text_ = raw;
      } else {
        decode(raw, decoded_);
        text_ = decoded_;
      }
      return Event::text;
    }
    const std::string_view rest = source_.substr(position_);
    if (rest.starts_with("<!--")) {
      advance(4);
      skip_until("-->", "unterminated comment");
    } else if (rest.starts_with("<![CDATA[")) {
      if (open_.empty()) fail("text outside the root element: " + shown(rest.substr(0, 9)));
      advance(9);
      const std::size_t start = position_;
      skip_until("]]>", "unterminated CDATA section");
      text_ = source_.substr(start, position_ - 3 - start);
      return Event::text;
    } else if (rest.starts_with("<!DOCTYPE")) {
      fail("DOCTYPE declarations are not supported");
    } else if (rest.starts_with("<?")) {
      advance(2);
      skip_until("?>", "unterminated processing instruction");
    } else if (rest.starts_with("</")) {
      advance(2);
      return end_tag();
    } else {
      advance(1);
      return start_tag();
    }
  }
}

}  // namespace tin::io::detail
