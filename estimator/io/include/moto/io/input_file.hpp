// The one reader of input files' bytes (TOML, JSON, log CSV) and the checks every command makes
// on the paths it is given: a directory, a missing or unreadable file is refused as such (one
// InputError naming the path), a UTF-8 byte-order mark is skipped, and an output path that names
// one of the inputs is refused before anything is read or written.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace moto::io {

/// The whole content of the regular file at `path`, without a leading UTF-8 BOM (EF BB BF).
/// InputError(path, "", ...) when it does not exist, is a directory (or another non-file), or
/// cannot be read; never a raw std::filesystem message.
std::string read_input_file(const std::string& path);

/// An (option, path) pair of a command line, e.g. {"--log", "x.csv"}.
using PathOption = std::pair<std::string, std::string>;

/// InputError(out.first, "", "<path> is also given as <option>; ...") when `out` names the same
/// file as one of `inputs` (same path, or an existing file that is the same file: hard link,
/// symlink, "./x" vs "x"). Empty paths are ignored.
void check_output_not_input(const PathOption& out, const std::vector<PathOption>& inputs);

/// check_output_not_input for every output, and also outputs against each other.
void check_outputs_distinct(const std::vector<PathOption>& outputs, const std::vector<PathOption>& inputs);

}  // namespace moto::io
