// The one way the `crp` binary writes files (docs/formats.md, "Outputs are
// atomic"): "-" means stdout; a regular file or a new path is written to a
// temporary file in the same directory and renamed into place, so a failed
// run leaves an existing file unchanged and no new one; a symbolic link is
// followed to its target, which is replaced that way in its own directory
// (the link is kept); anything else (a device such as /dev/null, a FIFO) is
// written in place. Every write and the final flush and close are checked: a
// failure throws crp::InputError ("PATH: cannot write output file
// (reason)"), which main.cpp maps to kExitInput.
#pragma once
#include <functional>
#include <string>
#include <utility>
#include <vector>

namespace crp::cli {

// Writes `text` to `path` ("-" or "": stdout).
void write_output(const std::string& path, const std::string& text);

// Writes several files, all or none: every file is staged before the first
// rename (a failure removes the staged ones). "-" is not allowed here.
void write_outputs(const std::vector<std::pair<std::string, std::string>>& files);

// For renderers that write a file path themselves (they choose the format by
// the extension): `render(tmp)` writes a temporary path with the same
// extension in the same directory, which is then renamed to `path`.
void write_rendered(const std::string& path, const std::function<void(const std::string& tmp)>& render);

// Creates `dir` and its parents; InputError "DIR: cannot create directory (reason)".
void make_directories(const std::string& dir);

// Appends `line` and a newline to `path` (created if absent) in one write(2),
// so each appended record reaches the file before the call returns and a
// killed process leaves at most one partial last line (docs/experiments.md,
// "Resume"). Not atomic replace: the file grows in place.
void append_line(const std::string& path, const std::string& line);

// Flushes stdout and throws InputError if any write to it failed.
void check_stdout();

}  // namespace crp::cli
