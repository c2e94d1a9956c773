// The exports and the start without a display: the plane view rendered headless (widgets).
#pragma once

#include "cli_options.h"

#include <cstdio>

namespace zermelo::cli {

/// Renders the request's scenario with the window's own drawing code (a headless plane view at
/// the export size, every background job finished) and writes the images and the optimal path;
/// the handout from a headless view of its own (ui::writeHandout).
int runExports(const Request& request, std::FILE* out, std::FILE* err);

} // namespace zermelo::cli
