/// The numbers the document's overlays are computed with, in one place: how many extremals, how
/// many samples along each, how long they fly, how fine the grids are, and how many members of a
/// family the plane draws. Each trades what the overlay shows against the time its background job
/// takes; the coarse values of a drag keep up with the mouse and are refined on release
/// (ScenarioDocument::endInteraction).
#pragma once

#include <cstddef>

namespace zermelo::model {

struct OverlayTuning {
    // Where the overlays are computed.

    /// The families and fans stop where they leave the view grown by this fraction of its width
    /// and height on every side: a curve that leaves the view and comes back is still drawn, and
    /// no work is spent far outside it.
    double boundsMargin = 0.25;

    // The fan from A and its wavefronts.

    /// Members of the fan when it is shown without wavefronts: one every 5° of initial heading,
    /// as many as the plane draws of a family (drawnMembers).
    int fanMembers = 72;
    /// Members when the wavefronts are shown: one per degree, since a front is the polyline
    /// through the members' points at one time and is only as fine as their spacing.
    int frontMembers = 360;
    /// The same during a drag: one every 3°, a third of the work, so that the fronts keep up.
    int frontMembersDragging = 120;
    /// Samples of each member, uniform in time over its flight; the fronts interpolate linearly
    /// between them.
    int fanSamples = 160;
    /// The fan flies this many times the optimal time, so that it shows the extremals around B
    /// and beyond it (without a path: the time to cross the view's diagonal at the airspeed).
    double fanPastArrival = 1.3;
    /// And this many times the latest wavefront time when that is longer, so that the last front
    /// lies inside the fan (a front later than the fan's flight is not drawn).
    double fanPastLastFront = 1.001;
    /// But at most this many times the view's diagonal crossing at the airspeed: a bound on the
    /// work when the optimal time or a chosen wavefront time is very long.
    double fanMaxCrossings = 50.0;
    /// A wavefront is broken where neighbouring members lie farther apart than this fraction of
    /// the view's diagonal (where the fan spreads out or folds), not joined across the gap.
    double frontMaxGap = 0.12;

    // The family of extremals into B.

    /// Members: one every 5° of heading at B, as many as the plane draws (drawnMembers).
    int backwardMembers = 72;
    /// Samples of each member, uniform in time: the polyline drawn through them.
    int backwardSamples = 200;
    /// The family flies this many times the time to cross the bounds' diagonal at the airspeed,
    /// so that its members reach the edges of the bounds, where they stop.
    double backwardCrossings = 2.0;

    // The time-to-go map.

    /// Cells of the map along the longer side of the view (the cells square-ish).
    int mapCells = 120;
    /// About this many isochrones, at round levels below the map's largest time.
    int isochroneLevels = 8;
    /// During a drag the map's fan has this many times fewer rays and samples (a quarter of the
    /// work: it keeps up with the mouse; the full fan follows on release). Among no-fly zones,
    /// where the map is the grid solver's, its grid has this many times fewer cells a side.
    int mapCoarsening = 2;

    // The caustic and the cut locus, from a fan with Jacobi fields.

    /// Rays of the fan: one per degree, so that the caustic and the cut locus, traced between
    /// neighbouring rays, are smooth curves.
    int theoryRays = 360;
    /// The same during a drag: one every 3°, a third of the work, so that they keep up.
    int theoryRaysDragging = 120;
    /// Samples of each ray, uniform in time: the times at which the loci are looked for.
    int theorySamples = 200;
    /// The fan flies this many times the view's diagonal crossing at the airspeed, so that its
    /// caustic and cut locus cover the whole view.
    double theoryCrossings = 2.0;
    /// But at most this many hours: a bound on the work for a very slow airship.
    double theoryMaxHours = 1e3;

    // The near-optimal corridor.

    /// Cells of the corridor's grid along the longer side of the view (the cells square-ish).
    int corridorCells = 128;
    /// The same during a drag: a quarter of the cells, so that it keeps up.
    int corridorCellsDragging = 64;

    // Drawing.

    /// The plane draws at most about this many members of a family, every k-th of a larger one
    /// (the fan of 360 computed for the wavefronts): one every 5° or so of heading, enough to show
    /// how the family spreads.
    std::size_t drawnMembers = 72;
};

} // namespace zermelo::model
