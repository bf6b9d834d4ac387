#include "eval/report.h"

#include <fstream>

#include "core/errors.h"
#include "io/environment.h"
#include "io/output_dir.h"

namespace t3d::eval {

void write_result_json(const std::filesystem::path& path, nlohmann::json result, bool force) {
  result["env"] = io::environment_json();
  io::OutputFile out(path, force);
  {
    std::ofstream f(out.path());
    if (!f) throw InputError(path.string(), "cannot open for writing");
    f << result.dump(2) << "\n";
    if (!f) throw InputError(path.string(), "write failed");
  }
  out.commit();
}

}  // namespace t3d::eval
