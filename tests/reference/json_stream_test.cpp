#include "reference/report/json_stream.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include <tbb/global_control.h>

#include "generators/pillow.h"
#include "generators/polycube.h"
#include "reference/mesh/errors.h"
#include "reference/dual_surface/dual_surface_analysis.h"
#include "reference/report/dual_surfaces_report.h"
#include "reference/report/sheets_report.h"
#include "reference/report/structure_report.h"
#include "support/analysis.h"

using namespace hexproof::generators;

namespace hexproof {
namespace {

std::string streamed(const nlohmann::json& doc, const DeferredJson& deferred, std::size_t indent_limit) {
  std::ostringstream out;
  write_json_stream(doc, deferred, out, indent_limit);
  return out.str();
}

// Values whose spelling differs between JSON writers: exponents, halves, negative and huge
// integers, escapes, non-finite doubles (null), empty containers at every depth.
nlohmann::json awkward_document() {
  return {{"small", 1e-05},
          {"tiny", 1.5e-300},
          {"big", 1e16},
          {"third", 1.0 / 3},
          {"whole", 2.0},
          {"negative", -7},
          {"huge", std::numeric_limits<std::uint64_t>::max()},
          {"text", "quote \" backslash \\ tab \t newline \n unicode é"},
          {"nan", std::nan("")},
          {"flags", {true, false, nullptr}},
          {"empty_array", nlohmann::json::array()},
          {"empty_object", nlohmann::json::object()},
          {"nested", {{"a", nlohmann::json::array({nlohmann::json::array(), nlohmann::json::object()})}, {"b", {1, 2}}}}};
}

TEST(JsonStream, WholeDomIsWrittenAsNlohmannDumpsIt) {
  const nlohmann::json doc = awkward_document();
  EXPECT_EQ(streamed(doc, {}, 1 << 20), doc.dump(2) + "\n");
  EXPECT_EQ(streamed(doc, {}, 10), doc.dump() + "\n");  // compact past the limit
}

// The layout switches to compact exactly when the compact form reaches the limit, including
// when it does so in the middle of the writer's buffer or of a deferred list.
TEST(JsonStream, CompactExactlyFromTheLimit) {
  const nlohmann::json doc = awkward_document();
  const std::size_t size = doc.dump().size();
  EXPECT_EQ(streamed(doc, {}, size + 1), doc.dump(2) + "\n");
  EXPECT_EQ(streamed(doc, {}, size), doc.dump() + "\n");
  EXPECT_EQ(streamed(doc, {}, 1), doc.dump() + "\n");
  DeferredJson deferred;
  nlohmann::json with = {{"before", 1}};
  with["list"] = deferred.add_list(100000, [](JsonWriter& w, std::size_t i) { w.value(i); });
  nlohmann::json without = {{"before", 1}, {"list", nlohmann::json::array()}};
  for (std::size_t i = 0; i < 100000; ++i) without["list"].push_back(i);
  const std::size_t list_size = without.dump().size();  // over the writer's 64 KB buffer
  for (std::size_t limit : {std::size_t{5}, std::size_t{70000}, list_size, list_size + 1}) {
    EXPECT_EQ(streamed(with, deferred, limit), (limit <= list_size ? without.dump() : without.dump(2)) + "\n")
        << "limit " << limit;
  }
}

// A stream that refuses bytes past the held part ends bad, as a direct write would leave it.
TEST(JsonStream, RefusedBytesLeaveTheStreamBad) {
  struct Refusing : std::streambuf {
    int_type overflow(int_type) override { return traits_type::eof(); }
    std::streamsize xsputn(const char*, std::streamsize) override { return 0; }
  } refusing;
  std::ostream out(&refusing);
  write_json_stream(awkward_document(), {}, out, 8);
  EXPECT_TRUE(out.bad());
}

// Keys and strings with a character that needs escaping (or is not ASCII) at every place of
// an eight-byte word and of the tail are escaped as nlohmann escapes them, and plain ones are
// copied as they are.
TEST(JsonStream, KeysAndStringsAreEscapedAsNlohmannEscapesThem) {
  nlohmann::json expected = nlohmann::json::array();
  std::vector<std::string> texts;
  for (const char* special : {"\"", "\\", "\x01", "\x1f", "\t", "\x7f", "\xc3\xa9", " ", "~"}) {
    for (std::size_t at = 0; at < 19; ++at) {
      std::string t(19, 'k');
      t.replace(at, 1, special);
      texts.push_back(t);
      expected.push_back({{t, t}});
    }
  }
  for (const bool pretty : {false, true}) {
    std::ostringstream out;
    JsonWriter w(out, pretty, nullptr);
    w.begin_array();
    for (const std::string& t : texts) {
      w.begin_object();
      w.key(t);
      w.value(std::string_view(t));
      w.end_object();
    }
    w.end_array();
    w.finish();
    EXPECT_EQ(out.str(), pretty ? expected.dump(2) : expected.dump()) << (pretty ? "pretty" : "compact");
  }
}

// A deferred list writes, in place, the very bytes its DOM would have.
TEST(JsonStream, DeferredListsWriteTheBytesOfTheirDom) {
  DeferredJson deferred;
  nlohmann::json with = awkward_document(), without = awkward_document();
  auto list = [](JsonWriter& w) {
    w.begin_array();
    for (std::uint32_t i = 0; i < 3; ++i) {
      w.begin_object();
      w.key("id");
      w.value(i);
      w.key("ids");
      w.array(std::vector<std::uint32_t>(i, 7));
      w.key("x");
      w.value(0.1 * i);
      w.end_object();
    }
    w.end_array();
  };
  with["nested"]["list"] = deferred.add(list);
  without["nested"]["list"] = defer_or_build(nullptr, list);
  EXPECT_EQ(without["nested"]["list"].size(), 3u);
  for (std::size_t limit : {std::size_t{1} << 20, std::size_t{16}}) {
    EXPECT_EQ(streamed(with, deferred, limit), streamed(without, {}, limit));
  }
  EXPECT_EQ(streamed(without, {}, 1 << 20), without.dump(2) + "\n");
}

// The report sections of a real analysis, deferred or built whole, give the same bytes,
// indented and compact.
TEST(JsonStream, ReportSectionsStreamAsTheirDom) {
  const HexMesh m = pad(make_polycube({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, 2));
  const testing::Analysis a = testing::analyse(m);
  const SheetDecomposition d(a.bc, MetricProfile::kPaper);
  const DualSurfaceAnalyses duals = analyse_dual_surfaces(a.mesh, a.topo, a.bc, d);
  const FineDual fine = FineDual::build(a.topo);
  for (bool lists : {true, false}) {
    DeferredJson deferred;
    nlohmann::json streamed_doc, built;
    streamed_doc["singularities"] = singularities_json(a.topo, a.sing, lists, &deferred);
    built["singularities"] = singularities_json(a.topo, a.sing, lists);
    streamed_doc["dual"] = dual_json(fine, lists, &deferred);
    built["dual"] = dual_json(fine, lists);
    streamed_doc["base_complex"] = base_complex_json(a.topo, a.bc, lists, &deferred);
    built["base_complex"] = base_complex_json(a.topo, a.bc, lists);
    add_sheet_sections(streamed_doc, d, lists, &deferred);
    add_sheet_sections(built, d, lists);
    streamed_doc["dual_surfaces"] = dual_surfaces_json(duals, lists, &deferred);
    built["dual_surfaces"] = dual_surfaces_json(duals, lists);
    EXPECT_EQ(deferred.empty(), false);
    EXPECT_EQ(streamed(streamed_doc, deferred, 1 << 30), built.dump(2) + "\n");
    EXPECT_EQ(streamed(streamed_doc, deferred, 64), built.dump() + "\n");
  }
}

// A list of entries is written in parallel chunks when compact: the same bytes as its DOM for
// empty, one-entry and many-chunk lists, whatever the thread count.
TEST(JsonStream, ChunkedListsWriteTheBytesOfTheirDom) {
  auto entry = [](JsonWriter& w, std::size_t i) {
    w.begin_object();
    w.key("id");
    w.value(i);
    w.key("ids");
    w.array(std::vector<std::uint32_t>(i % 5, static_cast<std::uint32_t>(i)));
    w.key("name");
    w.value(i % 7 == 0 ? "needs \"escaping\"" : "plain");
    w.key("x");
    w.value(1.0 / static_cast<double>(i + 1));
    w.end_object();
  };
  for (std::size_t count : {std::size_t{0}, std::size_t{1}, std::size_t{3000}, std::size_t{20000}}) {
    DeferredJson deferred;
    nlohmann::json with = {{"a", 1}, {"z", "end"}}, without = with;
    with["list"] = deferred.add_list(count, entry);
    without["list"] = defer_list_or_build(nullptr, count, entry);
    ASSERT_EQ(without["list"].size(), count);
    const std::string expected = without.dump() + "\n";
    for (int threads : {1, 4}) {
      tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
      EXPECT_EQ(streamed(with, deferred, 16), expected) << count << " entries, " << threads << " threads";
    }
    if (count <= 3000) {
      EXPECT_EQ(streamed(with, deferred, std::size_t{1} << 30), without.dump(2) + "\n");
    }
  }
}

TEST(JsonStream, KeysOutOfOrderAreRefused) {
  std::ostringstream out;
  JsonWriter w(out, true, nullptr);
  w.begin_object();
  w.key("b");
  w.value(1u);
  EXPECT_THROW(w.key("a"), InternalError);
}

// Source literals and keys known only when running share one order check; a running key is
// remembered by copy (its buffer may change after the call), and levels reopened after a close
// start their order afresh.
TEST(JsonStream, LiteralAndRunningKeysAreCheckedInOneOrder) {
  for (const bool pretty : {false, true}) {
    std::ostringstream out;
    JsonWriter w(out, pretty, nullptr);
    w.begin_array();
    for (int round = 0; round < 2; ++round) {
      w.begin_object();
      std::string running = "b";
      w.key("a");
      w.value(1u);
      w.key(running);
      w.value(2u);
      running = "zz";  // the writer kept "b", not a view of this buffer
      w.key("c");
      w.begin_object();
      w.key("a");
      w.value(true);
      w.end_object();
      w.key(std::string("d\\"));
      w.value(3u);
      w.end_object();
    }
    w.end_array();
    w.finish();
    const nlohmann::json one = {{"a", 1}, {"b", 2}, {"c", {{"a", true}}}, {"d\\", 3}};
    const nlohmann::json expected = {one, one};
    EXPECT_EQ(out.str(), pretty ? expected.dump(2) : expected.dump());
  }
  std::ostringstream out;
  JsonWriter w(out, false, nullptr);
  w.begin_object();
  w.key(std::string("m"));
  EXPECT_THROW(w.key("l"), InternalError);
  w.begin_object();
  w.key("m");
  EXPECT_THROW(w.key(std::string_view("b")), InternalError);
  w.begin_object();
  w.key("identified_links");  // the first eight bytes are equal: the whole keys decide
  EXPECT_THROW(w.key("identified_corners"), InternalError);
  w.key("identified_patches");
  EXPECT_THROW(w.key(std::string("identified_")), InternalError);
}

}  // namespace
}  // namespace hexproof
