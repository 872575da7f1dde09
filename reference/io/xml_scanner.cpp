#include "reference/io/xml_scanner.h"

#include "reference/io/line_reader.h"
#include "reference/mesh/errors.h"

namespace hexproof::io {
namespace {

bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == ':' ||
         c == '-' || c == '.';
}
bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

}  // namespace

std::optional<std::string_view> XmlTag::attribute(std::string_view attribute_name) const {
  for (const auto& a : attributes) {
    if (a.name == attribute_name) return a.value;
  }
  return std::nullopt;
}

void XmlScanner::fail(std::size_t offset, const std::string& message) const {
  throw ParseError::at_line(path_, line_of_offset(text_, offset), message);
}

std::size_t XmlScanner::find(std::string_view what, std::size_t from, std::size_t opened_at,
                             const char* construct) const {
  const std::size_t at = text_.find(what, from);
  if (at == std::string_view::npos) fail(opened_at, std::string("unterminated ") + construct);
  return at;
}

bool XmlScanner::next(XmlTag& tag) {
  text_before_.clear();
  while (true) {
    const std::size_t lt = text_.find('<', pos_);
    if (lt == std::string_view::npos) {
      if (pos_ < text_.size()) text_before_.push_back(text_.substr(pos_));
      pos_ = text_.size();
      return false;
    }
    if (lt > pos_) text_before_.push_back(text_.substr(pos_, lt - pos_));
    const std::size_t past_markup = skip_markup(lt);
    if (past_markup != std::string_view::npos) {
      pos_ = past_markup;
      continue;
    }
    pos_ = read_tag(lt, tag);
    return true;
  }
}

std::size_t XmlScanner::skip_markup(std::size_t lt) const {
  const std::string_view rest = text_.substr(lt);
  if (rest.starts_with("<?")) return find("?>", lt + 2, lt, "processing instruction") + 2;
  if (rest.starts_with("<!--")) return find("-->", lt + 4, lt, "comment") + 3;
  if (rest.starts_with("<![CDATA[")) fail(lt, "CDATA sections are not supported in VTK XML files");
  if (rest.starts_with("<!")) return find(">", lt + 2, lt, "DOCTYPE") + 1;
  return std::string_view::npos;
}

std::size_t XmlScanner::read_tag(std::size_t lt, XmlTag& tag) const {
  tag.attributes.clear();
  tag.begin = lt;
  std::size_t i = lt + 1;
  tag.kind = XmlTag::Kind::kStart;
  if (i < text_.size() && text_[i] == '/') {
    tag.kind = XmlTag::Kind::kEnd;
    ++i;
  }
  const std::size_t name_start = i;
  while (i < text_.size() && is_name_char(text_[i])) ++i;
  if (i == name_start) fail(lt, "malformed tag: expected an element name after '<'");
  tag.name = text_.substr(name_start, i - name_start);
  while (true) {
    while (i < text_.size() && is_space(text_[i])) ++i;
    if (i >= text_.size()) fail(lt, "unterminated tag <" + std::string(tag.name));
    const char c = text_[i];
    if (c == '>') {
      ++i;
      break;
    }
    if (c == '/' && tag.kind == XmlTag::Kind::kStart) {
      if (i + 1 >= text_.size() || text_[i + 1] != '>') fail(i, "malformed tag <" + std::string(tag.name) + ">");
      tag.kind = XmlTag::Kind::kEmpty;
      i += 2;
      break;
    }
    if (tag.kind == XmlTag::Kind::kEnd) fail(i, "malformed end tag </" + std::string(tag.name) + ">");
    i = read_attribute(i, lt, tag);
  }
  tag.end = i;
  return i;
}

std::size_t XmlScanner::read_attribute(std::size_t i, std::size_t lt, XmlTag& tag) const {
  const std::size_t attr_start = i;
  while (i < text_.size() && is_name_char(text_[i])) ++i;
  if (i == attr_start) {
    fail(i, "malformed attribute in <" + std::string(tag.name) + ">: unexpected " + quoted(text_.substr(i, 1)));
  }
  const std::string_view attr_name = text_.substr(attr_start, i - attr_start);
  while (i < text_.size() && is_space(text_[i])) ++i;
  if (i >= text_.size() || text_[i] != '=') fail(i, "attribute " + std::string(attr_name) + " has no value");
  ++i;
  while (i < text_.size() && is_space(text_[i])) ++i;
  if (i >= text_.size() || (text_[i] != '"' && text_[i] != '\'')) {
    fail(i, "attribute " + std::string(attr_name) + " value is not quoted");
  }
  const char quote = text_[i];
  const std::size_t value_start = i + 1;
  const std::size_t value_end = text_.find(quote, value_start);
  if (value_end == std::string_view::npos) fail(i, "the value of attribute " + std::string(attr_name) + " has no closing quote");
  // '<' cannot appear in a value, and a closing quote is followed by a blank, '>' or '/':
  // otherwise the quote opened here was not closed where the writer meant.
  const char after = value_end + 1 < text_.size() ? text_[value_end + 1] : '>';
  if (text_.substr(value_start, value_end - value_start).find('<') != std::string_view::npos ||
      !(is_space(after) || after == '>' || after == '/')) {
    fail(i, "the value of attribute " + std::string(attr_name) + " has no closing quote");
  }
  if (tag.attributes.size() >= kMaxAttributes) fail(lt, "too many attributes in <" + std::string(tag.name) + ">");
  tag.attributes.push_back({attr_name, text_.substr(value_start, value_end - value_start)});
  return value_end + 1;
}

}  // namespace hexproof::io
