#include "core/errors.h"
#include "io/readers.h"
namespace t3d::io::detail {
std::unique_ptr<SequenceReader> open_tum(const std::string& path, const ReaderOptions&) {
  throw InputError(path, "TUM reader not implemented yet");
}
}  // namespace t3d::io::detail
