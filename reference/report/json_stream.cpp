#include "reference/report/json_stream.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstring>
#include <sstream>
#include <stdexcept>

#include <tbb/global_control.h>
#include <tbb/parallel_pipeline.h>

#include "reference/mesh/errors.h"

namespace hexproof {

nlohmann::json DeferredJson::add(Writer w) {
  writers_.push_back({std::move(w), 0, nullptr});
  return nlohmann::json::binary({}, static_cast<std::uint64_t>(writers_.size() - 1));
}

nlohmann::json DeferredJson::add_list(std::size_t count, EntryWriter e) {
  writers_.push_back({nullptr, count, std::move(e)});
  return nlohmann::json::binary({}, static_cast<std::uint64_t>(writers_.size() - 1));
}

const DeferredJson::Deferred* DeferredJson::find(const nlohmann::json& placeholder) const {
  if (!placeholder.is_binary() || !placeholder.get_binary().has_subtype()) return nullptr;
  const std::uint64_t id = placeholder.get_binary().subtype();
  return id < writers_.size() ? &writers_[id] : nullptr;
}

namespace {

nlohmann::json build_now(const DeferredJson::Writer& w) {
  std::ostringstream text;
  JsonWriter writer(text, /*pretty=*/false, nullptr);
  w(writer);
  writer.finish();
  return nlohmann::json::parse(text.str());
}

}  // namespace

nlohmann::json defer_or_build(DeferredJson* deferred, DeferredJson::Writer w) {
  if (deferred != nullptr) return deferred->add(std::move(w));
  return build_now(w);
}

nlohmann::json defer_list_or_build(DeferredJson* deferred, std::size_t count, DeferredJson::EntryWriter e) {
  if (deferred != nullptr) return deferred->add_list(count, std::move(e));
  return build_now([&](JsonWriter& w) {
    w.begin_array();
    for (std::size_t i = 0; i < count; ++i) e(w, i);
    w.end_array();
  });
}

// nlohmann's serializer writes into the writer's own buffer through its output-adapter
// interface; the writer's own characters (numbers, punctuation, plain strings) go there
// directly, without a virtual call or a temporary json value.
struct JsonWriter::Serializer {
  struct Adapter : nlohmann::detail::output_adapter_protocol<char> {
    explicit Adapter(JsonWriter& w) : writer(w) {}
    ~Adapter() override = default;
    void write_character(char c) override { writer.put(c); }
    void write_characters(const char* s, std::size_t n) override { writer.put(s, n); }
    JsonWriter& writer;
  };
  explicit Serializer(JsonWriter& w) : dump(std::make_shared<Adapter>(w), ' ') {}
  nlohmann::detail::serializer<nlohmann::json> dump;
};

JsonWriter::JsonWriter(std::ostream& out, bool pretty, const DeferredJson* deferred, bool parallel_lists)
    : out_(&out),
      pretty_(pretty),
      deferred_(deferred),
      parallel_lists_(parallel_lists),
      own_(std::make_unique_for_overwrite<char[]>(kBufferSize)),
      buf_(own_.get()),
      end_(kBufferSize),
      ser_(std::make_unique<Serializer>(*this)) {}

JsonWriter::JsonWriter(std::string& text, const DeferredJson* deferred)
    : out_(nullptr),
      pretty_(false),
      deferred_(deferred),
      parallel_lists_(false),
      text_(&text),
      buf_(text.data()),
      end_(text.size()),
      ser_(std::make_unique<Serializer>(*this)) {}

JsonWriter::~JsonWriter() = default;

// Straight to the stream buffer: an exception it throws (CountingBuf's) passes unchanged.
void JsonWriter::flush_buffer() {
  if (text_ != nullptr) {
    grow_text(kBufferSize);
    return;
  }
  const auto n = static_cast<std::streamsize>(pos_);
  pos_ = 0;
  if (n == 0) return;
  std::streambuf* buf = out_->rdbuf();
  if (buf == nullptr || buf->sputn(buf_, n) != n) out_->setstate(std::ios::badbit);
}

// Doubling, so that a chunk's text grows a few times in all (and a recycled one not at all).
void JsonWriter::grow_text(std::size_t n) {
  if (end_ - pos_ >= n) return;
  text_->resize(std::max({2 * text_->size(), pos_ + n, kBufferSize}));
  buf_ = text_->data();
  end_ = text_->size();
}

void JsonWriter::put(const char* s, std::size_t n) {
  if (n > end_ - pos_) {
    if (text_ != nullptr) {
      grow_text(n);
    } else {
      flush_buffer();
      if (n > kBufferSize) {
        std::streambuf* buf = out_->rdbuf();
        const auto m = static_cast<std::streamsize>(n);
        if (buf == nullptr || buf->sputn(s, m) != m) out_->setstate(std::ios::badbit);
        return;
      }
    }
  }
  std::memcpy(buf_ + pos_, s, n);
  pos_ += n;
}

void JsonWriter::finish() {
  if (text_ == nullptr) flush_buffer();
}

void JsonWriter::newline(std::size_t indent) {
  put('\n');
  while (indent > 0) {
    const std::size_t n = std::min(indent, kBufferSize / 2);
    std::memset(room(n), ' ', n);
    pos_ += n;
    indent -= n;
  }
}

void JsonWriter::object_value_without_key() {
  throw InternalError("JsonWriter: a value in an object needs a key");
}

namespace {

// std::string_view's operator<, without a call for the common case of an early difference.
bool key_less(std::string_view a, std::string_view b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i) {
    if (a[i] != b[i]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[i]);
  }
  return a.size() < b.size();
}

// Whether every byte is printable ASCII other than '"' and '\\' (what nlohmann writes as it
// is), eight bytes at a time: a byte below 0x20, equal to '"' or '\\', or with the high bit
// set shows up as a high bit in `bad` (the borrow tricks are exact for "some byte is").
bool plain_ascii(std::string_view s) {
  constexpr std::uint64_t kOnes = 0x0101010101010101u, kHigh = 0x8080808080808080u;
  auto has_zero = [](std::uint64_t x) { return (x - kOnes) & ~x & kHigh; };
  std::size_t i = 0;
  for (; i + 8 <= s.size(); i += 8) {
    std::uint64_t w = 0;
    std::memcpy(&w, s.data() + i, 8);
    const std::uint64_t bad = (w & kHigh) | ((w - kOnes * 0x20) & ~w & kHigh) | has_zero(w ^ (kOnes * '"')) |
                              has_zero(w ^ (kOnes * '\\'));
    if (bad != 0) return false;
  }
  for (; i < s.size(); ++i) {
    const auto u = static_cast<unsigned char>(s[i]);
    if (u < 0x20 || u >= 0x80 || u == '"' || u == '\\') return false;
  }
  return true;
}

}  // namespace

