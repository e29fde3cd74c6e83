#pragma once
// The one door to PLplot. PLplot keeps process-wide state, calls exit() on errors, and
// prompts on stdin when a device or file name is missing. Everything here keeps that away
// from the engine: one mutex for all plotting, a device checked before plinit, an exit
// handler that throws instead of exiting, and output that goes to "<file>.partial", is
// checked for completeness and only then renamed into place.
#include <filesystem>
#include <functional>
#include <string>

class plstream;  // PLplot's C++ binding (plstream.h), the one the build links

namespace blaberus::plot::detail {

enum class FileKind { png, svg, pdf };
const char* device_name(FileKind kind);  // "pngcairo", "svgcairo", "pdfcairo"
const char* extension(FileKind kind);    // "png", "svg", "pdf"

// Throws RunError unless PLplot can load the named file device. Never prompts.
void require_device(const std::string& device);

// Renders into `path` on a fresh PLplot stream with a width_px x height_px page: `setup`
// runs before plinit (colour map, options), `draw` after it. `finish`, if given, may
// rewrite the partial file before it is renamed.
// A PLplot exit or abort, an exception from `setup`/`draw`, or incomplete output ends in an
// exception (RunError for PLplot and I/O failures); the partial file is then removed and
// `path` is left as it was. Not reentrant: `draw` must not call render_to_file.
void render_to_file(FileKind kind, const std::filesystem::path& path, int width_px, int height_px,
                    const std::function<void(plstream&)>& setup,
                    const std::function<void(plstream&)>& draw,
                    const std::function<void(const std::filesystem::path&)>& finish = {});

// Checks that `bytes` is a complete file of `kind` (signature and end marker), so a cut-off
// write (disk full, a failure PLplot did not report) is never renamed into place.
bool looks_complete(FileKind kind, const std::string& bytes);

}  // namespace blaberus::plot::detail
