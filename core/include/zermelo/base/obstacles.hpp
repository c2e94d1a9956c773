/// No-fly zones: circles and polygons the airship must not enter (core/MATH.md § No-fly zones).
/// The zones of a scenario are the union of their shapes; they may overlap. A path may run along
/// a zone's boundary (that is how the fastest path goes round it) but never through its interior.
#pragma once

#include "zermelo/base/diagnostic.hpp"
#include "zermelo/base/types.hpp"

#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace zermelo {

/// A disk of centre `center` (km) and radius `radius` (km).
struct CircleZone {
    Vec2 center{0.0, 0.0};
    double radius = 1.0;
    bool operator==(const CircleZone&) const = default;
};

/// A simple polygon (convex or not), its vertices in order, either orientation, the closing edge
/// implied. Invariant once validated: at least 3 vertices, non-zero area, no two edges crossing.
struct PolygonZone {
    std::vector<Vec2> vertices;
    bool operator==(const PolygonZone&) const = default;
};

using ObstacleShape = std::variant<CircleZone, PolygonZone>;

/// The most zones a scenario may have, and the most vertices of one polygon.
inline constexpr int kMaxObstacles = 64;
inline constexpr int kMaxPolygonVertices = 256;

/// The no-fly zones of a scenario: the union of `shapes`. A cheap-to-copy value.
struct Obstacles {
    std::vector<ObstacleShape> shapes;

    bool empty() const { return shapes.empty(); }
    std::size_t size() const { return shapes.size(); }
    bool operator==(const Obstacles&) const = default;

    /// The signed distance (km) from p to the union's boundary: negative inside a zone, positive
    /// outside every zone, +infinity without zones. Exact for each shape; for the union the
    /// minimum over the shapes outside, and inside the largest depth of the shapes holding p.
    double clearance(const Vec2& p) const;
    /// p lies in a zone's interior deeper than `tolerance` (km).
    bool inside(const Vec2& p, double tolerance = 0.0) const;
    /// The index of a zone whose interior holds p deeper than `tolerance`, or −1.
    int zoneAt(const Vec2& p, double tolerance = 0.0) const;
    /// The segment a → b stays out of every zone's interior, except for an overlap of depth at
    /// most `tolerance` (km): it may touch a boundary or run along it.
    bool segmentClear(const Vec2& a, const Vec2& b, double tolerance = 0.0) const;
    /// The least s in [0, 1] at which a + s (b − a) enters a zone deeper than `tolerance`, or
    /// std::nullopt when the segment is clear.
    std::optional<double> firstEntry(const Vec2& a, const Vec2& b, double tolerance = 0.0) const;
    /// The axis-aligned box holding every zone (invalid Box without zones).
    Box bounds() const;
};

/// The signed distance from p to one shape's boundary (negative inside).
double shapeClearance(const ObstacleShape& shape, const Vec2& p);

/// The tolerance (km) below which a path counts as touching, not entering, a zone: 1e-9 of the
/// scenario's scale (|A|, |B|, |B − A| and the zones' sizes), so that a path flown along a
/// boundary to the solver's accuracy counts as outside.
double obstacleTolerance(const Obstacles& obstacles, const Vec2& start, const Vec2& target);

/// Why one shape cannot be a no-fly zone (`index` counts from 1 in the message), or nullopt:
/// a circle with a centre or radius not finite, a radius ≤ 0 or coordinates beyond
/// kMaxCoordinate; a polygon with fewer than 3 vertices, more than kMaxPolygonVertices, a vertex
/// not finite or too far out, zero area, or two edges that cross.
std::optional<Diagnostic> validateObstacle(const ObstacleShape& shape, int index);

/// validateObstacle for every shape, and at most kMaxObstacles of them.
std::optional<Diagnostic> validateObstacles(const Obstacles& obstacles);

/// The command line's spelling: "circle:CX,CY,R" or "polygon:X1,Y1;X2,Y2;…" (km; spaces allowed
/// round the numbers). Throws DiagnosticError (ObstacleSyntax) on anything else; the shape is
/// not validated (validateObstacle is).
ObstacleShape parseObstacle(std::string_view spec);

/// The inverse of parseObstacle, with the shortest decimals that read back to the same doubles.
std::string formatObstacle(const ObstacleShape& shape);

/// "circle" or "polygon".
const char* obstacleKindName(const ObstacleShape& shape);

/// The polygon's vertices in counter-clockwise order (the input's, reversed when clockwise).
std::vector<Vec2> counterClockwise(const PolygonZone& polygon);

/// Twice the signed area of a polygon (positive when counter-clockwise).
double twiceSignedArea(const std::vector<Vec2>& vertices);

} // namespace zermelo
