/// CSV exports of what the document computed: the optimal path and the shown families/wavefronts.
#pragma once

#include "scenario_document.h"

#include <zermelo/value/time_to_go_map.hpp>

#include <QString>

namespace zermelo::model {

/// The optimal path: t,x,y,beta,u,v,ground_speed,H,beta_deg,clock with t in h since the departure,
/// x and y in km, beta in radians (the heading, counter-clockwise from +x, in [0, 2π), as on the
/// command line), u and v the wind (km/h) felt there at the clock time, the ground speed (km/h),
/// H = 1 + λ·f, which is 0 along an extremal, beta_deg the heading in degrees, and clock the time
/// on the wind's clock, depart + t (h; equal to t for a departure at 0). False with *error when
/// there is no path.
bool writePathCsv(const ScenarioDocument& doc, const QString& path, QString* error);

/// Every shown family member and wavefront: kind,member,heading,t,x,y,clock,stopped_by_zone,
/// diffracted_at_zone with kind one of
/// optimal, other, backward, forward, wavefront, caustic, cut-locus, pursuit, straight; heading in
/// radians in [0, 2π) (the member's defining heading; empty for wavefronts and baselines), t in h
/// (for wavefronts the front's time), x and y in km. The caustic's rows are its branches' points
/// (member = branch): t the conjugate point's time along its ray from A, heading that ray's β_A;
/// the cut locus's likewise, t the time at which two optimal extremals reach the point, heading
/// the first one's β_A. clock, last, is the row's time on the wind's clock (h): the departure plus t
/// from A (the fan, its fronts, caustic and cut locus and the baselines: the departure they left
/// at), the arrival minus t into B (the optimal path's arrival, in a wind that changes with time;
/// empty for a steady wind's family into B, which has no arrival time). stopped_by_zone is the
/// no-fly zone (from 1; 0 for none) a family member stops at, diffracted_at_zone the zone whose
/// boundary a member of a fan round a zone leaves (0 for the family's own members, which are
/// numbered first); a wavefront's rows give the zone its fan goes round (0: the family's own
/// front) and no stopped_by_zone; the other kinds leave both empty.
bool writeFamiliesCsv(const ScenarioDocument& doc, const QString& path, QString* error);

/// A time-to-go map: x,y,time per cell centre (km, km, h), row by row from the bottom; time is
/// empty where B cannot be reached from the cell.
bool writeTimeToGoMapCsv(const TimeToGoMap& map, const QString& path, QString* error);

} // namespace zermelo::model
