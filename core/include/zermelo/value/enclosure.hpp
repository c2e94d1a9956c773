/// Whether no-fly zones wall in the target or the start: the reason a search finds no way that
/// the wind has nothing to do with.
#pragma once

#include "zermelo/base/scenario.hpp"

#include <optional>

namespace zermelo {

/// The most cells along the longer side of the enclosure test's grid (enclosedByObstacles).
inline constexpr int kEnclosureCells = 512;

/// Whether the zones of `scenario` cut B off from A, purely geometrically (the wind ignored):
/// TargetEnclosed when B lies in a bounded region of the plane outside every zone that does not
/// hold A, StartEnclosed when A lies in one and B outside it, std::nullopt otherwise (no zones, or
/// A and B in one free region). The scenario's start, target and zones are used (validated: an
/// invalid one gives std::nullopt).
///
/// How (core/MATH.md § No-fly zones on the grid): the zones' box, grown by four cells on every
/// side, is cut into square cells, `cells` along its longer side (in [32, 4096]; fewer where the
/// zones have so many edges that cells² × edges would pass 4e8). A cell is free where its centre
/// lies outside every zone (deeper than obstacleTolerance counts as inside), and two of the eight
/// neighbours are joined where the segment between their centres is clear. The free cells joined
/// to the box's rim form the unbounded region; A and B join the free cells within two cells whose
/// centres they see by a clear segment (four where none does). Caveat of resolution: a gap between
/// zones narrower than about a cell may be taken as closed, never an enclosure as open (every join
/// is a clear segment, so two cells joined are joined in the plane). A or B that sees no free cell
/// within four cells is undecided: std::nullopt.
std::optional<Diagnostic> enclosedByObstacles(const Scenario& scenario, int cells = kEnclosureCells);

} // namespace zermelo
