// px4_import_report: the text of import_report.txt for a PX4 import — what the log held (topics,
// instances, message counts and rates, used or not), what became of its parameters (mapped sets,
// unmapped values), the imported events, the warnings, the reader's findings and the log's own
// messages (L/C strings). For a log analyst deciding how far to trust the imported flight.
// Host only.
#pragma once
#include <string>

#include "host_tools/importers/imported_flight.hpp"
#include "host_tools/importers/ulog_reader.hpp"

namespace rvp::importers {

std::string px4_import_report(const UlogFile& log, const ImportedFlight& f);

}  // namespace rvp::importers
