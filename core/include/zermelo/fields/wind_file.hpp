/// Reading winds from data files: a CSV grid (core/MATH.md § Winds from data, README "Wind files").
#pragma once

#include "zermelo/fields/gridded_field.hpp"

#include <istream>
#include <memory>
#include <string>

namespace zermelo {

/// The most data rows a CSV wind file may have (a larger grid belongs in a NetCDF file).
inline constexpr std::size_t kMaxWindCsvRows = std::size_t{1} << 22;

/// The longest line of a CSV wind file, in characters.
inline constexpr std::size_t kMaxWindCsvLine = 4096;

/// Reads a CSV wind grid. The first line that is neither blank nor a comment (#) names the
/// columns, separated by commas, in any order: x, y, u, v and optionally t, each optionally with
/// its unit in brackets or parentheses ("x [m]", "u (m/s)"): x, y in km (default) or m; t in h
/// (default), min or s; u, v in km/h (default), m/s or kn. lon and lat (degrees) may stand for x
/// and y: they are laid on the local plane of layAxes (core/MATH.md § Winds from data). Every other line is one node: numbers
/// in C notation, in any row order. The nodes must form a regular grid (evenly spaced x, y, and
/// any increasing times), each node exactly once, every value finite. Throws DiagnosticError
/// naming `source` and the line on any problem.
WindGrid readWindCsv(std::istream& in, const std::string& source);

/// The format of a wind file, from its first bytes (not its name).
enum class WindFileFormat { Csv, NetCdf, Grib, Unknown };
WindFileFormat detectWindFileFormat(std::string_view firstBytes);

/// Reads the wind file at `path` (its format from the content) into a grid. Throws
/// DiagnosticError: the file unreadable, a format not read, or the reader's refusal.
WindGrid readWindFile(const std::string& path);

/// readWindFile made a field.
std::shared_ptr<const GriddedWindField> loadWindFile(const std::string& path);

} // namespace zermelo
