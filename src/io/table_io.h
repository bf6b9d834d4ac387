#pragma once
// JSON and CSV result files, written atomically (OutputFile): nothing appears until complete.
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "io/output_dir.h"

namespace t3d::io {

// Pretty-printed JSON (2-space indent). NaN/inf become null (JSON has no NaN).
void write_json(const std::filesystem::path& path, const nlohmann::json& value, bool force);
// Parses a JSON file; InputError naming the file when missing or invalid.
nlohmann::json read_json(const std::filesystem::path& path);

// CSV with a header row; values are numbers (9 significant digits, NaN as "nan") or strings (quoted
// when they contain a comma, quote or newline). Rows must have as many cells as the header.
class CsvWriter {
 public:
  CsvWriter(const std::filesystem::path& path, std::vector<std::string> columns, bool force);
  class Row {
   public:
    Row& operator<<(double v);
    Row& operator<<(long long v);
    Row& operator<<(int v) { return *this << (long long)v; }
    Row& operator<<(std::size_t v) { return *this << (long long)v; }
    Row& operator<<(const std::string& s);
    Row& operator<<(const char* s) { return *this << std::string(s); }
    Row(const Row&) = delete;
    ~Row() noexcept(false);

   private:
    friend class CsvWriter;
    explicit Row(CsvWriter& w) : w_(w) {}
    CsvWriter& w_;
    std::vector<std::string> cells_;
  };
  Row row() { return Row(*this); }  // cells streamed in, written when the Row ends
  void commit();

 private:
  void write_row(const std::vector<std::string>& cells);
  OutputFile file_;
  std::ofstream out_;
  std::size_t columns_;
};

// CSV cell escaping (exposed for tests).
std::string csv_escape(const std::string& s);

}  // namespace t3d::io
