// Streaming the JSON report to a caller's std::ostream, byte for byte what nlohmann's dump()
// of the whole document would write (keys in sorted order, the same numbers, the same
// indentation), without holding the document in memory: the small sections stay a DOM and
// each large per-entity list is a deferred writer, called when the walk reaches it.
#pragma once

#include <charconv>
#include <concepts>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <ostream>
#include <ranges>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace hexproof {

class JsonWriter;

// Writers of large lists, each standing in the DOM for the value it writes.
class DeferredJson {
 public:
  using Writer = std::function<void(JsonWriter&)>;
  // Writes entry i of a list as one value.
  using EntryWriter = std::function<void(JsonWriter&, std::size_t)>;
  // A deferred value: a whole writer, or a list of `count` entries (no `whole`), whose entries
  // a compact writer may render in parallel chunks (the bytes do not change).
  struct Deferred {
    Writer whole;
    std::size_t count = 0;
    EntryWriter entry;
  };
  // A placeholder to store in the DOM (a binary value naming the writer).
  nlohmann::json add(Writer w);
  nlohmann::json add_list(std::size_t count, EntryWriter e);
  const Deferred* find(const nlohmann::json& placeholder) const;
  bool empty() const { return writers_.empty(); }

 private:
  std::vector<Deferred> writers_;
};

// `deferred` may be null: the list is then built at once (parsed from its streamed form), for
// callers that want the whole DOM (tests, the crosscheck reference report).
nlohmann::json defer_or_build(DeferredJson* deferred, DeferredJson::Writer w);
// The same for a list of `count` entries, each written by `e`.
nlohmann::json defer_list_or_build(DeferredJson* deferred, std::size_t count, DeferredJson::EntryWriter e);

// An unsigned integer other than bool, or a strong id holding one (its `.value`).
template <class T>
auto id_value(const T& x) {
  if constexpr (requires { x.value; }) {
    return x.value;
  } else {
    return x;
  }
}
template <class T>
concept UnsignedId = std::is_unsigned_v<decltype(id_value(std::declval<T>()))> &&
                     !std::same_as<decltype(id_value(std::declval<T>())), bool>;

// The writer's per-value steps are forced inline: GCC otherwise keeps some of them as calls, and
// then a literal key's length is no longer a constant (a memcpy call per key) -- about a fifth
// of the report's instructions.
#if defined(__GNUC__)
#define HEXPROOF_JSON_INLINE [[gnu::always_inline]] inline
#else
#define HEXPROOF_JSON_INLINE inline
#endif

// The first eight bytes of a key, zero-padded, as one big-endian number: when two keys'
// numbers differ, they order the keys as their bytes do (padding sorts before every byte, as a
// shorter prefix sorts first), so most order checks are one comparison.
constexpr std::uint64_t key_prefix(std::string_view s) {
  std::uint64_t w = 0;
  for (std::size_t i = 0; i < 8 && i < s.size(); ++i) w |= std::uint64_t{static_cast<unsigned char>(s[i])} << (56 - 8 * i);
  return w;
}

// A key spelled in the source. It is checked when the program is compiled to be plain
// (printable ASCII other than '"' and '\\', which nlohmann writes as it is) and it lives as
// long as the program, so writing it is one copy and remembering it for the order check none.
class JsonKey {
 public:
  template <std::size_t N>
  consteval JsonKey(const char (&s)[N])  // NOLINT(google-explicit-constructor): w.key("name")
      : text_(s, N - 1), prefix_(key_prefix(text_)) {
    for (const char c : text_) {
      const auto u = static_cast<unsigned char>(c);
      if (u < 0x20 || u >= 0x80 || c == '"' || c == '\\') not_plain();
    }
  }
  std::string_view text() const { return text_; }
  std::uint64_t prefix() const { return prefix_; }

 private:
  static void not_plain() {}  // not constexpr: a key that is not plain fails to compile
  std::string_view text_;
  std::uint64_t prefix_;
};

