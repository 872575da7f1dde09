// Writing a file so that it is never seen half-written, and never over one of the inputs.
//
// AtomicFile writes into a temporary file in the target's own folder (same file system, so the
// final rename is atomic), flushes it to disk, and renames it over the target only in commit().
// Past 1 MB its write() calls are made by a thread of its own from a ring of blocks the caller
// fills, so that copying into the page cache overlaps the caller's next blocks (a write error
// there makes the stream bad and commit() report it). A large file (8 MB and more) is made
// durable while it is written (another thread of the AtomicFile's own calls fdatasync after
// each 8 MB), so that commit()'s fsync waits for the last block only; a large file it replaces
// is freed by a short-lived thread after the rename (see commit()).
// A writer that throws or is destroyed before commit() removes the temporary; the old target,
// if any, is untouched. When the target is a symbolic link, the file it points to is replaced
// and the link kept. A target that exists and is not a regular file (/dev/stdout, a FIFO) is
// written directly: there is no file to replace.
//
// Inputs a command reads are registered with protect_input(); opening an AtomicFile over a
// protected file (same device and inode: hard links, symbolic links and other spellings of the
// path included) throws SameFileError. The commands also call refuse_same_file() up front, so
// that such a command line is refused before anything is read or written.
#pragma once

#include <filesystem>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>

namespace hexproof::io {

// An output that is the same file as an input. The command line maps it to exit code 2.
class SameFileError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws SameFileError naming both paths when `output` exists and is the same file as `input`
// (std::filesystem::equivalent: same device and inode, after following symbolic links). Does
// nothing when either does not exist.
void refuse_same_file(const std::filesystem::path& input, const std::filesystem::path& output);

// Remembers `input` (by device and inode, if it exists) as a file no AtomicFile may replace,
// for the rest of the process. Thread-safe.
void protect_input(const std::filesystem::path& input);

class AtomicFile {
 public:
  // Creates the temporary next to `target`. Throws SameFileError when `target` is a protected
  // input, std::runtime_error (naming the target and the system's reason) when the temporary
  // cannot be created.
  explicit AtomicFile(std::filesystem::path target);
  ~AtomicFile();  // removes the temporary unless committed
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  // Buffered stream into the temporary; errors are reported by commit(). A flush returns once
  // every byte so far has been written to the temporary (not yet made durable).
  std::ostream& stream();
  void write(std::string_view bytes) { stream().write(bytes.data(), static_cast<std::streamsize>(bytes.size())); }

  // The temporary's path, for a tool that writes the file itself (its output is then committed).
  const std::filesystem::path& temp_path() const { return temp_; }
  const std::filesystem::path& target() const { return target_; }

  // Flushes, fsyncs and closes the temporary, then renames it over the target and fsyncs the
  // folder; the new file is durable under its name when commit() returns. Throws
  // std::runtime_error naming the target and the reason (the temporary is removed, the target
  // untouched), also when the stream was left bad. A replaced file of 8 MB or more is held open
  // across the rename and closed on a detached thread, so that freeing its blocks overlaps the
  // caller's next steps (the process's exit waits for it, so a free still running then is part
  // of the command's time); it has no name left from the rename on, so nothing is left behind.
  void commit();

 private:
  struct Buffer;
  std::filesystem::path target_, temp_;
  int fd_ = -1;
  std::unique_ptr<Buffer> buffer_;
  std::unique_ptr<std::ostream> stream_;
  bool committed_ = false;
  bool direct_ = false;  // the target is a device or FIFO: written in place, nothing renamed
  void discard() noexcept;
};

// Creates `dir` and its parents if needed. Throws std::runtime_error naming the folder and the
// reason (e.g. "exists and is not a folder") instead of the library's raw exception text.
void make_output_folder(const std::filesystem::path& dir);

// The whole of `bytes` into `target` through an AtomicFile.
void write_file_atomically(const std::filesystem::path& target, std::string_view bytes);

// A copy of the file `source` into `target` through an AtomicFile: `target` is the old file or
// the whole copy, never part of one. Throws std::runtime_error naming the file that failed.
void copy_file_atomically(const std::filesystem::path& source, const std::filesystem::path& target);

}  // namespace hexproof::io
