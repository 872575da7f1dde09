// hexproof: analyse and verify the structure of hexahedral meshes.
#include <charconv>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <optional>
#include <span>
#include <string>

#include <CLI/CLI.hpp>
#include <tbb/global_control.h>

#include "cli/commands.h"
#include "cli/error_exit.h"
#include "cli/exit_codes.h"
#include "cli/huge_page_heap.h"
#include "cli/memory_limit.h"
#include "cli/option_values.h"
#include "cli/output.h"
#include "reference/io/temp_registry.h"

namespace {
using hexproof::cli::kExitUnreadable;

// Worker threads: --threads, else HEXPROOF_THREADS, else every core (0). Results do not depend
// on it; it only bounds the parallel stages. -1 when HEXPROOF_THREADS is not a positive count.
int thread_count(int option) {
  if (option > 0) return option;
  const char* env = std::getenv("HEXPROOF_THREADS");
  if (env == nullptr || *env == '\0') return 0;
  int n = 0;
  const auto r = std::from_chars(env, env + std::strlen(env), n);
  return r.ec == std::errc() && *r.ptr == '\0' && n > 0 ? n : -1;
}

// The options before (or, through fallthrough, after) the command.
struct GlobalOptions {
  int threads = 0;
  std::string max_memory;
};

void add_global_options(CLI::App& app, GlobalOptions& g) {
  app.set_version_flag("--version", "hexproof 0.1.0");
  app.require_subcommand(1);
  app.add_option("--threads", g.threads,
                 "Worker threads, before or after the command (default: all cores, or HEXPROOF_THREADS); the "
                 "output does not depend on it")
      ->check(CLI::Range(1, 4096));
  app.add_option("--max-memory", g.max_memory,
                 "Stop with \"out of memory\" (exit 2, naming the input) rather than allocate more than SIZE "
                 "(bytes, or with K, M, G: 512M, 1.5G); default: no cap but the system's")
      ->type_name("SIZE");
  app.fallthrough();  // `hexproof analyze MESH --threads 2` reaches the options above
}

// Parses the command line; an exit code when the run ends here (help, version, a bad option).
std::optional<int> parse(CLI::App& app, int argc, char** argv) {
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUnreadable;
  }
  return std::nullopt;
}

// Sets the memory cap of --max-memory; false (with the message printed) when it cannot be set.
bool apply_memory_limit(const std::string& max_memory) {
  if (max_memory.empty()) return true;
  const std::optional<std::uint64_t> bytes = hexproof::cli::parse_byte_size(max_memory);
  if (!bytes || *bytes < hexproof::cli::kMinMemoryLimit) {
    std::fprintf(stderr, "hexproof: error: --max-memory %s: give a size of at least 64M (bytes, or with K, M, G)\n",
                 max_memory.c_str());
    return false;
  }
  if (!hexproof::cli::limit_memory(*bytes)) {
    std::fprintf(stderr, "hexproof: error: --max-memory %s: the system refused the limit: %s\n", max_memory.c_str(),
                 std::strerror(errno));
    return false;
  }
  return true;
}

// Runs the parsed command; whatever escapes it becomes a message and an exit code.
int run(std::span<const hexproof::cli::Command> commands, const std::string& max_memory) {
  try {
    for (const auto& c : commands) {
      if (c.app->parsed()) return c.run();
    }
  } catch (...) {
    // What was allocated is released by now, so an out-of-memory message itself has room.
    std::string out_of_memory = "out of memory";
    const std::string inputs = hexproof::cli::command_inputs();
    if (!inputs.empty()) out_of_memory += " while processing " + inputs;
    if (!max_memory.empty()) out_of_memory += " (the --max-memory limit is " + max_memory + ")";
    const hexproof::cli::ErrorExit e = hexproof::cli::error_exit(std::current_exception(), out_of_memory);
    std::fprintf(stderr, "%s\n", e.message.c_str());
    return e.code;
  }
  return kExitUnreadable;
}

}  // namespace

int main(int argc, char** argv) {
  hexproof::cli::restart_with_huge_page_heap(argv);  // before anything else: the process starts again
  hexproof::io::remove_temps_on_signals();  // Ctrl-C or kill mid-write leaves no temporary file
  hexproof::cli::return_large_blocks_when_freed();
  CLI::App app{std::string("hexproof: analyse hexahedral meshes and check them against the constraints every "
                            "valid hex mesh satisfies.\n") +
               hexproof::cli::kExitCodesHelp};
  GlobalOptions global;
  add_global_options(app, global);
  const hexproof::cli::Command commands[] = {
      hexproof::cli::add_analyze_command(app),
      hexproof::cli::add_validate_command(app),
      hexproof::cli::add_convert_command(app),
      hexproof::cli::add_compare_command(app),
      hexproof::cli::add_generate_command(app),
      hexproof::cli::add_constraints_command(app),
      hexproof::cli::add_crosscheck_command(app),
      hexproof::cli::add_fuzz_command(app),
      hexproof::cli::add_explore_command(app),
      hexproof::cli::add_tour_command(app),
      hexproof::cli::add_survey_command(app),
  };
  hexproof::cli::refuse_options_as_values(app);
  if (const std::optional<int> code = parse(app, argc, argv)) return *code;

  const int threads = thread_count(global.threads);
  if (threads < 0) {
    std::fprintf(stderr, "hexproof: error: HEXPROOF_THREADS must be a positive integer\n");
    return kExitUnreadable;
  }
  if (!apply_memory_limit(global.max_memory)) return kExitUnreadable;
  std::optional<tbb::global_control> limit;
  if (threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, static_cast<std::size_t>(threads));
  return run(commands, global.max_memory);
}
