/// The fuzzers' entry points, shared by the libFuzzer targets (tests/fuzz/fuzz_*.cpp) and the
/// regression test that feeds the kept inputs through them in the normal suite.
///
/// Each takes one input's bytes, drives one reader of untrusted input and checks what must hold
/// whatever the bytes are; it returns the broken invariant in words, or an empty string. A crash,
/// a sanitizer report, a leak or a hang is the fuzzer's to catch.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace zermelo::fuzz {

/// Bytes "u\nv\nk=1,r0=2\n" then up to 32 points as pairs of raw doubles: ExpressionField::create,
/// then velocity, jacobian and the curvature stencil at fixed and given points, and a scan of a
/// small box. A refusal must name u, v or parameter with a position inside the text.
std::string expression(const std::uint8_t* data, std::size_t size);

/// A scenario file's bytes: model::parseScenarioBytes. A refusal must name the file; an accepted
/// state must pass validateState, build its field and survive toJson → fromJson unchanged.
std::string scenarioFile(const std::uint8_t* data, std::size_t size);

/// A --solve-batch file's bytes, solved in the default scenario (linear shear, closed form): one
/// output row per non-empty input line (but a header), and exit code 0.
std::string batchCsv(const std::uint8_t* data, std::size_t size);

/// Arguments separated by NUL bytes: cli::parseRequest. A refusal must say why; an accepted
/// --solve or --solve-batch request must build its wind.
std::string commandLine(const std::uint8_t* data, std::size_t size);

/// A CSV wind file's bytes: readWindCsv. A refusal must be a diagnostic that names the file; an
/// accepted grid must pass validateWindGrid, and its field must give back every node's wind, a
/// finite wind inside the extent and none outside it.
std::string windCsv(const std::uint8_t* data, std::size_t size);

} // namespace zermelo::fuzz
