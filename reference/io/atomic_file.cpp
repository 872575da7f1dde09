#include "reference/io/atomic_file.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <condition_variable>
#include <cstring>
#include <fstream>
#include <mutex>
#include <system_error>
#include <thread>
#include <utility>
#include <vector>

#include "reference/io/temp_registry.h"

namespace hexproof::io {
namespace {

struct FileId {
  dev_t dev;
  ino_t ino;
  bool operator==(const FileId&) const = default;
};

std::mutex& protected_mutex() {
  static std::mutex m;
  return m;
}
std::vector<FileId>& protected_files() {
  static std::vector<FileId> ids;
  return ids;
}

bool file_id(const std::filesystem::path& p, FileId* id) {
  struct stat st {};
  if (::stat(p.c_str(), &st) != 0) return false;
  *id = {st.st_dev, st.st_ino};
  return true;
}

std::string reason(int err) { return std::strerror(err); }

// New files get the permissions a plain open() would give them; a replaced file keeps its own.
mode_t mode_for(const std::filesystem::path& target) {
  struct stat st {};
  if (::stat(target.c_str(), &st) == 0) return st.st_mode & 07777;
  static const mode_t mask = [] {
    const mode_t m = ::umask(022);
    ::umask(m);
    return m;
  }();
  return 0666 & ~mask;
}

bool write_all(int fd, const char* data, std::size_t n, int* err) {
  while (n > 0) {
    const ssize_t w = ::write(fd, data, n);
    if (w < 0) {
      if (errno == EINTR) continue;
      *err = errno;
      return false;
    }
    data += w;
    n -= static_cast<std::size_t>(w);
  }
  return true;
}

// A file this large is written with its data made durable while it is written, and a replaced
// one this large is freed off the caller's path (below that, neither is worth a thread).
constexpr std::uint64_t kLargeFile = std::uint64_t{8} << 20;

// Makes a large temporary's data durable while it is still being written. On this machine's
// virtual disk an fsync costs in proportion to the bytes written since the last one (the host
// writes them out then), whatever writeback was started before: 40-50 ms for 94 MB. So a
// thread calls fdatasync each time another block has been queued, and commit()'s fsync is left
// with the last block. The first error is kept: the kernel reports a writeback error to a
// descriptor once, so the final fsync alone could miss it.
class BackgroundSync {
 public:
  explicit BackgroundSync(int fd) : fd_(fd), thread_([this] { run(); }) {}
  ~BackgroundSync() { stop(); }
  BackgroundSync(const BackgroundSync&) = delete;
  BackgroundSync& operator=(const BackgroundSync&) = delete;

  // More data has been queued for writeback.
  void poke() {
    {
      const std::lock_guard lock(m_);
      pending_ = true;
    }
    cv_.notify_one();
  }
  // Waits for the thread; the first error of its fdatasync calls, 0 if none.
  int stop() {
    {
      const std::lock_guard lock(m_);
      stop_ = true;
    }
    cv_.notify_one();
    if (thread_.joinable()) thread_.join();
    return error_;
  }

