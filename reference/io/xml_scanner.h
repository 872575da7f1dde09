// A small, bounded XML tag scanner: enough for VTK XML files, no XML library. It walks tags in
// order and hands out the text between them as views into the file; it does not build a tree,
// resolve entities or validate a schema. Every malformed construct is a ParseError naming the
// line.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hexproof::io {

struct XmlAttribute {
  std::string_view name, value;
};

struct XmlTag {
  enum class Kind { kStart, kEnd, kEmpty };  // <a ...>, </a>, <a .../>
  Kind kind = Kind::kStart;
  std::string_view name;
  std::vector<XmlAttribute> attributes;
  std::size_t begin = 0, end = 0;  // offsets of '<' and just past '>'

  std::optional<std::string_view> attribute(std::string_view attribute_name) const;
};

class XmlScanner {
 public:
  static constexpr std::size_t kMaxAttributes = 64;

  XmlScanner(std::string_view text, std::string path) : text_(text), path_(std::move(path)) {}

  // The next start, end or empty-element tag, skipping the XML declaration, processing
  // instructions, comments and DOCTYPE. False at the end of the text. Throws ParseError (with
  // the line) for an unterminated or malformed construct, a CDATA section or more than
  // kMaxAttributes attributes.
  bool next(XmlTag& tag);
  // The text between the previous tag (or the start) and the tag next() returned last, in
  // pieces: comments and processing instructions in between are left out.
  const std::vector<std::string_view>& text_before() const { return text_before_; }

  std::size_t offset() const { return pos_; }
  std::string_view text() const { return text_; }
  const std::string& path() const { return path_; }

  // Throws ParseError naming the path and the line of `offset`.
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const;

 private:
  std::size_t find(std::string_view what, std::size_t from, std::size_t opened_at, const char* construct) const;
  // Past the comment, processing instruction or DOCTYPE opening at `lt`; npos for a tag.
  std::size_t skip_markup(std::size_t lt) const;
  // Reads the tag opening at `lt` into `tag`; returns the offset just past its '>'.
  std::size_t read_tag(std::size_t lt, XmlTag& tag) const;
  // Reads the attribute name="value" starting at `i` into `tag`; returns the offset past it.
  std::size_t read_attribute(std::size_t i, std::size_t lt, XmlTag& tag) const;

  std::string_view text_;
  std::string path_;
  std::size_t pos_ = 0;
  std::vector<std::string_view> text_before_;
};

}  // namespace hexproof::io
