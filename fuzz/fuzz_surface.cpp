// libFuzzer harness for the surface readers (generators/polygon_soup_reader.h): the input is
// read as OFF, as OBJ and as STL in turn. A ParseError is the only way to refuse it; a soup
// that is read must hold only range-checked corners, at least 3 to a polygon, none repeated.
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "generators/polygon_soup_reader.h"
#include "reference/mesh/errors.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using hexproof::generators::SoupFormat;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  for (SoupFormat format : {SoupFormat::kOff, SoupFormat::kObj, SoupFormat::kStl}) {
    try {
      const auto soup = hexproof::generators::read_polygon_soup(bytes, "fuzz", format);
      for (std::size_t p = 0; p < soup.polygon_count(); ++p) {
        if (soup.size_of(p) < 3) std::abort();
        for (std::size_t k = soup.polygon_start[p]; k < soup.polygon_start[p + 1]; ++k) {
          if (soup.corners[k] >= soup.point_count()) std::abort();
          for (std::size_t j = soup.polygon_start[p]; j < k; ++j) {
            if (soup.corners[j] == soup.corners[k]) std::abort();
          }
        }
      }
    } catch (const hexproof::ParseError&) {
    }
  }
  return 0;
}
