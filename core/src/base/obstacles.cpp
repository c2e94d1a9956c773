#include "zermelo/base/obstacles.hpp"

#include "zermelo/base/scenario.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>

namespace zermelo {

using C = DiagnosticCode;

namespace {

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// The square of the distance from p to the segment a–b.
double segmentDistance2(const Vec2& p, const Vec2& a, const Vec2& b)
{
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    const double s = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + s * d)).squaredNorm();
}

/// Even–odd rule (the same as the winding rule for a simple polygon).
bool insidePolygon(const std::vector<Vec2>& v, const Vec2& p)
{
    bool in = false;
    const std::size_t n = v.size();
    for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
        const Vec2& a = v[i];
        const Vec2& b = v[j];
        if ((a.y() > p.y()) != (b.y() > p.y())) {
            const double x = a.x() + (p.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
            if (p.x() < x)
                in = !in;
        }
    }
    return in;
}

double polygonClearance(const std::vector<Vec2>& v, const Vec2& p)
{
    // The least square, then one root: the root is monotone and correctly rounded, so this is
    // the least of the edges' distances exactly.
    double d2 = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        d2 = std::min(d2, segmentDistance2(p, v[j], v[i]));
    const double d = std::sqrt(d2);
    return insidePolygon(v, p) ? -d : d;
}

/// The parameters s in [0, 1] where a + s (b − a) meets the segment p–q (both ends of an overlap
/// of collinear segments).
void segmentMeets(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q, std::vector<double>& out)
{
    const Vec2 d = b - a, e = q - p, ap = p - a;
    const double den = cross(d, e);
    const double scale = d.norm() * e.norm();
    if (std::abs(den) > 1e-14 * scale) {
        const double s = cross(ap, e) / den, u = cross(ap, d) / den;
        if (s >= 0.0 && s <= 1.0 && u >= -1e-12 && u <= 1.0 + 1e-12)
            out.push_back(s);
        return;
    }
    // Parallel: collinear overlaps give their ends.
    const double len2 = d.squaredNorm();
    if (len2 <= 0.0 || std::abs(cross(ap, d)) > 1e-12 * scale)
        return;
    for (const Vec2& r : {p, q}) {
        const double s = (r - a).dot(d) / len2;
        if (s >= 0.0 && s <= 1.0)
            out.push_back(s);
    }
}

std::optional<double> circleEntry(const CircleZone& c, const Vec2& a, const Vec2& b, double tol)
{
    const double r = c.radius - tol;
    if (r <= 0.0)
        return std::nullopt;
    const Vec2 d = b - a, f = a - c.center;
    if (f.squaredNorm() < r * r)
        return 0.0;
    const double A = d.squaredNorm();
    if (A <= 0.0)
        return std::nullopt;
    const double B = f.dot(d), Cc = f.squaredNorm() - r * r;
    const double disc = B * B - A * Cc;
    if (disc <= 0.0)
        return std::nullopt; // misses or touches the shrunken disk
    const double s1 = (-B - std::sqrt(disc)) / A;
    const double s2 = (-B + std::sqrt(disc)) / A;
    if (s2 <= 0.0 || s1 >= 1.0)
        return std::nullopt;
    return std::max(0.0, s1);
}

std::optional<double> polygonEntry(const std::vector<Vec2>& v, const Vec2& a, const Vec2& b, double tol)
{
    std::vector<double> s{0.0, 1.0};
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        segmentMeets(a, b, v[j], v[i], s);
    std::sort(s.begin(), s.end());
    // Between two successive meetings the segment is wholly inside or wholly outside; its depth
    // is 1-Lipschitz and zero at the meetings, so a few samples of each piece find a depth > tol.
    constexpr std::array<double, 5> kSamples{0.5, 0.25, 0.75, 0.125, 0.875};
    for (std::size_t k = 0; k + 1 < s.size(); ++k) {
        const double s0 = s[k], s1 = s[k + 1];
        if (s1 - s0 <= 0.0)
            continue;
        if ((s1 - s0) * (b - a).norm() <= 2.0 * tol)
            continue; // too short to be deeper than tol anywhere
        for (double f : kSamples) {
            const Vec2 p = a + (s0 + f * (s1 - s0)) * (b - a);
            if (polygonClearance(v, p) < -tol)
                return s0;
        }
    }
    return std::nullopt;
}

bool segmentsCross(const Vec2& a, const Vec2& b, const Vec2& p, const Vec2& q)
{
    std::vector<double> s;
    segmentMeets(a, b, p, q, s);
    return !s.empty();
}

std::string shortest(double x)
{
    std::array<char, 64> buf{};
    const auto r = std::to_chars(buf.data(), buf.data() + buf.size(), x);
    return std::string(buf.data(), r.ptr);
}

[[noreturn]] void syntaxError(std::string_view spec)
{
    throw DiagnosticError(Diagnostic(C::ObstacleSyntax, {std::string(spec.substr(0, 200))}));
}