// Writes values in nlohmann's format, pretty (indent 2) or compact. Keys of one object must come
// in increasing order (as nlohmann's std::map keeps them); a key out of order throws
// InternalError (a bug in hexproof's writer code, never the input's fault), since the bytes
// would then differ from the DOM's.
class JsonWriter {
 public:
  // Output is buffered: call finish() at the end (the destructor does not write, so that an
  // exception thrown while writing leaves nothing half-flushed behind it).
  // `parallel_lists`: deferred lists are rendered in chunks by TBB's threads and written in
  // order (compact output only; the bytes are those of the sequential walk).
  JsonWriter(std::ostream& out, bool pretty, const DeferredJson* deferred, bool parallel_lists = false);
  ~JsonWriter();
  void finish();
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  HEXPROOF_JSON_INLINE void begin_object() {
    before_value();
    open('{', true);
  }
  HEXPROOF_JSON_INLINE void end_object() { close('}'); }
  HEXPROOF_JSON_INLINE void begin_array() {
    before_value();
    open('[', false);
  }
  HEXPROOF_JSON_INLINE void end_array() { close(']'); }
  // A compact key in order is `,"key":` in one copy of a length known when compiling.
  HEXPROOF_JSON_INLINE void key(JsonKey k) {
    const std::string_view t = k.text();
    if (!pretty_ && depth_ != 0 && t.size() + 4 <= kBufferSize) {
      Level& l = levels_[depth_ - 1];
      if (l.object && (l.first || l.last_prefix < k.prefix())) {
        char* p = room(t.size() + 4);
        if (!l.first) *p++ = ',';
        *p++ = '"';
        std::memcpy(p, t.data(), t.size());
        p += t.size();
        *p++ = '"';
        *p++ = ':';
        pos_ = static_cast<std::size_t>(p - buf_);
        l.first = false;
        l.last_owned = false;
        l.last_literal = t;
        l.last_prefix = k.prefix();
        pending_ = true;
        return;
      }
    }
    key_text(t, /*lasting=*/true);
  }
  // A key known only when running (a string, a view): checked for escaping and copied.
  template <class S>
    requires(std::convertible_to<const S&, std::string_view> && !std::is_array_v<S>)
  void key(const S& k) {
    key_text(std::string_view(k), /*lasting=*/false);
  }
  // A whole value (an array element, or the value of the last key); placeholders in it are
  // replaced by their deferred writers.
  void value(const nlohmann::json& v);
  template <std::integral T>
    requires(!std::same_as<T, bool>)
  HEXPROOF_JSON_INLINE void value(T v) {
    if constexpr (std::is_signed_v<T>) {
      write_signed(v);
    } else {
      write_unsigned(v);
    }
  }
  void value(bool v);
  void value(double v);
  void value(std::string_view s);
  void value(const char* s) { value(std::string_view(s)); }
  // An array of numbers; unsigned integers and strong ids (their `.value`) take a fast path.
  template <typename Range>
  void array(const Range& r) {
    using T = std::ranges::range_value_t<Range>;
    begin_array();
    if constexpr (UnsignedId<T>) {
      if (!pretty_) {
        // Compact ids: no per-value bookkeeping beyond the comma.
        bool first = true;
        for (const T& x : r) {
          char* p = room(24);
          if (!first) *p++ = ',';
          first = false;
          pos_ = static_cast<std::size_t>(std::to_chars(p, p + 23, id_value(x)).ptr - buf_);
        }
        levels_[depth_ - 1].first = first;
        end_array();
        return;
      }
    }
    for (const T& x : r) value(id_value(x));
    end_array();
  }

