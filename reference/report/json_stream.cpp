#include "reference/report/json_stream.h"

#include <charconv>
#include <sstream>
#include <stdexcept>

namespace hexproof {

nlohmann::json DeferredJson::add(Writer w) {
  writers_.push_back(std::move(w));
  return nlohmann::json::binary({}, static_cast<std::uint64_t>(writers_.size() - 1));
}

const DeferredJson::Writer* DeferredJson::find(const nlohmann::json& placeholder) const {
  if (!placeholder.is_binary() || !placeholder.get_binary().has_subtype()) return nullptr;
  const std::uint64_t id = placeholder.get_binary().subtype();
  return id < writers_.size() ? &writers_[id] : nullptr;
}

nlohmann::json defer_or_build(DeferredJson* deferred, DeferredJson::Writer w) {
  if (deferred != nullptr) return deferred->add(std::move(w));
  std::ostringstream text;
  JsonWriter writer(text, /*pretty=*/false, nullptr);
  w(writer);
  writer.finish();
  return nlohmann::json::parse(text.str());
}

// Output goes through one buffer shared by the writer's own characters and nlohmann's
// serializer (through its output-adapter interface), flushed to the stream in large blocks.
struct JsonWriter::Serializer {
  struct Buffer : nlohmann::detail::output_adapter_protocol<char> {
    explicit Buffer(std::ostream& o) : out(o) { data.reserve(kSize); }
    ~Buffer() override = default;
    void write_character(char c) override {
      data.push_back(c);
      if (data.size() >= kSize) flush();
    }
    void write_characters(const char* s, std::size_t n) override {
      data.append(s, n);
      if (data.size() >= kSize) flush();
    }
    // Straight to the stream buffer: an exception it throws (CountingBuf's) passes unchanged.
    void flush() {
      const auto n = static_cast<std::streamsize>(data.size());
      std::streambuf* buf = out.rdbuf();
      if (buf == nullptr || buf->sputn(data.data(), n) != n) out.setstate(std::ios::badbit);
      data.clear();
    }
    static constexpr std::size_t kSize = std::size_t{1} << 16;
    std::ostream& out;
    std::string data;
  };
  explicit Serializer(std::ostream& o) : buffer(std::make_shared<Buffer>(o)), dump(buffer, ' ') {}
  std::shared_ptr<Buffer> buffer;
  nlohmann::detail::serializer<nlohmann::json> dump;
};

JsonWriter::JsonWriter(std::ostream& out, bool pretty, const DeferredJson* deferred)
    : out_(out), pretty_(pretty), deferred_(deferred), ser_(std::make_unique<Serializer>(out)) {}

JsonWriter::~JsonWriter() = default;

void JsonWriter::finish() { ser_->buffer->flush(); }

void JsonWriter::newline(std::size_t indent) {
  auto& b = ser_->buffer->data;
  b.push_back('\n');
  b.append(indent, ' ');
}

void JsonWriter::before_value() {
  if (pending_) {
    pending_ = false;
    return;
  }
  if (levels_.empty()) return;
  Level& l = levels_.back();
  if (l.object) throw std::logic_error("JsonWriter: a value in an object needs a key");
  if (!l.first) ser_->buffer->write_character(',');
  l.first = false;
  if (pretty_) newline(2 * levels_.size());
}

void JsonWriter::open(char c, bool object) {
  ser_->buffer->write_character(c);
  levels_.push_back({object, true, {}});
}

void JsonWriter::close(char c) {
  const bool empty = levels_.back().first;
  levels_.pop_back();
  if (!empty && pretty_) newline(2 * levels_.size());
  ser_->buffer->write_character(c);
}

void JsonWriter::begin_object() {
  before_value();
  open('{', true);
}
void JsonWriter::end_object() { close('}'); }
void JsonWriter::begin_array() {
  before_value();
  open('[', false);
}
void JsonWriter::end_array() { close(']'); }

void JsonWriter::key(std::string_view k) {
  if (levels_.empty() || !levels_.back().object) throw std::logic_error("JsonWriter: a key outside an object");
  Level& l = levels_.back();
  if (!l.first && !(l.last_key < k))
    throw std::logic_error("JsonWriter: key '" + std::string(k) + "' after '" + l.last_key + "'");
  l.last_key.assign(k);
  if (!l.first) ser_->buffer->write_character(',');
  l.first = false;
  if (pretty_) newline(2 * levels_.size());
  ser_->dump.dump(nlohmann::json(std::string(k)), false, false, 0);
  ser_->buffer->write_characters(pretty_ ? ": " : ":", pretty_ ? 2 : 1);
  pending_ = true;
}

void JsonWriter::write_unsigned(std::uint64_t v) {
  before_value();
  char digits[24];
  const auto r = std::to_chars(digits, digits + sizeof digits, v);
  ser_->buffer->write_characters(digits, static_cast<std::size_t>(r.ptr - digits));
}

void JsonWriter::write_signed(std::int64_t v) {
  before_value();
  char digits[24];
  const auto r = std::to_chars(digits, digits + sizeof digits, v);
  ser_->buffer->write_characters(digits, static_cast<std::size_t>(r.ptr - digits));
}

void JsonWriter::value(bool v) {
  before_value();
  ser_->buffer->write_characters(v ? "true" : "false", v ? 4 : 5);
}

void JsonWriter::value(double v) {
  before_value();
  ser_->dump.dump(nlohmann::json(v), false, false, 0);
}

void JsonWriter::value(std::string_view s) {
  before_value();
  ser_->dump.dump(nlohmann::json(std::string(s)), false, false, 0);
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
    ser_->dump.dump(v, pretty_, false, 2, static_cast<unsigned>(2 * levels_.size()));
    return;
  }
  if (v.is_binary()) {
    const DeferredJson::Writer* w = deferred_ != nullptr ? deferred_->find(v) : nullptr;
    if (w == nullptr) throw std::logic_error("JsonWriter: a placeholder without its writer");
    pending_ = true;  // the writer writes the one value in this slot
    (*w)(*this);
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

namespace {

// Counts bytes and stops the walk, by throwing, once `limit` is reached.
class CountingBuf : public std::streambuf {
 public:
  explicit CountingBuf(std::size_t limit) : limit_(limit) {}
  struct Reached {};
  std::size_t count() const { return count_; }

 protected:
  std::streamsize xsputn(const char*, std::streamsize n) override {
    count_ += static_cast<std::size_t>(n);
    if (count_ >= limit_) throw Reached{};
    return n;
  }
  int_type overflow(int_type c) override {
    if (++count_ >= limit_) throw Reached{};
    return c;
  }

 private:
  std::size_t limit_, count_ = 0;
};

}  // namespace

void write_json_stream(const nlohmann::json& doc, const DeferredJson& deferred, std::ostream& out,
                       std::size_t indent_limit) {
  bool pretty = true;
  // The compact size decides the layout: count it, stopping at the limit (a large report is
  // then written compact, and this pass cost at most `indent_limit` bytes of work).
  {
    CountingBuf counter(indent_limit);
    std::ostream sink(&counter);
    try {
      JsonWriter w(sink, false, &deferred);
      w.value(doc);
      w.finish();
    } catch (const CountingBuf::Reached&) {
      pretty = false;
    }
  }
  JsonWriter w(out, pretty, &deferred);
  w.value(doc);
  w.finish();
  out << '\n';
}

}  // namespace hexproof
