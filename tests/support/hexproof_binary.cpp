#include "support/hexproof_binary.h"

namespace hexproof::testing {

const std::string& hexproof_binary() {
  static const std::string path = HEXPROOF_BINARY;
  return path;
}

}  // namespace hexproof::testing
