#pragma once
// Atomic output folders: everything is written into a temporary sibling folder which is renamed
// to the final path only by commit(). A failed run (exception, early return) leaves nothing.
// An existing final path is an error unless `force` is set, in which case it is replaced.
// Missing parent folders are created, and removed again when nothing is committed.
#include <filesystem>
#include <string>

namespace t3d::io {

class OutputDir {
 public:
  OutputDir(const std::filesystem::path& final_path, bool force);
  ~OutputDir();  // removes the temporary folder unless committed
  OutputDir(const OutputDir&) = delete;
  OutputDir& operator=(const OutputDir&) = delete;

  // Where to write now (the temporary folder).
  const std::filesystem::path& path() const { return tmp_; }
  std::filesystem::path operator/(const std::string& rel) const { return tmp_ / rel; }
  const std::filesystem::path& final_path() const { return final_; }
  void commit();

 private:
  std::filesystem::path final_, tmp_, created_;  // created_: parent folders made for it
  bool force_, committed_ = false;
};

// Same for a single file: write to path() then commit() renames onto the final name.
class OutputFile {
 public:
  OutputFile(const std::filesystem::path& final_path, bool force);
  ~OutputFile();
  const std::filesystem::path& path() const { return tmp_; }
  void commit();

 private:
  std::filesystem::path final_, tmp_, created_;
  bool force_, committed_ = false;
};

}  // namespace t3d::io
