#include "io/table_io.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/errors.h"
#include "io/image_io.h"

namespace fs = std::filesystem;
using nlohmann::json;

namespace t3d::io {

void write_json(const fs::path& path, const json& value, bool force) {
  OutputFile file(path, force);
  {
    std::ofstream out(file.path());
    // nlohmann writes NaN/inf as null already; dump with error handler for odd UTF-8.
    out << value.dump(2, ' ', false, json::error_handler_t::replace) << "\n";
    if (!out) throw std::runtime_error("cannot write " + file.path().string());
  }
  file.commit();
}

json read_json(const fs::path& path) {
  require_file(path);
  try {
    std::ifstream in(path);
    return json::parse(in);
  } catch (const json::exception& e) {
    throw InputError(path.string(), std::string("not valid JSON: ") + e.what());
  }
}

std::string csv_escape(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"') out += '"';
    out += c;
  }
  return out + "\"";
}

CsvWriter::CsvWriter(const fs::path& path, std::vector<std::string> columns, bool force)
    : file_(path, force), columns_(columns.size()) {
  out_.open(file_.path());
  if (!out_) throw std::runtime_error("cannot write " + file_.path().string());
  write_row(columns);
}

void CsvWriter::write_row(const std::vector<std::string>& cells) {
  if (cells.size() != columns_)
    throw std::logic_error("CSV row has " + std::to_string(cells.size()) + " cells, header has " +
                           std::to_string(columns_));
  for (std::size_t i = 0; i < cells.size(); ++i) out_ << (i ? "," : "") << csv_escape(cells[i]);
  out_ << "\n";
}

void CsvWriter::commit() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + file_.path().string());
  file_.commit();
}

CsvWriter::Row& CsvWriter::Row::operator<<(double v) {
  if (std::isnan(v)) {
    cells_.push_back("nan");
  } else if (std::isinf(v)) {
    cells_.push_back(v > 0 ? "inf" : "-inf");
  } else {
    char buf[40];
    std::snprintf(buf, sizeof buf, "%.9g", v);  // round-trips float; enough for results
    cells_.push_back(buf);
  }
  return *this;
}
CsvWriter::Row& CsvWriter::Row::operator<<(long long v) {
  cells_.push_back(std::to_string(v));
  return *this;
}
CsvWriter::Row& CsvWriter::Row::operator<<(const std::string& s) {
  cells_.push_back(s);
  return *this;
}
CsvWriter::Row::~Row() noexcept(false) {
  if (std::uncaught_exceptions() == 0) w_.write_row(cells_);
}

}  // namespace t3d::io