// `lasting`: `k` outlives the writer (a source literal), so the order check keeps a view of it.
void JsonWriter::key_text(std::string_view k, bool lasting) {
  if (depth_ == 0 || !levels_[depth_ - 1].object) throw InternalError("JsonWriter: a key outside an object");
  Level& l = levels_[depth_ - 1];
  const std::uint64_t prefix = key_prefix(k);
  if (!l.first && !(l.last_prefix < prefix || (l.last_prefix == prefix && key_less(l.last_key(), k))))
    throw InternalError("JsonWriter: key '" + std::string(k) + "' after '" + std::string(l.last_key()) + "'");
  l.last_prefix = prefix;
  l.last_owned = !lasting;
  if (lasting) {
    l.last_literal = k;
  } else {
    l.owned.assign(k);
  }
  const bool first = l.first;
  l.first = false;
  pending_ = true;
  // The compact form of a plain key, `,"key":`, in one copy.
  if (!pretty_ && k.size() + 4 <= kBufferSize && (lasting || plain_ascii(k))) {
    char* p = room(k.size() + 4);
    if (!first) *p++ = ',';
    *p++ = '"';
    std::memcpy(p, k.data(), k.size());
    p += k.size();
    *p++ = '"';
    *p++ = ':';
    pos_ = static_cast<std::size_t>(p - buf_);
    return;
  }
  if (!first) put(',');
  if (pretty_) newline(2 * depth_);
  write_string(k);
  if (pretty_) {
    put(": ", 2);
  } else {
    put(':');
  }
}

