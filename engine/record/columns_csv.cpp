#include "record/columns_csv.h"

#include <fmt/format.h>

#include <iterator>

#include "common/atomic_file.h"

namespace blaberus::record {

void write_columns_csv(const std::filesystem::path& path, const std::vector<std::string>& header,
                       const std::vector<const std::vector<double>*>& columns) {
  AtomicOutput out(path);
  auto& os = out.stream();
  for (std::size_t i = 0; i < header.size(); ++i) os << (i ? "," : "") << header[i];
  os << "\n";
  const std::size_t n = columns.empty() ? 0 : columns[0]->size();
  std::string line;
  for (std::size_t r = 0; r < n; ++r) {
    line.clear();
    for (std::size_t c = 0; c < columns.size(); ++c) fmt::format_to(std::back_inserter(line), "{}{}", c ? "," : "", (*columns[c])[r]);
    line += "\n";
    os << line;
  }
  out.commit();
}

}  // namespace blaberus::record
