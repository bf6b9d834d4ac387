#include "io/output_dir.h"

#include <unistd.h>

#include <mutex>
#include <random>
#include <vector>

#include "core/errors.h"

namespace fs = std::filesystem;

namespace t3d::io {

namespace {
std::mutex inputs_mutex;
bool protection_on = false;  // guarded by inputs_mutex
std::vector<fs::path>& inputs() {
  static std::vector<fs::path> v;
  return v;
}

// `path` without a trailing "/" or "/." (so that its file name is the folder's own name).
fs::path without_trailing_separator(const fs::path& path) {
  fs::path p = path.lexically_normal();
  while (p.has_parent_path() && p.filename().empty() && p.parent_path() != p) p = p.parent_path();
  return p;
}

// Whether `a` is `b` or lies inside it (absolute, symbolic links resolved where they exist).
bool within(const fs::path& a, const fs::path& b) {
  auto ai = a.begin(), bi = b.begin();
  for (; bi != b.end(); ++ai, ++bi)
    if (ai == a.end() || *ai != *bi) return false;
  return true;
}

fs::path resolved(const fs::path& p) {
  std::error_code ec;
  const fs::path r = fs::weakly_canonical(fs::absolute(p), ec);
  return without_trailing_separator(ec ? fs::absolute(p) : r);
}

fs::path temporary_sibling(const fs::path& final_path) {
  std::random_device rd;
  const fs::path parent = final_path.has_parent_path() ? final_path.parent_path() : fs::path(".");
  return parent / ("." + final_path.filename().string() + ".tmp-" + std::to_string(getpid()) +
                   "-" + std::to_string(rd() % 1000000));
}

// Creates the missing parents of `final_path`; returns the top-most folder created (empty when
// none), which is removed again when the output is abandoned: a failed run leaves nothing.
fs::path check_target(const fs::path& final_path, bool force) {
  check_output_path(final_path, force);
  const fs::path parent = final_path.parent_path();
  if (parent.empty() || fs::exists(parent)) return {};
  fs::path top = parent;
  while (top.has_parent_path() && top.parent_path() != top && !fs::exists(top.parent_path())) top = top.parent_path();
  fs::create_directories(parent);
  return top;
}
}  // namespace

void enable_input_protection() {
  std::lock_guard<std::mutex> lock(inputs_mutex);
  protection_on = true;
}

void protect_input(const fs::path& input) {
  const fs::path r = resolved(input);
  std::lock_guard<std::mutex> lock(inputs_mutex);
  for (const fs::path& p : inputs())
    if (p == r) return;
  inputs().push_back(r);
}

// The recorded input that `output` overlaps, or an empty path.
static fs::path overlapped_input(const fs::path& output) {
  const fs::path o = resolved(output);
  std::lock_guard<std::mutex> lock(inputs_mutex);
  if (!protection_on) return {};
  for (const fs::path& p : inputs())
    if (within(o, p) || within(p, o)) return p;
  return {};
}

void check_output_path(const fs::path& output, bool force) {
  if (output.empty()) throw UsageError("empty output path");
  const fs::path input = overlapped_input(output);
  if (!input.empty())
    throw UsageError("output " + output.string() + " overlaps the input " + input.string() +
                     ": inputs are never modified, choose another output");
  if (fs::exists(output) && !force)
    throw UsageError(output.string() + " already exists (use --force to replace it)");
}

OutputDir::OutputDir(const fs::path& final_path, bool force)
    : final_(without_trailing_separator(final_path)), force_(force) {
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

OutputFile::OutputFile(const fs::path& final_path, bool force)
    : final_(without_trailing_separator(final_path)), force_(force) {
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
