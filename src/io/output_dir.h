#pragma once
// Atomic output folders: everything is written into a temporary sibling folder which is renamed
// to the final path only by commit(). A failed run (exception, early return) leaves nothing.
// An existing final path is an error unless `force` is set, in which case it is replaced.
// Missing parent folders are created, and removed again when nothing is committed.
#include <filesystem>
#include <string>

namespace t3d::io {

// Inputs are never modified: open_sequence() records every path it reads, and once the tool has
// called enable_input_protection() (tools/main.cpp, for the whole process) an output folder or
// file that is such a path, lies inside one or holds one is refused (UsageError) before anything
// is written. Off by default, so that library users and tests keep their own layout. The trailing
// "/" or "/." of an output path is ignored either way.
void enable_input_protection();
void protect_input(const std::filesystem::path& input);
// UsageError when `output` overlaps a recorded input, or exists and `force` is not set. OutputDir
// and OutputFile call it; commands that write their results only at the end call it first too
// (after opening their inputs), so that the refusal comes before the work, not after it.
void check_output_path(const std::filesystem::path& output, bool force);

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
