// CSV as RFC 4180 says: fields separated by commas, records by line breaks; a field holding a comma, a
// quote or a line break is quoted, with inner quotes doubled. What Python's csv module and pandas read.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace htamp::harness {

// The field as written: as is, or quoted when it must be.
std::string csv_field(const std::string& value);
// One record and its line break.
std::string csv_record(const std::vector<std::string>& fields);

struct CsvRecord {
  std::vector<std::string> fields;
  int line = 0;                 // 1-based line where the record starts
};

struct CsvText {
  std::vector<CsvRecord> records;  // complete records, empty lines skipped
  size_t complete_bytes = 0;       // where the last complete record (and its line break) ends
  bool torn = false;               // text after it: a record cut short by a crash while it was written
};

// Never throws: an unterminated quote or a missing final line break is a torn last record.
CsvText parse_csv(const std::string& text);

}  // namespace htamp::harness
