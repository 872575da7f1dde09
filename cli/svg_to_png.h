// PNG copies of the SVG pictures, made with rsvg-convert (Debian librsvg2-bin) when it is
// installed; without it the SVGs stand alone.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace hexproof::cli {

// Converts dir/NAME.svg to dir/NAME.png for each name; returns how many were converted, or -1
// when rsvg-convert is not on PATH. A failed conversion is reported on stderr.
int svgs_to_png(const std::filesystem::path& dir, const std::vector<std::string>& svg_names);

}  // namespace hexproof::cli
