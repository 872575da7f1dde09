#include "cli/svg_to_png.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>  // environ (glibc declares it under _GNU_SOURCE, which g++ sets)

#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "reference/io/atomic_file.h"

namespace hexproof::cli {
namespace {

std::filesystem::path find_on_path(const std::string& program) {
  const char* path = std::getenv("PATH");
  if (path == nullptr) return {};
  std::stringstream dirs(path);
  std::string d;
  while (std::getline(dirs, d, ':')) {
    if (d.empty()) continue;
    std::filesystem::path candidate = std::filesystem::path(d) / program;
    std::error_code ec;
    if (std::filesystem::is_regular_file(candidate, ec)) return candidate;
  }
  return {};
}

}  // namespace

int svgs_to_png(const std::filesystem::path& dir, const std::vector<std::string>& svg_names) {
  const std::filesystem::path tool = find_on_path("rsvg-convert");
  if (tool.empty()) return -1;
  int converted = 0;
  for (const std::string& name : svg_names) {
    const std::string in = (dir / name).string();
    // rsvg-convert writes the temporary; it replaces the old PNG only once complete.
    io::AtomicFile png(dir / std::filesystem::path(name).replace_extension(".png"));
    const std::string out = png.temp_path().string();
    std::string tool_s = tool.string(), flag = "-o";
    char* argv[] = {tool_s.data(), flag.data(), const_cast<char*>(out.c_str()), const_cast<char*>(in.c_str()), nullptr};
    pid_t pid = 0;
    int status = 0;
    // No shell: file names are passed as they are.
    if (posix_spawn(&pid, tool_s.c_str(), nullptr, nullptr, argv, environ) != 0 || waitpid(pid, &status, 0) < 0 ||
        !WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      std::fprintf(stderr, "hexproof: warning: rsvg-convert could not convert %s\n", in.c_str());
      continue;
    }
    png.commit();
    ++converted;
  }
  return converted;
}

}  // namespace hexproof::cli
