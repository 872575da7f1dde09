// Work over ids 0..n-1 cut into chunks of a fixed size, run in parallel and joined in chunk
// order: the chunks depend only on n and the chunk size, never on the thread count or the
// scheduling, so the joined result is the same bytes with one thread or many.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <tbb/parallel_for.h>

#include "reference/common/csr.h"

namespace hexproof::detail {

// make(begin, end) -> Part for each chunk [begin, end) of 0..n-1, in parallel; the parts in
// chunk order.
template <class Part, class Make>
std::vector<Part> parallel_chunks(std::size_t n, std::size_t chunk, Make make) {
  chunk = std::max<std::size_t>(chunk, 1);
  std::vector<Part> parts((n + chunk - 1) / chunk);
  tbb::parallel_for(std::size_t{0}, parts.size(),
                    [&](std::size_t k) { parts[k] = make(k * chunk, std::min(n, (k + 1) * chunk)); });
  return parts;
}

// The rows of `part` appended after the rows of `into`.
template <class T>
void append_rows(Csr<T>& into, const Csr<T>& part) {
  const auto base = static_cast<std::uint32_t>(into.items.size());
  into.items.insert(into.items.end(), part.items.begin(), part.items.end());
  for (std::size_t r = 1; r < part.offsets.size(); ++r) into.offsets.push_back(base + part.offsets[r]);
}

// The rows of rows_of(part) for each part, one after another in part order, into one CSR sized
// once (rows_of defaults to the part itself).
template <class Part, class RowsOf>
auto join_rows(const std::vector<Part>& parts, RowsOf rows_of) {
  std::remove_cvref_t<decltype(rows_of(parts.front()))> out;
  std::size_t rows = 0, items = 0;
  for (const Part& p : parts) {
    rows += rows_of(p).size();
    items += rows_of(p).total();
  }
  out.offsets.reserve(rows + 1);
  out.items.reserve(items);
  for (const Part& p : parts) append_rows(out, rows_of(p));
  return out;
}
template <class T>
Csr<T> join_rows(const std::vector<Csr<T>>& parts) {
  return join_rows(parts, [](const Csr<T>& p) -> const Csr<T>& { return p; });
}

// Rows 0..rows-1 of sorted distinct values: gather(row, items) appends the row's values (in
// any order, repeats allowed) to `items`, which holds the earlier rows of its chunk. Chunks of
// `chunk` rows run in parallel and are joined in row order.
template <class Gather>
Csr<std::uint32_t> parallel_unique_rows(std::size_t rows, std::size_t chunk, Gather gather) {
  const auto parts = parallel_chunks<Csr<std::uint32_t>>(rows, chunk, [&](std::size_t begin, std::size_t end) {
    Csr<std::uint32_t> part;
    for (std::size_t r = begin; r < end; ++r) {
      const std::size_t first = part.items.size();
      gather(r, part.items);
      const auto row = part.items.begin() + static_cast<std::ptrdiff_t>(first);
      std::sort(row, part.items.end());
      part.items.erase(std::unique(row, part.items.end()), part.items.end());
      part.close_row();
    }
    return part;
  });
  return join_rows(parts);
}

}  // namespace hexproof::detail
