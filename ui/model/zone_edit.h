/// The window's editing of no-fly zones without widgets: circles as polygons fine enough for the
/// pixels they cover, shapes moved and their corners dragged, the place of a new zone, and the
/// words that describe a zone to the user and to assistive technology.
#pragma once

#include <zermelo/base/obstacles.hpp>

#include "scenario_state.h"

#include <QString>

#include <optional>
#include <vector>

namespace zermelo::model {

/// The segments of a circle of `radiusPixels` drawn as a polygon: its chords stray at most a
/// quarter of a pixel from the circle (sagitta r (1 − cos(π/n)) ≤ 0.25 px), at least 24 and at
/// most kMaxCircleSegments.
inline constexpr int kMaxCircleSegments = 4096;
int circleSegments(double radiusPixels);

/// The corners of the regular polygon with `segments` corners inscribed in `circle`,
/// counter-clockwise from the point due east of the centre (not closed).
std::vector<Vec2> circleOutline(const CircleZone& circle, int segments);

/// `shape` moved by `delta` (km).
ObstacleShape translatedShape(const ObstacleShape& shape, const Vec2& delta);

/// A zone's own centre: the circle's, or the mean of a polygon's corners.
Vec2 shapeCentre(const ObstacleShape& shape);

/// A new circular zone for the view `view`: radius a tenth of its shorter side, at its centre
/// when that is free, else at the free spot nearest to it on a grid over the inner part of the
/// view. Free: A, B and the extra starts lie at least 1.3 radii from its centre and it overlaps
/// no other zone; the centre when no spot is free.
CircleZone newCircleZone(const ScenarioState& state, const Box& view);

/// The undo stack's and the status bar's words for a zone: "No-fly zone 2 (circle, centre
/// (0.5, 0.3) km, radius 0.4 km)", "No-fly zone 1 (polygon, 5 corners)"; `index` counts from 0.
QString zoneDescription(const ObstacleShape& shape, int index);

/// Texts of the zones' editing in the current language.
struct ZoneText {
    Q_DECLARE_TR_FUNCTIONS(zermelo::model::ZoneText)
};

} // namespace zermelo::model
