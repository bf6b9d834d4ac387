#pragma once
// Internal: the concrete readers behind open_sequence() (sequence_reader.h).
#include <filesystem>
#include <memory>
#include <string>

#include "io/sequence_reader.h"

namespace t3d::io::detail {

std::unique_ptr<SequenceReader> open_native(const std::string& path, const ReaderOptions& o);
std::unique_ptr<SequenceReader> open_tum(const std::string& path, const ReaderOptions& o);
// Folders of colour/depth file pairs (and single files): nyu, sun, pcl, icl, pairs, and the
// single-frame TUM layout (X_color.png + X_depth.png).
std::unique_ptr<SequenceReader> open_pairs(const std::string& path, const std::string& format,
                                           const ReaderOptions& o);

// The pair-folder format of a folder or single file (nyu, sun, pcl, icl, tum, pairs); throws
// InputError when nothing readable is there.
std::string detect_pairs_format(const std::filesystem::path& path);

}  // namespace t3d::io::detail
