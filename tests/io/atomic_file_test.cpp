// AtomicFile: the target is replaced only when complete; failures leave the old file and no
// temporary; an output over a protected input is refused whatever its spelling.
#include "reference/io/atomic_file.h"

#include <gtest/gtest.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <thread>

#include "reference/io/mesh_io.h"
#include "support/test_meshes.h"

namespace hexproof::io {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("hexproof-atomic-" + name);
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void spit(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// How many names `dir` holds: a leftover temporary adds one.
std::size_t entries(const fs::path& dir) {
  return static_cast<std::size_t>(std::distance(fs::directory_iterator(dir), {}));
}

TEST(AtomicFile, CommitReplacesTheTargetWithTheWholeText) {
  const fs::path d = fresh("commit");
  spit(d / "a.txt", "old");
  const std::string big(300000, 'x');  // larger than the stream's buffer
  write_file_atomically(d / "a.txt", big + "end");
  EXPECT_EQ(slurp(d / "a.txt"), big + "end");
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, CopyReplacesTheTargetWholeOrNamesTheMissingSource) {
  const fs::path d = fresh("copy");
  std::string big(200000, 'y');
  big += "tail";
  spit(d / "src.bin", big);
  spit(d / "dst.bin", "old");
  copy_file_atomically(d / "src.bin", d / "dst.bin");
  EXPECT_EQ(slurp(d / "dst.bin"), big);
  try {
    copy_file_atomically(d / "gone.bin", d / "dst.bin");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("cannot read " + (d / "gone.bin").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(slurp(d / "dst.bin"), big);
  EXPECT_EQ(entries(d), 2u);
}

TEST(AtomicFile, AThrowMidWriteLeavesTheOldFileAndNoTemporary) {
  const fs::path d = fresh("throw");
  spit(d / "out.json", "the old report");
  try {
    AtomicFile f(d / "out.json");
    f.write(std::string(200000, 'y'));  // half of the new content is on disk in the temporary
    EXPECT_TRUE(fs::exists(f.temp_path()));
    EXPECT_EQ(f.temp_path().parent_path(), d);
    throw std::runtime_error("writer failed half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(d / "out.json"), "the old report");
  EXPECT_EQ(entries(d), 1u);
}

// Past 8 MB a thread makes the data durable while it is written and a replaced file is freed
// after the rename: the same promises hold on that path.
constexpr std::size_t kLarge = std::size_t{20} << 20;

// How many descriptors the process has open (a replaced file still held adds one).
std::size_t open_descriptors() { return entries("/proc/self/fd"); }

TEST(AtomicFile, ALargeFileThatThrowsMidWriteLeavesTheOldReportAndNoTemporary) {
  const fs::path d = fresh("large-throw");
  const std::string old(kLarge, 'o');
  spit(d / "out.json", old);
  const std::size_t fds = open_descriptors();
  try {
    AtomicFile f(d / "out.json");
    f.write(std::string(kLarge, 'n'));  // past two blocks: the background fdatasync has started
    f.stream().flush();
    EXPECT_GE(fs::file_size(f.temp_path()), kLarge);
    throw std::runtime_error("writer failed half-way");
  } catch (const std::runtime_error&) {
  }
  EXPECT_EQ(slurp(d / "out.json"), old);
  EXPECT_EQ(entries(d), 1u);
  EXPECT_EQ(open_descriptors(), fds);
}

TEST(AtomicFile, ALargeReportReplacesTheOldOneAndLeavesNoOtherName) {
  const fs::path d = fresh("large-replace");
  spit(d / "out.json", std::string(kLarge, 'o'));
  const std::size_t fds = open_descriptors();
  std::string text(kLarge + 12345, 'n');
  text.back() = 'e';
  write_file_atomically(d / "out.json", text);
  EXPECT_EQ(slurp(d / "out.json"), text);
  EXPECT_EQ(entries(d), 1u);  // neither the temporary nor a hidden name of the old report
  // The old report's descriptor is closed by a thread of its own, soon.
  for (int i = 0; i < 500 && open_descriptors() > fds; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(open_descriptors(), fds);
}

TEST(AtomicFile, ALargeFileOverALinkedTargetKeepsTheOtherName) {
  const fs::path d = fresh("large-linked");
  const std::string old(kLarge, 'o');
  spit(d / "out.json", old);
  fs::create_hard_link(d / "out.json", d / "kept.json");  // the old report has another name
  write_file_atomically(d / "out.json", std::string(kLarge, 'n'));
  EXPECT_EQ(slurp(d / "out.json"), std::string(kLarge, 'n'));
  EXPECT_EQ(slurp(d / "kept.json"), old);
  EXPECT_EQ(entries(d), 2u);
}

// Past 1 MB a writer thread does the write() calls from a ring of blocks: pieces of every size,
// across the blocks' edges, arrive whole and in order.
TEST(AtomicFile, PiecesOfEverySizeArriveInOrderThroughTheWriterThread) {
  const fs::path d = fresh("pieces");
  std::string expected;
  {
    AtomicFile f(d / "out.json");
    std::uint32_t x = 12345;
    while (expected.size() < (std::size_t{12} << 20)) {
      x = x * 1103515245u + 12345u;
      const std::size_t n = (x >> 8) % 3 == 0 ? (x >> 4) % 700000 : (x >> 4) % 300;
      std::string piece(n, static_cast<char>('a' + expected.size() % 26));
      if (n > 0) piece.back() = '|';
      expected += piece;
      if (n == 1) {
        f.stream().put(piece[0]);  // through overflow(), one character
      } else {
        f.write(piece);
      }
    }
    f.commit();
  }
  EXPECT_EQ(slurp(d / "out.json"), expected);
  EXPECT_EQ(entries(d), 1u);
}

// Caps the size of files this process may write (so that a write() fails with EFBIG instead of
// raising SIGXFSZ) while alive.
class FileSizeCap {
 public:
  explicit FileSizeCap(rlim_t bytes) : old_signal_(std::signal(SIGXFSZ, SIG_IGN)) {
    ::getrlimit(RLIMIT_FSIZE, &old_);
    rlimit cap = old_;
    cap.rlim_cur = bytes;
    ::setrlimit(RLIMIT_FSIZE, &cap);
  }
  ~FileSizeCap() {
    ::setrlimit(RLIMIT_FSIZE, &old_);
    std::signal(SIGXFSZ, old_signal_);
  }
  FileSizeCap(const FileSizeCap&) = delete;
  FileSizeCap& operator=(const FileSizeCap&) = delete;

 private:
  rlimit old_{};
  void (*old_signal_)(int);
};

// A write() that fails on the writer thread (here: past the file size cap) is reported by
// commit() with its reason, and the old report, the folder and the descriptors are as before.
TEST(AtomicFile, AnErrorOnTheWriterThreadIsReportedAndTheTargetKept) {
  const fs::path d = fresh("writer-error");
  spit(d / "out.json", "the old report");
  const std::size_t fds = open_descriptors();
  {
    const FileSizeCap cap(std::size_t{3} << 20);  // past kThreadedAfter: the thread's write fails
    AtomicFile f(d / "out.json");
    for (int i = 0; i < 40; ++i) f.write(std::string(std::size_t{1} << 18, 'n'));  // 10 MB
    try {
      f.commit();
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      const std::string what = e.what();
      EXPECT_NE(what.find("cannot write " + (d / "out.json").string()), std::string::npos) << what;
      EXPECT_NE(what.find(std::strerror(EFBIG)), std::string::npos) << what;
    }
  }
  EXPECT_EQ(slurp(d / "out.json"), "the old report");
  EXPECT_EQ(entries(d), 1u);
  EXPECT_EQ(open_descriptors(), fds);
}

// The same error met while the caller is still writing: the stream goes bad and a writer that
// throws then leaves the old report too.
TEST(AtomicFile, AnErrorOnTheWriterThreadMakesTheStreamBad) {
  const fs::path d = fresh("writer-error-bad");
  spit(d / "out.json", "the old report");
  {
    const FileSizeCap cap(std::size_t{2} << 20);
    AtomicFile f(d / "out.json");
    for (int i = 0; i < 200 && f.stream().good(); ++i) f.write(std::string(std::size_t{1} << 18, 'n'));
    EXPECT_TRUE(f.stream().bad());
  }
  EXPECT_EQ(slurp(d / "out.json"), "the old report");
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, AMeshWriterFailingMidWayLeavesTheOldMesh) {
  const fs::path d = fresh("mesh");
  const fs::path out = d / "m.vtu";
  write_mesh(testing::single_hex(), out);
  const std::string before = slurp(out);
  MeshFields bad;
  bad.cell_data.push_back({"wrong_length", 1, {1.0, 2.0}});  // one hex, two values: the writer throws
  EXPECT_THROW(write_mesh(testing::single_hex(), out, bad), std::invalid_argument);
  EXPECT_EQ(slurp(out), before);
  EXPECT_EQ(entries(d), 1u);
}

// A writer's exception caught inside the stream leaves it bad and drops the rest of the text:
// the commit must fail rather than put the shortened file in the old one's place.
TEST(AtomicFile, AStreamLeftBadIsNotCommitted) {
  const fs::path d = fresh("bad-stream");
  spit(d / "report.json", "old report");
  {
    AtomicFile f(d / "report.json");
    f.stream() << "the first half";
    f.stream().setstate(std::ios::badbit);
    try {
      f.commit();
      ADD_FAILURE() << "no error";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find((d / "report.json").string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurp(d / "report.json"), "old report");
  EXPECT_EQ(entries(d), 1u);
}

TEST(AtomicFile, ACommitThatCannotRenameNamesTheTargetAndCleansUp) {
  const fs::path d = fresh("rename");
  fs::create_directories(d / "sub");  // a folder where the file should go: rename fails
  try {
    write_file_atomically(d / "sub", "text");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find((d / "sub").string()), std::string::npos) << e.what();
  }
  EXPECT_EQ(entries(d), 1u);
  EXPECT_TRUE(fs::is_directory(d / "sub"));
}

TEST(AtomicFile, AMissingFolderIsAnErrorWithTheReason) {
  const fs::path d = fresh("nofolder");
  try {
    write_file_atomically(d / "none" / "r.json", "{}");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("r.json"), std::string::npos) << m;
    EXPECT_NE(m.find("No such file or directory"), std::string::npos) << m;
  }
}

TEST(AtomicFile, ASymbolicLinkKeepsPointingAtTheNewContent) {
  const fs::path d = fresh("symlink");
  spit(d / "real.txt", "old");
  fs::create_symlink("real.txt", d / "link.txt");
  write_file_atomically(d / "link.txt", "new");
  EXPECT_TRUE(fs::is_symlink(d / "link.txt"));
  EXPECT_EQ(slurp(d / "real.txt"), "new");
}

TEST(AtomicFile, AReplacedFileKeepsItsPermissions) {
  const fs::path d = fresh("mode");
  spit(d / "a.txt", "old");
  ASSERT_EQ(::chmod((d / "a.txt").c_str(), 0640), 0);
  write_file_atomically(d / "a.txt", "new");
  struct stat st {};
  ASSERT_EQ(::stat((d / "a.txt").c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0640u);
}

TEST(RefuseSameFile, EverySpellingOfTheSameFileIsRefusedNamingBothPaths) {
  const fs::path d = fresh("same");
  spit(d / "in.mesh", "data");
  fs::create_hard_link(d / "in.mesh", d / "hard.mesh");
  fs::create_symlink("in.mesh", d / "soft.mesh");
  const fs::path dotted = d / "." / "in.mesh";
  for (const fs::path& out : {d / "in.mesh", dotted, d / "hard.mesh", d / "soft.mesh"}) {
    try {
      refuse_same_file(d / "in.mesh", out);
      ADD_FAILURE() << out << " not refused";
    } catch (const SameFileError& e) {
      const std::string m = e.what();
      EXPECT_NE(m.find(out.string()), std::string::npos) << m;
      EXPECT_NE(m.find((d / "in.mesh").string()), std::string::npos) << m;
    }
  }
  spit(d / "other.mesh", "data");  // same bytes, another file
  EXPECT_NO_THROW(refuse_same_file(d / "in.mesh", d / "other.mesh"));
  EXPECT_NO_THROW(refuse_same_file(d / "in.mesh", d / "absent.mesh"));
}

TEST(ProtectInput, AnAtomicFileOverAProtectedInputIsRefusedAndTheInputKept) {
  const fs::path d = fresh("protect");
  spit(d / "input.vtu", "precious");
  fs::create_hard_link(d / "input.vtu", d / "alias.vtu");
  protect_input(d / "input.vtu");
  EXPECT_THROW(AtomicFile f(d / "alias.vtu"), SameFileError);
  EXPECT_THROW(write_file_atomically(d / "input.vtu", "x"), SameFileError);
  EXPECT_EQ(slurp(d / "input.vtu"), "precious");
  EXPECT_EQ(entries(d), 2u);
}

TEST(MakeOutputFolder, ARegularFileInTheWayIsNamedWithoutLibraryJargon) {
  const fs::path d = fresh("folder");
  spit(d / "file", "x");
  try {
    make_output_folder(d / "file");
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find((d / "file").string()), std::string::npos) << m;
    EXPECT_NE(m.find("not a folder"), std::string::npos) << m;
    EXPECT_EQ(m.find("filesystem error"), std::string::npos) << m;
  }
  make_output_folder(d / "x" / "y");
  EXPECT_TRUE(fs::is_directory(d / "x" / "y"));
}

}  // namespace
}  // namespace hexproof::io

namespace hexproof::io {
namespace {

TEST(AtomicFile, ADeviceIsWrittenInPlaceNotReplaced) {
  EXPECT_NO_THROW(write_file_atomically("/dev/null", "discarded"));
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode));
}

}  // namespace
}  // namespace hexproof::io
