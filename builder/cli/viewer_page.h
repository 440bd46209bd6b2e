#pragma once
// The web viewer's folder (docs/viewer.md): the page, the runtime compiled to WebAssembly and
// three.js, as staged by the build's `viewer` target, written next to a copy of the model, or
// all of it inlined into one HTML file that opens from disk (file:// pages cannot fetch).
#include <string>
#include <vector>

namespace isoquad::cli {

// Returns the folder with the staged viewer files: $ISOQUAD_VIEWER_DIR when set, else
// <folder of the executable>/../share/isoquad/viewer (an installed CLI), else the build tree's
// stage. Throws
// std::runtime_error naming the places tried when none holds them.
std::string findViewerFiles();

// Writes the viewer of the ROM file `model` into folder `dir` (created if needed): index.html,
// its scripts and a copy of the model, or (single_file) index.html alone with every script and
// the model inlined. Returns the paths written. Throws std::runtime_error naming the file at
// fault.
std::vector<std::string> writeViewer(const std::string& files, const std::string& model, const std::string& dir,
                                     bool single_file);

}  // namespace isoquad::cli
