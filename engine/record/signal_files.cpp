#include "record/signal_files.h"

#include <stdexcept>

#include "record/csv_writer.h"
#include "record/hdf5_writer.h"

namespace blaberus::record {

WriterThread& attach_signal_files(SignalRegistry& registry, const std::filesystem::path& dir, const SignalFiles& files) {
  std::vector<std::unique_ptr<RowWriter>> sinks;
  if (files.csv) sinks.push_back(std::make_unique<CsvWriter>(dir / "signals.csv"));
  if (files.hdf5) sinks.push_back(std::make_unique<Hdf5Writer>(dir / "signals.h5"));
  if (sinks.empty()) throw std::invalid_argument("attach_signal_files: no format chosen");
  return registry.attach(std::make_unique<WriterThread>(std::move(sinks), files.queue_rows, files.when_full));
}

}  // namespace blaberus::record