 private:
  void run() {
    std::unique_lock lock(m_);
    for (;;) {
      cv_.wait(lock, [this] { return pending_ || stop_; });
      if (stop_) return;
      pending_ = false;
      lock.unlock();
      const int err = ::fdatasync(fd_) == 0 ? 0 : errno;
      lock.lock();
      if (err != 0 && error_ == 0) error_ = err;
    }
  }
  int fd_;
  std::mutex m_;
  std::condition_variable cv_;
  bool pending_ = false, stop_ = false;
  int error_ = 0;
  std::thread thread_;  // last: started once the members it reads exist
};

// An O_PATH descriptor of `target` when it is a large regular file that the rename will unlink
// (its only name), else -1. Holding it keeps the rename from freeing the old file's blocks and
// cached pages (60-70 ms for 94 MB on this machine); release_in_background() frees them later.
// Nothing can be left behind: the kernel frees an unlinked file when its last descriptor
// closes, at the latest when the process ends, however it ends.
int hold_replaced_file(const std::filesystem::path& target) {
  struct stat st {};
  if (::lstat(target.c_str(), &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1) return -1;
  if (static_cast<std::uint64_t>(st.st_size) < kLargeFile) return -1;
#ifdef O_PATH
  return ::open(target.c_str(), O_PATH | O_NOFOLLOW | O_CLOEXEC);
#else
  return -1;  // the rename frees it, as before
#endif
}

// Closes `fd` on a thread of its own, so that freeing the replaced file overlaps whatever the
// caller does next (the rest of the command, its teardown). The thread touches nothing but the
// descriptor, so it may outlive main(); the process's exit waits for a close in progress (so a
// short command's wall time, as its parent sees it, still includes the free).
void release_in_background(int fd) noexcept {
  if (fd < 0) return;
  try {
    std::thread([fd] { ::close(fd); }).detach();
  } catch (const std::system_error&) {
    ::close(fd);
  }
}

}  // namespace

void refuse_same_file(const std::filesystem::path& input, const std::filesystem::path& output) {
  std::error_code ec;
  if (!std::filesystem::exists(output, ec) || !std::filesystem::exists(input, ec)) return;
  if (std::filesystem::equivalent(input, output, ec) && !ec) {
    throw SameFileError("output " + output.string() + " is the same file as the input " + input.string() +
                        "; refusing to overwrite the input (choose another output path)");
  }
}

void protect_input(const std::filesystem::path& input) {
  FileId id{};
  if (!file_id(input, &id)) return;
  const std::lock_guard lock(protected_mutex());
  auto& ids = protected_files();
  if (std::find(ids.begin(), ids.end(), id) == ids.end()) ids.push_back(id);
}

// Past this many bytes a temporary's write() calls move to a thread of their own (below, the
// thread would cost more than the copies it overlaps).
constexpr std::uint64_t kThreadedAfter = std::uint64_t{1} << 20;

// An output buffer over the temporary's descriptor; the first error is kept for commit().
// A small file is written by the caller's own write() calls from a 64 KB array. Once a regular
// temporary passes kThreadedAfter, the caller fills blocks of a small ring instead and a writer
// thread writes them in order: copying into the page cache and starting the writeback (about
// 0.06 s for a 94 MB report on this machine) then overlap the formatting of the next blocks.
struct AtomicFile::Buffer : std::streambuf {
  explicit Buffer(int file) : fd(file) { setp(data, data + sizeof data); }
  ~Buffer() override { stop_writer(/*abandon_queued=*/true); }
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  int fd;
  int error = 0;  // the first write error; the writer thread's once it has stopped
  char data[1 << 16];
  std::uint64_t written = 0, queued = 0;  // bytes written; bytes already handed to writeback
  bool durable_while_writing = false;     // a regular temporary, not a device written in place
  std::unique_ptr<BackgroundSync> syncer;  // started with the first full block

  // The writer thread's ring: kBlocks blocks of kBlock bytes, reused (no fresh pages per block).
  static constexpr std::size_t kBlocks = 4, kBlock = std::size_t{256} << 10;
  std::unique_ptr<char[]> ring;
  std::size_t filling = 0;                 // the block the caller fills (its put area)
  std::size_t sizes[kBlocks] = {};         // bytes of each filled block
  std::size_t head = 0, count = 0;         // the filled blocks waiting: head, head+1, ... (mod kBlocks)
  bool writing = false, stopping = false, abandon = false;
  std::atomic<int> writer_error{0};        // for the caller's checks while the thread runs
  std::mutex m;
  std::condition_variable has_block, has_room;
  std::thread writer;

  bool threaded() const { return writer.joinable(); }

  // Waits for the background fdatasync calls; the first error of theirs (0 if none).
  int stop_sync() { return syncer ? syncer->stop() : 0; }

  bool drain() {
    if (threaded()) return hand_over(/*wait_for_room=*/true);
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    setp(data, data + sizeof data);
    if (error != 0) return false;
    if (!write_all_counted(data, n)) return false;
    if (written >= kThreadedAfter && durable_while_writing) start_writer();
    return true;
  }
  bool write_all_counted(const char* s, std::size_t n) {
    if (!write_all(fd, s, n, &error)) return false;
    written += n;
    start_writeback();
    return true;
  }