// Printable ASCII other than '"' and '\\' is written as it is (what nlohmann writes for it);
// anything else goes through nlohmann's escaping and UTF-8 checks.
void JsonWriter::write_string(std::string_view s) {
  if (!plain_ascii(s)) {
    ser_->dump.dump(nlohmann::json(std::string(s)), false, false, 0);
    return;
  }
  if (s.size() + 2 > kBufferSize) {
    put('"');
    put(s.data(), s.size());
    put('"');
    return;
  }
  char* p = room(s.size() + 2);
  p[0] = '"';
  std::memcpy(p + 1, s.data(), s.size());
  p[s.size() + 1] = '"';
  pos_ += s.size() + 2;
}

void JsonWriter::write_signed(std::int64_t v) {
  before_value();
  char* p = room(24);
  pos_ += static_cast<std::size_t>(std::to_chars(p, p + 24, v).ptr - p);
}

void JsonWriter::value(bool v) {
  before_value();
  if (v) {
    put("true", 4);
  } else {
    put("false", 5);
  }
}

// nlohmann's own shortest round-trip formatting (its dump_float), without building a value.
void JsonWriter::value(double v) {
  before_value();
  if (!std::isfinite(v)) {
    put("null", 4);
    return;
  }
  char* p = room(64);
  pos_ += static_cast<std::size_t>(nlohmann::detail::to_chars(p, p + 64, v) - p);
}

void JsonWriter::value(std::string_view s) {
  before_value();
  write_string(s);
}

void JsonWriter::value(const nlohmann::json& v) {
  before_value();
  emit(v);
}

bool JsonWriter::has_placeholder(const nlohmann::json& v) const {
  if (v.is_binary()) return true;
  if (v.is_structured()) {
    for (const auto& x : v) {
      if (has_placeholder(x)) return true;
    }
  }
  return false;
}

void JsonWriter::emit(const nlohmann::json& v) {
  if (!has_placeholder(v)) {
    ser_->dump.dump(v, pretty_, false, 2, static_cast<unsigned>(2 * depth_));
    return;
  }
  if (v.is_binary()) {
    const DeferredJson::Deferred* d = deferred_ != nullptr ? deferred_->find(v) : nullptr;
    if (d == nullptr) throw InternalError("JsonWriter: a placeholder without its writer");
    write_deferred(*d);
    return;
  }
  if (v.is_object()) {
    open('{', true);
    for (const auto& [k, x] : v.items()) {
      key(k);
      pending_ = false;
      emit(x);
    }
    close('}');
    return;
  }
  open('[', false);
  for (const auto& x : v) {
    before_value();
    emit(x);
  }
  close(']');
}

void JsonWriter::write_deferred(const DeferredJson::Deferred& d) {
  if (d.whole) {
    pending_ = true;  // the writer writes the one value in this slot
    d.whole(*this);
    return;
  }
  // With one thread the chunks would only add a copy.
  if (parallel_lists_ && !pretty_ &&
      tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism) > 1) {
    write_list_in_chunks(d);
    return;
  }
  pending_ = true;
  begin_array();
  for (std::size_t i = 0; i < d.count; ++i) d.entry(*this, i);
  end_array();
}

// Chunks in flight: enough that one large entry (a dual surface of 2.7 MB on genus3.vtk, a chunk
// of its own) is rendered while the other thread renders the chunks after it, not idle (8 left
// the other thread waiting once it had rendered the next 7).
constexpr std::size_t kChunkTokens = 16;

// The chunks' texts, kept for the writer's later lists: a text keeps its size, so the pages of
// a large chunk are faulted in once, not again for every chunk or list.
struct JsonWriter::ChunkTexts {
  std::string text[kChunkTokens];
};

