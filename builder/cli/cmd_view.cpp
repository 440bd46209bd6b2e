// isoquad view: write the web viewer of a ROM (docs/viewer.md): a folder a static file server
// can serve (page, the runtime as WebAssembly, three.js, the model), or with --single-file one
// HTML file that also opens from disk. The ROM is opened first so a bad file fails here.
#include <cstdio>
#include <string>

#include "cli/args.h"
#include "cli/commands.h"
#include "cli/viewer_page.h"
#include "isoquad.h"

namespace isoquad::cli {

int runView(int argc, char** argv) {
  Args args("view", "MODEL.iqrom -o DIR [--single-file]",
            "Write a web viewer of the ROM into DIR: one slider per parameter, the surface evaluated in\n"
            "the page by the runtime compiled to WebAssembly, coloured by the kriging uncertainty or the\n"
            "distance to the design centre, the quad wireframe on demand. Serve DIR with any static\n"
            "file server (python3 -m http.server -d DIR); with --single-file, DIR/index.html holds\n"
            "everything and also opens from disk.");
  args.positional("MODEL.iqrom", "the ROM file");
  args.option("o", "DIR", "output folder");
  args.flag("single-file", "inline the scripts and the model into DIR/index.html (opens from disk; larger)");
  if (int code = args.parseOrExit(argc, argv); code >= 0) return code;
  const std::string out = args.get("o"), path = args.positionals()[0];
  if (out.empty()) {
    std::fprintf(stderr, "isoquad view: missing -o DIR (see 'isoquad view --help')\n");
    return 2;
  }
  iq_model* model = nullptr;
  iq_error err;
  if (iq_open_file(path.c_str(), nullptr, &model, &err) != IQ_OK) {
    std::fprintf(stderr, "isoquad view: error: %s\n", err.message);
    return 1;
  }
  const size_t vertices = iq_vertex_count(model), parameters = iq_parameter_count(model);
  iq_close(model);
  const auto written = writeViewer(findViewerFiles(), path, out, args.has("single-file"));
  std::printf("wrote %s (%zu files; %zu parameters, %zu vertices)\n", out.c_str(), written.size(), parameters,
              vertices);
  std::printf("open %s/index.html%s\n", out.c_str(),
              args.has("single-file") ? " in a browser" : " through a static server, e.g. python3 -m http.server -d DIR");
  return 0;
}

}  // namespace isoquad::cli
