// The exception a command ended with -> its exit code and the line printed to stderr. One
// mapping for every command (errors.h lists the types), kept apart from main() so that a unit
// test can check each case without a mesh that provokes it.
#pragma once

#include <exception>
#include <new>
#include <stdexcept>
#include <string>

#include "cli/exit_codes.h"
#include "reference/mesh/errors.h"

namespace hexproof::cli {

struct ErrorExit {
  int code = kExitUnreadable;
  std::string message;  // one line, "hexproof: ..." without its newline
};

// What main() prints after an internal error, so that the user knows whom to tell.
inline constexpr const char* kBugReportRequest =
    "this is a bug in hexproof, not a problem of the input: please report it with the command line and "
    "the input files";

// `error` is the exception that ended the command; `out_of_memory` is the message for
// std::bad_alloc (it names the inputs and the --max-memory limit, which only main() knows).
inline ErrorExit error_exit(const std::exception_ptr& error, const std::string& out_of_memory) {
  try {
    std::rethrow_exception(error);
  } catch (const ParseError& e) {
    return {kExitUnreadable, std::string("hexproof: error: ") + e.what()};
  } catch (const InvalidMeshError& e) {
    return {kExitInvalid, std::string("hexproof: invalid mesh: ") + e.what()};
  } catch (const std::bad_alloc&) {
    return {kExitUnreadable, "hexproof: error: " + out_of_memory};
  } catch (const InternalError& e) {
    return {kExitInternal, std::string("hexproof: internal error: ") + e.what() + "; " + kBugReportRequest};
  } catch (const std::invalid_argument& e) {  // UsageError and the standard library's own
    return {kExitUnreadable, std::string("hexproof: error: ") + e.what()};
  } catch (const std::out_of_range& e) {  // std::stoul and friends on a user's text
    return {kExitUnreadable, std::string("hexproof: error: ") + e.what()};
  } catch (const std::length_error& e) {  // a size from the input beyond what a container holds
    return {kExitUnreadable, std::string("hexproof: error: ") + e.what()};
  } catch (const std::logic_error& e) {  // any other broken precondition is hexproof's
    return {kExitInternal, std::string("hexproof: internal error: ") + e.what() + "; " + kBugReportRequest};
  } catch (const std::exception& e) {
    return {kExitUnreadable, std::string("hexproof: error: ") + e.what()};
  } catch (...) {
    return {kExitInternal, std::string("hexproof: internal error: an exception of unknown type; ") + kBugReportRequest};
  }
}

}  // namespace hexproof::cli