  // Starts the writer thread and makes its first block the put area; without a thread (or the
  // memory for its ring) the caller keeps writing itself. Nothing may escape (see below).
  void start_writer() noexcept {
    try {
      ring = std::make_unique_for_overwrite<char[]>(kBlocks * kBlock);
      writer = std::thread([this] { write_blocks(); });
    } catch (...) {
      ring.reset();
      return;
    }
    filling = 0;
    setp(ring.get(), ring.get() + kBlock);
  }
  // Queues the filled part of the put area and makes the next free block the put area, waiting
  // for one if `wait_for_room`. False once the thread has met an error.
  bool hand_over(bool wait_for_room) {
    const std::size_t n = static_cast<std::size_t>(pptr() - pbase());
    std::unique_lock lock(m);
    if (n > 0) {
      sizes[filling] = n;
      ++count;
      has_block.notify_one();
      filling = (filling + 1) % kBlocks;
    }
    if (wait_for_room) has_room.wait(lock, [this] { return count < kBlocks; });
    setp(ring.get() + filling * kBlock, ring.get() + (filling + 1) * kBlock);
    return writer_error.load(std::memory_order_relaxed) == 0;
  }
  // Waits until every queued block is written.
  void wait_written() {
    std::unique_lock lock(m);
    has_room.wait(lock, [this] { return count == 0 && !writing; });
  }
  // The thread: writes the queued blocks in order; after an error it writes nothing more (the
  // caller learns of it at its next block, commit() from `error`).
  void write_blocks() {
    std::unique_lock lock(m);
    for (;;) {
      has_block.wait(lock, [this] { return count > 0 || stopping; });
      if (count == 0 || abandon) return;
      const std::size_t b = head;
      writing = true;
      lock.unlock();
      if (error == 0 && !write_all_counted(ring.get() + b * kBlock, sizes[b])) {
        writer_error.store(error, std::memory_order_relaxed);
      }
      lock.lock();
      writing = false;
      head = (head + 1) % kBlocks;
      --count;
      has_room.notify_one();
    }
  }
  // Ends the thread: after writing every queued block, or at once when `abandon` (the temporary
  // is being discarded). The caller writes itself again afterwards.
  void stop_writer(bool abandon_queued) noexcept {
    if (!threaded()) return;
    {
      const std::lock_guard lock(m);
      stopping = true;
      abandon = abandon_queued;
    }
    has_block.notify_one();
    writer.join();
    setp(data, data + sizeof data);
  }

