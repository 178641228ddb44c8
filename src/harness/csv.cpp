#include "harness/csv.h"

namespace htamp::harness {

std::string csv_field(const std::string& value) {
  if (value.find_first_of(",\"\r\n") == std::string::npos) return value;
  std::string out = "\"";
  for (char ch : value) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::string csv_record(const std::vector<std::string>& fields) {
  std::string out;
  for (size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    out += csv_field(fields[i]);
  }
  return out + "\n";
}

CsvText parse_csv(const std::string& text) {
  CsvText out;
  CsvRecord cur;
  std::string field;
  bool in_quotes = false, any = false;
  int line = 1;
  cur.line = 1;
  for (size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_quotes) {
      if (ch == '"' && i + 1 < text.size() && text[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (ch == '"') {
        in_quotes = false;
      } else {
        if (ch == '\n') ++line;
        field += ch;
      }
      continue;
    }
    if (ch == '"') {
      in_quotes = any = true;
    } else if (ch == ',') {
      cur.fields.push_back(field);
      field.clear();
      any = true;
    } else if (ch == '\n' || ch == '\r') {
      if (ch == '\r' && i + 1 < text.size() && text[i + 1] == '\n') ++i;
      if (any || !field.empty()) {
        cur.fields.push_back(field);
        out.records.push_back(std::move(cur));
      }
      cur = CsvRecord{};
      field.clear();
      any = false;
      ++line;
      cur.line = line;
      out.complete_bytes = i + 1;
    } else {
      field += ch;
      any = true;
    }
  }
  out.torn = out.complete_bytes < text.size();
  return out;
}

}  // namespace htamp::harness