 private:
  // One open object or array. Levels are reused (never destroyed while writing), so opening
  // one costs no allocation; the last key is a view of a source literal, or a copy in `owned`.
  struct Level {
    bool object = false, first = true, last_owned = false;
    std::uint64_t last_prefix = 0;  // key_prefix of the last key
    std::string_view last_literal;
    std::string owned;
    std::string_view last_key() const { return last_owned ? std::string_view(owned) : last_literal; }
  };
  void key_text(std::string_view k, bool lasting);
  HEXPROOF_JSON_INLINE void before_value() {
    if (pending_) {
      pending_ = false;
      return;
    }
    before_value_in_level();
  }
  HEXPROOF_JSON_INLINE void before_value_in_level() {
    if (depth_ == 0) return;
    Level& l = levels_[depth_ - 1];
    if (l.object) object_value_without_key();
    if (!l.first) put(',');
    l.first = false;
    if (pretty_) newline(2 * depth_);
  }
  [[noreturn]] static void object_value_without_key();
  void write_deferred(const DeferredJson::Deferred& d);
  void write_list_in_chunks(const DeferredJson::Deferred& d);
  std::size_t render_entries(const DeferredJson::Deferred& d, std::size_t begin, std::size_t end,
                             std::string& text) const;
  void put_through(const char* s, std::size_t n);
  struct ChunkTexts;
  std::unique_ptr<ChunkTexts> chunk_texts_;
  void newline(std::size_t indent);
  HEXPROOF_JSON_INLINE void open(char c, bool object) {
    put(c);
    if (depth_ == levels_.size()) levels_.emplace_back();
    Level& l = levels_[depth_++];
    l.object = object;
    l.first = true;
  }
  HEXPROOF_JSON_INLINE void close(char c) {
    const bool empty = levels_[--depth_].first;
    if (!empty && pretty_) newline(2 * depth_);
    put(c);
  }
  void emit(const nlohmann::json& v);
  bool has_placeholder(const nlohmann::json& v) const;
  HEXPROOF_JSON_INLINE void write_unsigned(std::uint64_t v) {
    before_value();
    char* p = room(24);
    pos_ = static_cast<std::size_t>(std::to_chars(p, p + 24, v).ptr - buf_);
  }
  void write_signed(std::int64_t v);
  void write_string(std::string_view s);
  // The output buffer: `room(n)` makes n <= kBufferSize bytes free at `buf_ + pos_`.
  HEXPROOF_JSON_INLINE void put(char c) {
    if (pos_ == end_) flush_buffer();
    buf_[pos_++] = c;
  }
  void put(const char* s, std::size_t n);
  HEXPROOF_JSON_INLINE char* room(std::size_t n) {
    if (end_ - pos_ < n) flush_buffer();
    return buf_ + pos_;
  }
  // Makes at least kBufferSize bytes free: writes the buffer out, or grows the text.
  void flush_buffer();
  void grow_text(std::size_t n);
  // A writer of one chunk of a list, straight into `text` (from its start; it keeps its size,
  // so a recycled text is not filled again): compact, without a stream.
  JsonWriter(std::string& text, const DeferredJson* deferred);

  static constexpr std::size_t kBufferSize = std::size_t{1} << 16;
  std::ostream* out_;  // null when writing into text_
  bool pretty_;
  const DeferredJson* deferred_;
  bool parallel_lists_;
  std::vector<Level> levels_;  // levels_[0, depth_) are open
  std::size_t depth_ = 0;
  bool pending_ = false;  // a key (or a placeholder) already placed the next value
  std::string* text_ = nullptr;
  std::unique_ptr<char[]> own_;  // the buffer of a writer to a stream
  char* buf_;
  std::size_t pos_ = 0, end_;  // bytes used; the buffer's size
  struct Serializer;  // nlohmann's, for DOM values and strings that need escaping
  std::unique_ptr<Serializer> ser_;
};

// The report as `hexproof ... --json` writes it: indented while its compact form is shorter
// than `indent_limit` bytes, compact beyond (indentation of a large mesh's lists only adds
// bytes), newline-terminated. Writes to `out` only; opening and closing files is the caller's.
void write_json_stream(const nlohmann::json& doc, const DeferredJson& deferred, std::ostream& out,
                       std::size_t indent_limit);

}  // namespace hexproof