  // Starts the disk writes of each full block as soon as it is written, so that commit()'s
  // fsync of a large file waits for the last block only instead of the whole file (writing
  // and formatting overlap). Only a hint: durability still comes from the fsync.
  void start_writeback() {
    if (written - queued < kLargeFile) return;
    const std::uint64_t end = written - written % kLargeFile;
#ifdef __linux__
    ::sync_file_range(fd, static_cast<off_t>(queued), static_cast<off_t>(end - queued), SYNC_FILE_RANGE_WRITE);
#endif
    queued = end;
    if (!durable_while_writing) return;
    if (!syncer) {
      // No thread (or no memory for one): commit()'s fsync does it all. Nothing may escape
      // here: the stream would swallow it, set badbit and drop every later write.
      try {
        syncer = std::make_unique<BackgroundSync>(fd);
      } catch (...) {
        durable_while_writing = false;
        return;
      }
    }
    syncer->poke();
  }
  int overflow(int c) override {
    if (!drain()) return traits_type::eof();
    if (c != traits_type::eof()) {
      *pptr() = static_cast<char>(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  // A flush: every byte so far is in the file when it returns.
  int sync() override {
    if (!threaded()) return drain() ? 0 : -1;
    const bool ok = hand_over(/*wait_for_room=*/false);
    wait_written();
    return ok && writer_error.load(std::memory_order_relaxed) == 0 ? 0 : -1;
  }
  std::streamsize xsputn(const char* s, std::streamsize n) override {
    // Threaded, a large piece is copied into the blocks (the base class fills the put area and
    // calls overflow() for each full block).
    if (threaded() || n < static_cast<std::streamsize>(sizeof data)) return std::streambuf::xsputn(s, n);
    if (!drain()) return 0;
    if (threaded()) return std::streambuf::xsputn(s, n);
    if (!write_all_counted(s, static_cast<std::size_t>(n))) return 0;
    if (written >= kThreadedAfter && durable_while_writing) start_writer();
    return n;
  }
};

AtomicFile::AtomicFile(std::filesystem::path target) : target_(std::move(target)) {
  std::error_code ec;
  if (std::filesystem::is_symlink(target_, ec)) {
    const auto resolved = std::filesystem::canonical(target_, ec);
    if (!ec) target_ = resolved;
  }
  FileId id{};
  if (file_id(target_, &id)) {
    const std::lock_guard lock(protected_mutex());
    const auto& ids = protected_files();
    if (std::find(ids.begin(), ids.end(), id) != ids.end()) {
      throw SameFileError(
          "output " + target_.string() +
          " is the same file as an input; refusing to overwrite the input (choose another output path)");
    }
  }
  struct stat st {};
  if (::stat(target_.c_str(), &st) == 0 && !S_ISREG(st.st_mode) && !S_ISDIR(st.st_mode)) {
    // /dev/stdout, a FIFO, a terminal: there is nothing to replace, so it is written directly.
    fd_ = ::open(target_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
    direct_ = true;
    buffer_ = std::make_unique<Buffer>(fd_);
    stream_ = std::make_unique<std::ostream>(buffer_.get());
    return;
  }
  const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
  std::string name = ".";
  name += target_.filename().string();
  name += ".tmp-XXXXXX";
  std::string pattern = (folder / name).string();
  fd_ = ::mkstemp(pattern.data());
  if (fd_ < 0) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(errno));
  temp_ = pattern;
  register_temp(temp_.c_str());
  ::fchmod(fd_, mode_for(target_));
  buffer_ = std::make_unique<Buffer>(fd_);
  buffer_->durable_while_writing = true;
  stream_ = std::make_unique<std::ostream>(buffer_.get());
}

AtomicFile::~AtomicFile() {
  if (!committed_) discard();
}

std::ostream& AtomicFile::stream() { return *stream_; }

void AtomicFile::discard() noexcept {
  if (buffer_) {  // their threads use the descriptor
    buffer_->stop_writer(/*abandon_queued=*/true);
    buffer_->stop_sync();
  }
  if (fd_ >= 0) ::close(fd_);
  fd_ = -1;
  if (!temp_.empty()) {
    ::unlink(temp_.c_str());
    unregister_temp(temp_.c_str());
  }
}

void AtomicFile::commit() {
  stream_->flush();
  // The flush handed the writer thread everything (a bad stream's flush does nothing; what it
  // held back is never committed, below); the thread writes what is queued and ends.
  buffer_->stop_writer(/*abandon_queued=*/false);
  int err = buffer_->error;
  // A stream left bad (an exception inside a writer, which the stream swallowed) dropped
  // text without an errno: its file must not replace the target.
  if (err == 0 && stream_->bad()) err = EIO;
  if (direct_) {
    const int fd = std::exchange(fd_, -1);
    if (::close(fd) != 0 && err == 0) err = errno;
    committed_ = true;
    if (err != 0) throw std::runtime_error("cannot write " + target_.string() + ": " + reason(err));
    return;
  }
  if (const int sync_err = buffer_->stop_sync(); err == 0) err = sync_err;
  if (err == 0 && ::fsync(fd_) != 0) err = errno;
  const int fd = std::exchange(fd_, -1);
  if (::close(fd) != 0 && err == 0) err = errno;
  const int replaced = err == 0 ? hold_replaced_file(target_) : -1;
  if (err == 0 && std::rename(temp_.c_str(), target_.c_str()) != 0) err = errno;
  if (err != 0) {
    if (replaced >= 0) ::close(replaced);
    discard();
    throw std::runtime_error("cannot write " + target_.string() + ": " + reason(err));
  }
  unregister_temp(temp_.c_str());
  committed_ = true;
  // Make the rename itself durable; a failure here leaves a complete file, so it is not an error.
  const std::filesystem::path folder = target_.has_parent_path() ? target_.parent_path() : ".";
  const int dir = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir >= 0) {
    ::fsync(dir);
    ::close(dir);
  }
  // After the folder's fsync, so that freeing the old file is no part of that journal commit.
  release_in_background(replaced);
}

void make_output_folder(const std::filesystem::path& dir) {
  std::error_code ec;
  if (std::filesystem::is_directory(dir, ec)) return;
  if (std::filesystem::exists(dir, ec)) {
    throw std::runtime_error("cannot write into " + dir.string() + ": it exists and is not a folder");
  }
  std::filesystem::create_directories(dir, ec);
  if (ec) throw std::runtime_error("cannot create the folder " + dir.string() + ": " + ec.message());
}

void write_file_atomically(const std::filesystem::path& target, std::string_view bytes) {
  AtomicFile file(target);
  file.write(bytes);
  file.commit();
}

void copy_file_atomically(const std::filesystem::path& source, const std::filesystem::path& target) {
  std::ifstream in(source, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + source.string() + ": " + std::strerror(errno));
  AtomicFile file(target);
  char buffer[1 << 16];
  while (in.read(buffer, sizeof buffer) || in.gcount() > 0) {
    file.write(std::string_view(buffer, static_cast<std::size_t>(in.gcount())));
  }
  if (in.bad()) throw std::runtime_error("read error in " + source.string());
  file.commit();
}

}  // namespace hexproof::io
