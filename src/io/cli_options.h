#pragma once
// Option helpers shared by the tele3d subcommands that read sequences:
//   InputOptions in;  add_input_options(sub, in);   ...   auto reader = open_sequence(path, in.reader());
// adds --format, --depth-scale, --intrinsics fx,fy,cx,cy and (optionally) --first/--last.
#include <map>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "core/intrinsics.h"
#include "io/sequence_reader.h"

namespace t3d::io {

// "fx,fy,cx,cy" (commas or spaces) -> Intrinsics; UsageError when malformed, non-finite or fx,fy <= 0.
Intrinsics parse_intrinsics(const std::string& text);

// "a,b,,c" -> {"a", "b", "c"} (empty items dropped).
std::vector<std::string> split_list(const std::string& text, char separator = ',');
// split_list for an option that names things to run (methods, fusion modes): UsageError naming
// `option` when an item is listed twice, since the second would overwrite or double the first.
std::vector<std::string> split_unique_list(const std::string& text, const std::string& option);
// The same check for a repeatable option (--in A --in B): UsageError when an item repeats.
void require_unique(const std::vector<std::string>& items, const std::string& option);

// ["k=v", ...] -> {k: v}; UsageError for an item without '=' or a repeated key.
std::map<std::string, std::string> parse_params(const std::vector<std::string>& items);
// A parameter value as a number; UsageError naming the key when it is not one.
double param_number(const std::map<std::string, std::string>& params, const std::string& key, double fallback);

struct InputOptions {
  std::string format = "auto";
  float depth_scale = 0.f;
  std::string intrinsics;  // "" = the format's default
  int first = 0;           // first frame (0-based)
  int last = -1;           // last frame, inclusive; -1 = the end
  ReaderOptions reader() const;  // parses and checks; UsageError on bad values
  // [begin, end) of the frames to process in a sequence of `frames`; UsageError when empty.
  std::pair<int, int> range(int frames) const;
};

void add_input_options(CLI::App& app, InputOptions& options, bool frame_range = true);

}  // namespace t3d::io
