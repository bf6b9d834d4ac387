#include "core/errors.h"
#include "io/readers.h"
namespace t3d::io::detail {
std::unique_ptr<SequenceReader> open_pairs(const std::string& path, const std::string& format, const ReaderOptions&) {
  throw InputError(path, format + " reader not implemented yet");
}
}  // namespace t3d::io::detail
namespace t3d::io::detail {
std::string detect_pairs_format(const std::filesystem::path& path) { throw InputError(path.string(), "no readable sequence"); }
}
