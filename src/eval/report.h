#pragma once
// Writing evaluation results: JSON figures with the environment and options that made them.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

namespace t3d::eval {

// Adds "env" (io::environment_json()) to `result` and writes it atomically to `path`.
void write_result_json(const std::filesystem::path& path, nlohmann::json result, bool force);

}  // namespace t3d::eval