std::string_view trim(std::string_view s)
{
    while (!s.empty() && (s.front() == ' ' || s.front() == '\t'))
        s.remove_prefix(1);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\t'))
        s.remove_suffix(1);
    return s;
}

/// Numbers separated by `sep`, each a whole decimal (no trailing text).
std::vector<double> numbers(std::string_view text, char sep, std::string_view spec)
{
    std::vector<double> out;
    while (true) {
        const std::size_t cut = text.find(sep);
        const std::string_view item = trim(text.substr(0, cut));
        double x = 0.0;
        const auto r = std::from_chars(item.data(), item.data() + item.size(), x);
        if (item.empty() || r.ec != std::errc() || r.ptr != item.data() + item.size())
            syntaxError(spec);
        out.push_back(x);
        if (cut == std::string_view::npos)
            break;
        text.remove_prefix(cut + 1);
    }
    return out;
}

} // namespace

double twiceSignedArea(const std::vector<Vec2>& v)
{
    double a = 0.0;
    for (std::size_t i = 0, j = v.size() - 1; i < v.size(); j = i++)
        a += cross(v[j], v[i]);
    return v.size() < 3 ? 0.0 : a;
}

std::vector<Vec2> counterClockwise(const PolygonZone& polygon)
{
    std::vector<Vec2> v = polygon.vertices;
    if (twiceSignedArea(v) < 0.0)
        std::reverse(v.begin(), v.end());
    return v;
}

double shapeClearance(const ObstacleShape& shape, const Vec2& p)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return (p - c->center).norm() - c->radius;
    const auto& v = std::get<PolygonZone>(shape).vertices;
    return v.size() < 3 ? std::numeric_limits<double>::infinity() : polygonClearance(v, p);
}

double Obstacles::clearance(const Vec2& p) const
{
    double outside = std::numeric_limits<double>::infinity();
    double depth = 0.0;
    for (const auto& s : shapes) {
        const double d = shapeClearance(s, p);
        if (d < 0.0)
            depth = std::max(depth, -d);
        else
            outside = std::min(outside, d);
    }
    return depth > 0.0 ? -depth : outside;
}

int Obstacles::zoneAt(const Vec2& p, double tolerance) const
{
    for (std::size_t i = 0; i < shapes.size(); ++i)
        if (shapeClearance(shapes[i], p) < -tolerance)
            return static_cast<int>(i);
    return -1;
}

bool Obstacles::inside(const Vec2& p, double tolerance) const { return zoneAt(p, tolerance) >= 0; }

std::optional<double> Obstacles::firstEntry(const Vec2& a, const Vec2& b, double tolerance) const
{
    std::optional<double> first;
    for (const auto& s : shapes) {
        std::optional<double> e;
        if (const auto* c = std::get_if<CircleZone>(&s))
            e = circleEntry(*c, a, b, tolerance);
        else if (const auto& v = std::get<PolygonZone>(s).vertices; v.size() >= 3)
            e = polygonEntry(v, a, b, tolerance);
        if (e && (!first || *e < *first))
            first = e;
    }
    return first;
}

bool Obstacles::segmentClear(const Vec2& a, const Vec2& b, double tolerance) const
{
    return !firstEntry(a, b, tolerance).has_value();
}

