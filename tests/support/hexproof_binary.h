// Where the hexproof binary under test is. The path is compiled into one source file only
// (hexproof_binary.cpp), so that the tests themselves compile to the same objects in every
// checkout and build tree, and ccache can reuse them.
#pragma once

#include <string>

namespace hexproof::testing {

const std::string& hexproof_binary();

}  // namespace hexproof::testing
