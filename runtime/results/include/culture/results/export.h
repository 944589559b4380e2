#pragma once
// Plain-text views of a results store: CSV for pandas / R, and the small tables `culture report`
// hands to its plotting scripts.

#include "culture/results/store.h"

#include <filesystem>
#include <string>
#include <vector>

namespace culture::results {

// Writes `table` (all its columns, ordered by key) as CSV with a header line, in the columns'
// meanings: names for indices into a list (strategy names), SI values for fixed-point columns
// (header "x (m)"), hexadecimal for hashes, labels for special values ("unlimited"). `out` "-"
// is standard output. Throws StoreError if the table does not exist or the file cannot be
// written completely (nothing is written then).
void export_csv(const Store& store, const std::string& table, const std::filesystem::path& out);
// The CSV text of `table` (export_csv).
std::string table_csv(const Store& store, const std::string& table);

// The CSV text of a header and rows of already formatted cells (write_csv's).
std::string csv_text(const std::vector<std::string>& header,
                     const std::vector<std::vector<std::string>>& rows);
// A CSV file from a header and rows of already formatted cells. Throws StoreError on failure
// (a full disk included: the stream is checked after the close).
void write_csv(const std::filesystem::path& out, const std::vector<std::string>& header,
               const std::vector<std::vector<std::string>>& rows);

// Writes text to a file, completely or not at all (StoreError).
void write_text(const std::filesystem::path& out, const std::string& text);

} // namespace culture::results