Box Obstacles::bounds() const
{
    Box box{kNaN, kNaN, kNaN, kNaN};
    if (shapes.empty())
        return box;
    Vec2 lo(std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity());
    Vec2 hi = -lo;
    for (const auto& s : shapes) {
        if (const auto* c = std::get_if<CircleZone>(&s)) {
            lo = lo.cwiseMin(c->center - Vec2::Constant(c->radius));
            hi = hi.cwiseMax(c->center + Vec2::Constant(c->radius));
        } else {
            for (const Vec2& p : std::get<PolygonZone>(s).vertices) {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
        }
    }
    return Box{lo.x(), hi.x(), lo.y(), hi.y()};
}

double obstacleTolerance(const Obstacles& obstacles, const Vec2& start, const Vec2& target)
{
    double scale = std::max({start.norm(), target.norm(), (target - start).norm(), 1e-6});
    if (!obstacles.empty()) {
        const Box b = obstacles.bounds();
        if (b.valid())
            scale = std::max({scale, std::abs(b.xMin), std::abs(b.xMax), std::abs(b.yMin), std::abs(b.yMax)});
    }
    return 1e-9 * scale;
}

std::optional<Diagnostic> validateObstacle(const ObstacleShape& shape, int index)
{
    const auto number = static_cast<std::int64_t>(index);
    const auto far = [](const Vec2& p) { return p.cwiseAbs().maxCoeff() > kMaxCoordinate; };
    if (const auto* c = std::get_if<CircleZone>(&shape)) {
        if (!isFinite(c->center) || !std::isfinite(c->radius))
            return Diagnostic(C::CircleNotFinite, {number});
        if (c->radius <= 0.0)
            return Diagnostic(C::CircleRadiusNotPositive, {number, c->radius});
        if (far(c->center) || c->radius > kMaxCoordinate)
            return Diagnostic(C::ObstacleTooFar, {number, static_cast<std::int64_t>(kMaxCoordinate)});
        return std::nullopt;
    }
    const auto& v = std::get<PolygonZone>(shape).vertices;
    if (v.size() < 3)
        return Diagnostic(C::PolygonTooFewVertices, {number, static_cast<std::int64_t>(v.size())});
    if (v.size() > static_cast<std::size_t>(kMaxPolygonVertices))
        return Diagnostic(C::PolygonTooManyVertices, {number, static_cast<std::int64_t>(kMaxPolygonVertices)});
    double extent = 0.0;
    for (const Vec2& p : v) {
        if (!isFinite(p))
            return Diagnostic(C::PolygonNotFinite, {number});
        if (far(p))
            return Diagnostic(C::ObstacleTooFar, {number, static_cast<std::int64_t>(kMaxCoordinate)});
    }
    for (const Vec2& p : v)
        extent = std::max(extent, (p - v.front()).norm());
    if (std::abs(twiceSignedArea(v)) <= 1e-12 * extent * extent)
        return Diagnostic(C::PolygonZeroArea, {number});
    const std::size_t n = v.size();
    for (std::size_t i = 0; i < n; ++i) {
        const Vec2& a = v[i];
        const Vec2& b = v[(i + 1) % n];
        if ((b - a).norm() <= 1e-12 * extent)
            return Diagnostic(C::PolygonSelfIntersecting,
                              {number, static_cast<std::int64_t>(i + 1), static_cast<std::int64_t>((i + 1) % n + 1)});
        for (std::size_t j = i + 1; j < n; ++j) {
            const Vec2& p = v[j];
            const Vec2& q = v[(j + 1) % n];
            const bool adjacent = j == i + 1 || (i == 0 && j == n - 1);
            if (adjacent) {
                // Adjacent edges share a vertex; they must not fold back onto each other.
                const Vec2 shared = j == i + 1 ? b : a;
                const Vec2 u = (j == i + 1 ? a : b) - shared, w = (j == i + 1 ? q : p) - shared;
                if (std::abs(cross(u, w)) <= 1e-12 * u.norm() * w.norm() && u.dot(w) > 0.0)
                    return Diagnostic(C::PolygonSelfIntersecting,
                                      {number, static_cast<std::int64_t>(i + 1), static_cast<std::int64_t>(j + 1)});
                continue;
            }
            if (segmentsCross(a, b, p, q))
                return Diagnostic(C::PolygonSelfIntersecting,
                                  {number, static_cast<std::int64_t>(i + 1), static_cast<std::int64_t>(j + 1)});
        }
    }
    return std::nullopt;
}

std::optional<Diagnostic> validateObstacles(const Obstacles& obstacles)
{
    if (obstacles.size() > static_cast<std::size_t>(kMaxObstacles))
        return Diagnostic(C::TooManyObstacles, {static_cast<std::int64_t>(kMaxObstacles)});
    for (std::size_t i = 0; i < obstacles.size(); ++i)
        if (auto problem = validateObstacle(obstacles.shapes[i], static_cast<int>(i) + 1))
            return problem;
    return std::nullopt;
}

ObstacleShape parseObstacle(std::string_view spec)
{
    const std::string_view s = trim(spec);
    const std::size_t colon = s.find(':');
    if (colon == std::string_view::npos)
        syntaxError(spec);
    const std::string_view kind = trim(s.substr(0, colon));
    const std::string_view rest = s.substr(colon + 1);
    if (kind == "circle") {
        const auto n = numbers(rest, ',', spec);
        if (n.size() != 3)
            syntaxError(spec);
        return CircleZone{{n[0], n[1]}, n[2]};
    }
    if (kind == "polygon") {
        PolygonZone polygon;
        std::string_view text = rest;
        while (true) {
            const std::size_t cut = text.find(';');
            const std::string_view item = trim(text.substr(0, cut));
            if (!(item.empty() && cut == std::string_view::npos && !polygon.vertices.empty())) {
                const auto n = numbers(item, ',', spec);
                if (n.size() != 2)
                    syntaxError(spec);
                polygon.vertices.emplace_back(n[0], n[1]);
                if (polygon.vertices.size() > static_cast<std::size_t>(kMaxPolygonVertices) + 1)
                    syntaxError(spec);
            }
            if (cut == std::string_view::npos)
                break;
            text.remove_prefix(cut + 1);
        }
        return polygon;
    }
    syntaxError(spec);
}

std::string formatObstacle(const ObstacleShape& shape)
{
    if (const auto* c = std::get_if<CircleZone>(&shape))
        return "circle:" + shortest(c->center.x()) + "," + shortest(c->center.y()) + "," + shortest(c->radius);
    std::string out = "polygon:";
    const auto& v = std::get<PolygonZone>(shape).vertices;
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i > 0)
            out += ";";
        out += shortest(v[i].x()) + "," + shortest(v[i].y());
    }
    return out;
}

const char* obstacleKindName(const ObstacleShape& shape)
{
    return std::holds_alternative<CircleZone>(shape) ? "circle" : "polygon";
}

} // namespace zermelo
