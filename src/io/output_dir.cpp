#include "io/output_dir.h"

#include <unistd.h>

#include <random>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace t3d::io {

namespace {
fs::path temporary_sibling(const fs::path& final_path) {
  std::random_device rd;
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  return parent / ("." + final_path.filename().string() + ".tmp-" + std::to_string(getpid()) +
                   "-" + std::to_string(rd() % 1000000));
}

// Creates the missing parents of `final_path`; returns the top-most folder created (empty when
// none), which is removed again when the output is abandoned: a failed run leaves nothing.
fs::path check_target(const fs::path& final_path, bool force) {
  if (final_path.empty()) throw UsageError("empty output path");
  if (fs::exists(final_path) && !force)
    throw UsageError(final_path.string() + " already exists (use --force to replace it)");
  const fs::path parent = final_path.parent_path();
  if (parent.empty() || fs::exists(parent)) return {};
  fs::path top = parent;
  while (top.has_parent_path() && top.parent_path() != top && !fs::exists(top.parent_path())) top = top.parent_path();
  fs::create_directories(parent);
  return top;
}
}  // namespace

OutputDir::OutputDir(const fs::path& final_path, bool force) : final_(final_path), force_(force) {
  created_ = check_target(final_, force_);
  tmp_ = temporary_sibling(final_);
  fs::create_directories(tmp_);
}

OutputDir::~OutputDir() {
  if (!committed_) {
    std::error_code ec;
    fs::remove_all(tmp_, ec);
    if (!created_.empty()) fs::remove_all(created_, ec);
  }
}

void OutputDir::commit() {
  if (committed_) return;
  if (fs::exists(final_)) {
    if (!force_) throw UsageError(final_.string() + " already exists (use --force to replace it)");
    fs::remove_all(final_);
  }
  fs::rename(tmp_, final_);
  committed_ = true;
}

OutputFile::OutputFile(const fs::path& final_path, bool force) : final_(final_path), force_(force) {
  created_ = check_target(final_, force_);
  tmp_ = temporary_sibling(final_);
  tmp_ += final_.extension();  // keep the extension: writers pick the format from it
}

OutputFile::~OutputFile() {
  if (!committed_) {
    std::error_code ec;
    fs::remove(tmp_, ec);
    if (!created_.empty()) fs::remove_all(created_, ec);
  }
}

void OutputFile::commit() {
  if (committed_) return;
  if (fs::exists(final_) && !force_)
    throw UsageError(final_.string() + " already exists (use --force to replace it)");
  fs::rename(tmp_, final_);
  committed_ = true;
}

}  // namespace t3d::io