// Compact: "[", the entries joined by ",", "]". Chunks of entries are rendered into texts in
// parallel and written in chunk order; a bounded number in flight bounds the memory. Chunk k
// uses text k % kChunkTokens: it enters the pipeline only once fewer than kChunkTokens chunks
// are in flight, and the last stage retires them in order, so chunk k - kChunkTokens is done.
void JsonWriter::write_list_in_chunks(const DeferredJson::Deferred& d) {
  const std::size_t n = d.count;
  const std::size_t chunk = std::clamp<std::size_t>(n / 256, 1, 1024);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  put('[');
  if (!chunk_texts_) chunk_texts_ = std::make_unique<ChunkTexts>();
  struct Rendered {
    const std::string* text;
    std::size_t size;
  };
  std::size_t next = 0;
  auto source = [&](tbb::flow_control& fc) -> std::size_t {
    if (next == chunks) fc.stop();
    return next++;
  };
  auto render = [&](std::size_t k) {
    std::string& text = chunk_texts_->text[k % kChunkTokens];
    return Rendered{&text, render_entries(d, k * chunk, std::min(n, (k + 1) * chunk), text)};
  };
  auto sink = [&](Rendered r) { put_through(r.text->data(), r.size); };
  tbb::parallel_pipeline(kChunkTokens,
                         tbb::make_filter<void, std::size_t>(tbb::filter_mode::serial_in_order, source) &
                             tbb::make_filter<std::size_t, Rendered>(tbb::filter_mode::parallel, render) &
                             tbb::make_filter<Rendered, void>(tbb::filter_mode::serial_in_order, sink));
  put(']');
}

// A chunk's text: past a few KB straight to the stream, not copied into the buffer first.
void JsonWriter::put_through(const char* s, std::size_t n) {
  if (n < kBufferSize / 16 || text_ != nullptr) {
    put(s, n);
    return;
  }
  flush_buffer();
  std::streambuf* buf = out_->rdbuf();
  const auto m = static_cast<std::streamsize>(n);
  if (buf == nullptr || buf->sputn(s, m) != m) out_->setstate(std::ios::badbit);
}

// Entries [begin, end) of a list written into `text` from its start, compact, each preceded by
// a comma but the list's first; returns the bytes written (the text's size may be larger).
std::size_t JsonWriter::render_entries(const DeferredJson::Deferred& d, std::size_t begin, std::size_t end,
                                       std::string& text) const {
  JsonWriter w(text, deferred_);
  for (std::size_t i = begin; i < end; ++i) {
    if (i > 0) w.put(',');
    d.entry(w, i);
  }
  return w.pos_;
}

namespace {

// Holds the first `limit` bytes written; once they are reached, writes them to `out` and passes
// everything after straight through. A write `out` refuses sets its badbit (as a direct write
// would).
class HoldThenPass : public std::streambuf {
 public:
  HoldThenPass(std::ostream& out, std::size_t limit) : out_(out), limit_(limit) {}
  bool passing() const { return passing_; }

 protected:
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    if (passing_) return pass(s, n);
    held_.append(s, static_cast<std::size_t>(n));
    if (held_.size() >= limit_) {
      passing_ = true;
      const auto size = static_cast<std::streamsize>(held_.size());
      const bool ok = pass(held_.data(), size) == size;
      std::string().swap(held_);
      if (!ok) return 0;
    }
    return n;
  }
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    const char ch = traits_type::to_char_type(c);
    return xsputn(&ch, 1) == 1 ? c : traits_type::eof();
  }

 private:
  std::streamsize pass(const char* s, std::streamsize n) {
    std::streambuf* buf = out_.rdbuf();
    const std::streamsize done = buf == nullptr ? 0 : buf->sputn(s, n);
    if (done != n) out_.setstate(std::ios::badbit);
    return done;
  }
  std::ostream& out_;
  std::size_t limit_;
  bool passing_ = false;
  std::string held_;
};

}  // namespace

// The layout depends on the compact size, known only once written: the compact form is written
// first, held back until `indent_limit` bytes; a report that reaches them is already on its way
// out in its final form (one pass), a smaller one is written again indented.
void write_json_stream(const nlohmann::json& doc, const DeferredJson& deferred, std::ostream& out,
                       std::size_t indent_limit) {
  HoldThenPass hold(out, indent_limit);
  {
    std::ostream compact(&hold);
    JsonWriter w(compact, /*pretty=*/false, &deferred, /*parallel_lists=*/true);
    w.value(doc);
    w.finish();
  }
  if (!hold.passing()) {
    JsonWriter w(out, /*pretty=*/true, &deferred, /*parallel_lists=*/true);
    w.value(doc);
    w.finish();
  }
  out << '\n';
}

}  // namespace hexproof
